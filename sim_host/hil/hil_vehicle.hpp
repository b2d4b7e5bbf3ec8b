#pragma once
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "drivers/can_network/can_network_config.hpp"
#include "drivers/slcan/slcan_bus.hpp"
#include "sim_host/can/capture.hpp"
#include "sim_host/can/fault_plan.hpp"
#include "sim_host/can/sim_gimbal_node.hpp"
#include "sim_host/can/virtual_bus.hpp"
#include "sim_host/hal/udp_links.hpp"
#include "sim_host/hil/eth_can_link.hpp"
#include "sim_host/hil/fd_serial.hpp"
#include "sim_host/hil/mavlink_bridge.hpp"
#include "sim_host/can/ground_station_node.hpp"
#include "sim_host/hil/qemu_board.hpp"
#include "sim_host/can/sim_camera_node.hpp"
#include "sim_host/can/sim_esc_node.hpp"
#include "sim_host/can/sim_nav_node.hpp"
#include "sim_host/can/sim_peripheral.hpp"
#include "sim_host/world/simulation.hpp"

namespace simhil {

struct HilSetup {
    std::string qemu = "qemu-system-arm";
    std::string firmware;
    sim::SimConfig sim_config;
    uint64_t seed = 1;
    std::vector<std::pair<std::string, std::string>> firmware_sets;  // typed as `param set`
    std::FILE* pcap = nullptr;
    std::FILE* candump = nullptr;
    double step_timeout_s = 10.0;  // wall time the board may take for one tick before it counts as hung
    // --mavlink udp:HOST:PORT links: the board's UART2 bridged to them (none: UART2 unconnected).
    std::vector<std::string> mavlink;
    std::string semihosting_dir;  // non-empty: QEMU runs there with semihosting on (--ulog)
    // The board's CAN link: its LAN9118 Ethernet (CAN_LINK 1, a tick's frames in one packet each
    // way) or SLCAN on UART1 (--can-link slcan: what a real SLCAN adapter speaks; ~0.3x real time).
    bool ethernet = true;
};

// The flight binary on the emulated board, flying the simulated vehicle. Everything it senses or
// drives crosses its CAN link: the simulator is the navigation node (IMU, position fix), the ESCs,
// the gimbal, the camera and every registered CAN sensor (hal/can_sensors.hpp: sonar, battery, ...); the board's CAN link (Ethernet, or SLCAN on UART1) is bridged onto the virtual bus. In
// lockstep: each tick the simulator publishes the sensors and then its time, the board runs one
// scheduler tick and answers step-done, and only then does physics advance.
class HilVehicle {
public:
    // Throws std::runtime_error with a one-line reason (QEMU missing, board silent, a parameter
    // refused by the board's console).
    explicit HilVehicle(const HilSetup& setup);
    // Types a console line and waits for the prompt after it (false when none came within 5 s).
    // The board runs a line between two ticks, while the simulator waits; not waiting, the tick
    // it took effect at would depend on how fast the line crossed the console (on the Ethernet
    // link a tick can take less than typing a line).
    bool command(const std::string& line) { return !ask(line, "nsh> ").empty(); }
    // Types a console line and returns what the board printed in answer, up to and including
    // `until` (empty when that never came within timeout_s of wall time).
    std::string ask(const std::string& line, const std::string& until, double timeout_s = 5.0);
    void tick();

    const sim::Simulation& sim() const { return *sim_; }
    bool armed() const { return esc_->command().armed; }
    const std::string& console_log() const { return board_.console_log(); }
    uint64_t steps() const { return steps_; }
    const simcan::VirtualBus& bus() const { return *bus_; }
    // The board's latest target estimate, as its telemetry reported it (false: none yet).
    bool target_estimate(cyphal::TargetEstimate& out) const { return ground_->latest_target(out); }
    // The MAVLink bridge, null without --mavlink.
    const MavlinkBridge* mavlink() const { return mavlink_bridge_.get(); }
    // One line: which link carried the CAN bus, and its bytes and system calls each way.
    std::string link_report() const;

private:
    void wait_step_done(uint64_t t_us);
    void flush_link();
    bool link_readable(int timeout_ms) const;
    void service_mavlink() {
        if (mavlink_bridge_) mavlink_bridge_->service();
    }

    HilSetup setup_;
    QemuBoard board_;
    std::unique_ptr<FdSerial> link_;
    std::unique_ptr<slcan::SlcanBus> slcan_;
    std::unique_ptr<EthCanLink> eth_;
    hal::CanBus* can_ = nullptr;  // slcan_ or eth_
    std::unique_ptr<sim::Simulation> sim_;
    std::unique_ptr<simcan::VirtualBus> bus_;
    std::unique_ptr<simcan::FaultPlanRunner> can_faults_;  // SIM_CAN_*, when any is set
    simcan::VirtualBus::Endpoint* bridge_ = nullptr;
    std::unique_ptr<simcan::PcapWriter> pcap_;
    std::unique_ptr<simcan::CandumpWriter> candump_;
    std::unique_ptr<simcan::SimNavNode> nav_;
    std::unique_ptr<simcan::SimEscNode> esc_;
    std::unique_ptr<simcan::SimGimbalNode> gimbal_;
    std::unique_ptr<simcan::SimCameraNode> camera_;
#define HIL_SENSOR_NODE(name, Sample, topic) std::unique_ptr<simcan::SimPeripheral<hal::Sample>::Node> name##_;
    HAL_CAN_SENSORS(HIL_SENSOR_NODE)  // the registered CAN sensors' nodes: sonar_, battery_, ...
#undef HIL_SENSOR_NODE
    std::unique_ptr<simcan::GroundStationNode> ground_;
    std::unique_ptr<simhal::UdpLinks> mavlink_udp_;
    std::unique_ptr<FdSerial> mavlink_uart_;
    std::unique_ptr<MavlinkBridge> mavlink_bridge_;
    int time_pub_ = -1;
    uint16_t time_subject_ = 1500;
    uint16_t done_subject_ = 1501;
    uint8_t board_node_id_ = 1;
    uint64_t tick_us_ = 4000;
    int steps_per_tick_ = 2;
    uint64_t steps_ = 0;
};

}  // namespace simhil
