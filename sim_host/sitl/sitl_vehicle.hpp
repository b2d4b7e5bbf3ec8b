#pragma once
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "boards/common/network/can_network_params.hpp"
#include "drivers/camera/cyphal_camera.hpp"
#include "drivers/cyphal/io_service_group.hpp"
#include "drivers/cyphal/node.hpp"
#include "drivers/gimbal/cyphal_gimbal.hpp"
#include "drivers/mag/cyphal_mag.hpp"
#include "firmware/app/flight_app.hpp"
#include "drivers/esc/cyphal_motors.hpp"
#include "drivers/nav/cyphal_nav.hpp"
#include "drivers/socketcan/socketcan_bus.hpp"
#include "drivers/telemetry/cyphal_telemetry.hpp"
#include "sim_host/can/can_bridge.hpp"
#include "sim_host/can/capture.hpp"
#include "sim_host/can/fault_plan.hpp"
#include "sim_host/can/sim_camera_node.hpp"
#include "sim_host/can/sim_esc_node.hpp"
#include "sim_host/can/sim_nav_node.hpp"
#include "sim_host/can/sim_gimbal_node.hpp"
#include "sim_host/can/virtual_bus.hpp"
#include "sim_host/hal/latched_inputs.hpp"
#include "sim_host/hal/ram_param_store.hpp"
#include "sim_host/hal/sim_clock.hpp"
#include "sim_host/hal/stdio_serial.hpp"
#include "sim_host/hal/udp_links.hpp"
#include "sim_host/sitl/sitl_sensor.hpp"
#include "sim_host/world/simulation.hpp"

namespace sitl {

// How a vehicle is put together for one run: the simulator's configuration, the firmware
// parameters to apply after boot, and where the console and captures go.
struct VehicleSetup {
    sim::SimConfig sim_config;
    uint64_t seed = 1;
    std::vector<std::pair<std::string, std::string>> firmware_sets;  // NAME, VALUE
    bool interactive_console = false;
    bool echo_console = false;
    std::FILE* pcap = nullptr;  // capture taps on the virtual bus (not owned)
    std::FILE* candump = nullptr;
    // "virtual", or "socketcan:IFACE" to join the virtual bus to a real interface (candump sees it).
    std::string can_backend = "virtual";
    // IMU, position fix, magnetometer, motors and camera over CAN too, as on the HIL board (else
    // direct).
    bool vehicle_bus = false;
    // MAVLink links (udp:HOST:PORT), none for a run without a ground station.
    std::vector<std::string> mavlink;
};

// One simulated vehicle in lockstep: the ODE world, the virtual CAN bus with the simulated sonar
// and gimbal nodes (and with --vehicle-bus every other peripheral's), the host HAL, and the flight firmware on top. tick() is one scheduler period:
// physics steps, peripherals, bus, then exactly one firmware tick.
class SitlVehicle {
public:
    // Throws std::runtime_error with a one-line reason (unknown or refused parameter, bad config).
    explicit SitlVehicle(const VehicleSetup& setup);
    ~SitlVehicle();

    void tick();
    // Types a console line into the firmware, as a person at the console would.
    void command(const std::string& line);

    const sim::Simulation& sim() const { return *sim_; }
    app::FlightApp& firmware() { return *app_; }
    // The motor command the vehicle flies with (over CAN: what the ESCs were last told).
    hal::MotorCommand motor_command() const { return vehicle_bus_ ? esc_node_->command() : motors_.last(); }
    simcan::VirtualBus& bus() { return *bus_; }
    const cyphal::Node& flight_controller_node() const { return *node_; }
    uint64_t tick_period_us() const { return tick_us_; }
    uint64_t now_us() const { return clock_.now_us(); }
    // What the firmware printed lately (headless runs), for failure reports.
    std::string console_tail() const;

private:
    std::unique_ptr<sim::Simulation> sim_;
    std::unique_ptr<simcan::VirtualBus> bus_;
    std::unique_ptr<simcan::FaultPlanRunner> can_faults_;  // SIM_CAN_*, when any is set
    simcan::VirtualBus::Endpoint* fc_port_ = nullptr;
    std::unique_ptr<simcan::SimGimbalNode> gimbal_node_;
    std::unique_ptr<simcan::PcapWriter> pcap_;
    std::unique_ptr<simcan::CandumpWriter> candump_;
    std::unique_ptr<socketcan::SocketCanBus> socketcan_;
    std::unique_ptr<simcan::CanBridge> bridge_;
    std::unique_ptr<simcan::SimNavNode> nav_node_;
    std::unique_ptr<simcan::SimEscNode> esc_node_;
    std::unique_ptr<simcan::SimCameraNode> camera_node_;
    std::unique_ptr<nav::CyphalNav> nav_;
    std::unique_ptr<mag::CyphalMag> mag_driver_;
    std::unique_ptr<esc::CyphalMotors> esc_;
    std::unique_ptr<camera::CyphalCamera> camera_driver_;
    std::unique_ptr<telemetry::CyphalTelemetry> telemetry_;
    std::unique_ptr<simhal::UdpLinks> mavlink_;
    bool vehicle_bus_ = false;

    simhal::SimClock clock_;
    std::unique_ptr<hal::Serial> serial_;
    simhal::CapturedSerial* captured_ = nullptr;
    simhal::RamParamStore store_;
    simhal::SimImu imu_;
    simhal::SimPositionFix fix_;
    simhal::SimMagnetometer mag_;
    simhal::SimMotors motors_;
    simhal::SimCamera camera_;
    std::unique_ptr<cyphal::Node> node_;
    std::unique_ptr<gimbal::CyphalGimbal> gimbal_;
#define SITL_SENSOR_SLOT(name, Sample, topic) SitlSensor<hal::Sample> name##_;
    HAL_CAN_SENSORS(SITL_SENSOR_SLOT)  // the registered CAN sensors: sonar_, battery_, ...
#undef SITL_SENSOR_SLOT
    // The node, every registered sensor's driver, the gimbal and the ESCs.
    cyphal::IoServiceGroup<3 + hal::kCanSensorCount> io_;
    boards::CanNetworkSettings network_;
    std::unique_ptr<hal::Platform> platform_;
    std::unique_ptr<hal::Devices> devices_;
    std::unique_ptr<app::FlightApp> app_;

    uint64_t tick_us_ = 4000;
    int steps_per_tick_ = 2;
};

}  // namespace sitl
