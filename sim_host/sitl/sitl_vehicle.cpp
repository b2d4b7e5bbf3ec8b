#include "sim_host/sitl/sitl_vehicle.hpp"

#include <algorithm>
#include <stdexcept>

#include "sim_host/can/peripheral_configs.hpp"
#include "sim_host/world/compass_calibration.hpp"
#include "sim_host/world/sim_params.hpp"

namespace sitl {
namespace {

template <class Sample>
constexpr bool on_bus_in_direct_sitl() {
    return simcan::SimPeripheral<Sample>::kOnBusInDirectSitl;
}

// --set on the firmware's own registry, after boot and before the drivers are built.
void apply_sets(core::ParamRegistry& registry, const std::vector<std::pair<std::string, std::string>>& sets) {
    for (const auto& [name, value] : sets) {
        core::ParamSetResult r = registry.set_from_text(name.c_str(), value.c_str());
        if (r == core::ParamSetResult::Ok) continue;
        char buf[256];
        core::BufferPrinter out(buf, sizeof(buf));
        registry.explain(r, name.c_str(), value.c_str(), out);
        std::string text = out.text();
        if (!text.empty() && text.back() == '\n') text.pop_back();
        throw std::runtime_error(text);
    }
}

}  // namespace

SitlVehicle::SitlVehicle(const VehicleSetup& setup) {
    sim_ = std::make_unique<sim::Simulation>(setup.sim_config, setup.seed);
    sim::Rng& rng = sim_->rng();
    bus_ = std::make_unique<simcan::VirtualBus>([&rng] { return rng.uniform01(); });
    // Only with a fault planned: a run without one leaves the bus alone every tick.
    if (setup.sim_config.can.any()) {
        can_faults_ = std::make_unique<simcan::FaultPlanRunner>(simcan::fault_plan(setup.sim_config.can));
    }
    fc_port_ = &bus_->add_endpoint("flight_controller");
    if (setup.pcap) {
        pcap_ = std::make_unique<simcan::PcapWriter>(setup.pcap);
        bus_->add_tap(*pcap_);
    }
    if (setup.candump) {
        candump_ = std::make_unique<simcan::CandumpWriter>(setup.candump, "vcan0");
        bus_->add_tap(*candump_);
    }

    // The firmware on its platform first, as a board's main() does: its parameters (the CAN
    // network's among them) are loaded and --set applied before any driver exists, so a refused
    // value is reported exactly as `param set` would.
    if (setup.interactive_console) {
        serial_ = std::make_unique<simhal::StdioSerial>();
    } else {
        auto captured = std::make_unique<simhal::CapturedSerial>(setup.echo_console);
        captured_ = captured.get();
        serial_ = std::move(captured);
    }
    platform_ = std::make_unique<hal::Platform>(hal::Platform{clock_, *serial_, store_, "sitl"});
    app_ = std::make_unique<app::FlightApp>(*platform_);
    if (!network_.add(app_->params())) throw std::runtime_error("CAN parameters rejected: " + console_tail());
    if (!app_->init()) throw std::runtime_error("firmware init failed: " + console_tail());
    apply_sets(app_->params(), sim::with_compass_calibration(setup.sim_config.magnetometer, setup.firmware_sets));
    const can_network::CanNetworkConfig can = network_.config();
    vehicle_bus_ = setup.vehicle_bus;
    node_ = std::make_unique<cyphal::Node>(*fc_port_, can.node);

    // The endpoints in a fixed order (SIM_CAN_BUSOFF_EP counts them): the flight controller, the
    // registered sensors the direct SITL has on CAN too (the sonar), the gimbal; with the vehicle
    // bus then the navigation node, the ESCs, the camera and the other registered sensors.
#define SITL_JOIN_BUS(name, Sample, topic)             \
    if (on_bus_in_direct_sitl<hal::Sample>() == first) \
        name##_.join_bus(*bus_, #name, *node_, can.name, setup.sim_config);
    const auto join_registered = [&](bool first) { HAL_CAN_SENSORS(SITL_JOIN_BUS) };
    join_registered(true);
    gimbal_node_ = std::make_unique<simcan::SimGimbalNode>(bus_->add_endpoint("gimbal"), simcan::gimbal_node_config(can));

    if (setup.can_backend.rfind("socketcan:", 0) == 0) {
        std::string iface = setup.can_backend.substr(10);
        socketcan_ = std::make_unique<socketcan::SocketCanBus>();
        char error[256] = {};
        if (!socketcan_->open(iface.c_str(), error, sizeof error, &clock_)) throw std::runtime_error(error);
        bridge_ = std::make_unique<simcan::CanBridge>(bus_->add_endpoint("socketcan:" + iface), *socketcan_);
    }

    gimbal_ = std::make_unique<gimbal::CyphalGimbal>(*node_, can.gimbal);
    if (vehicle_bus_) {
        nav_node_ = std::make_unique<simcan::SimNavNode>(bus_->add_endpoint("nav"), can.nav, can.mag);
        esc_node_ = std::make_unique<simcan::SimEscNode>(bus_->add_endpoint("esc"), 30, can.esc);
        camera_node_ = std::make_unique<simcan::SimCameraNode>(bus_->add_endpoint("camera"), can.camera);
        join_registered(false);
        nav_ = std::make_unique<nav::CyphalNav>(*node_, can.nav);
        mag_driver_ = std::make_unique<mag::CyphalMag>(*node_, can.mag);
        esc_ = std::make_unique<esc::CyphalMotors>(*node_, can.esc);
        camera_driver_ = std::make_unique<camera::CyphalCamera>(*node_, can.camera);
        telemetry_ = std::make_unique<telemetry::CyphalTelemetry>(*node_, can.telemetry);
    }
#undef SITL_JOIN_BUS
    io_.add(*node_);
#define SITL_ADD_DRIVER(name, Sample, topic) name##_.add_driver_to(io_);
    HAL_CAN_SENSORS(SITL_ADD_DRIVER)
#undef SITL_ADD_DRIVER
    io_.add(*gimbal_);
    if (esc_) io_.add(*esc_);
    hal::Imu& imu = vehicle_bus_ ? static_cast<hal::Imu&>(*nav_) : imu_;
    hal::PositionFix& fix = vehicle_bus_ ? static_cast<hal::PositionFix&>(*nav_) : fix_;
    hal::Motors& motors = vehicle_bus_ ? static_cast<hal::Motors&>(*esc_) : motors_;
    hal::Camera& camera = vehicle_bus_ ? static_cast<hal::Camera&>(*camera_driver_) : camera_;
    hal::Magnetometer* mag = vehicle_bus_ ? static_cast<hal::Magnetometer*>(mag_driver_.get()) : &mag_;
    devices_ = std::make_unique<hal::Devices>(
        hal::Devices{imu, fix, motors, camera, *gimbal_, io_, node_.get(), telemetry_.get(), mag});
#define SITL_DEVICE(name, Sample, topic) devices_->sensors.name = name##_.source();
    HAL_CAN_SENSORS(SITL_DEVICE)
#undef SITL_DEVICE
    if (!setup.mavlink.empty()) {
        mavlink_ = std::make_unique<simhal::UdpLinks>();
        std::string error;
        for (const std::string& spec : setup.mavlink) {
            if (!mavlink_->add(spec, error)) throw std::runtime_error(error);
        }
        devices_->mavlink = mavlink_.get();
        devices_->mavlink_datagrams = true;
    }

    uint64_t dt_us = sim_->config().world.step_us;
    tick_us_ = 1000000u / app_->base_rate_hz();
    if (tick_us_ % dt_us != 0) {
        throw std::runtime_error("the scheduler period (" + std::to_string(tick_us_) +
                                 " us) is not a whole number of physics steps (SIM_DT_US " + std::to_string(dt_us) +
                                 " us)");
    }
    steps_per_tick_ = static_cast<int>(tick_us_ / dt_us);
    clock_.set_us(sim_->time_us());
    if (!app_->start(*devices_)) throw std::runtime_error("firmware start failed: " + console_tail());
}

SitlVehicle::~SitlVehicle() = default;

void SitlVehicle::tick() {
    // 1. Physics under the outputs the firmware commanded at its previous tick.
    sim_->set_motor_command(motor_command());
    if (gimbal_node_->has_command()) {
        gimbal::AngularCommand c = gimbal_node_->last_command();
        sim_->set_gimbal_command(c.pitch_rad, c.yaw_rad);
    }
    for (int k = 0; k < steps_per_tick_; ++k) {
        sim_->step();
        if (vehicle_bus_) {
            if (sim_->imu().fresh) nav_node_->publish_imu(sim_->imu().sample, sim_->time_us());
            if (sim_->position_fix().fresh) nav_node_->publish_fix(sim_->position_fix().sample, sim_->time_us());
            if (sim_->magnetometer().fresh) nav_node_->publish_mag(sim_->magnetometer().sample, sim_->time_us());
            if (sim_->camera().fresh) camera_node_->publish(sim_->camera().sample, sim_->time_us());
        } else {
            if (sim_->imu().fresh) imu_.push(sim_->imu().sample);
            if (sim_->position_fix().fresh) fix_.push(sim_->position_fix().sample);
            if (sim_->magnetometer().fresh) mag_.push(sim_->magnetometer().sample);
            if (sim_->camera().fresh) camera_.push(sim_->camera().sample);
        }
        // Each registered sensor's sample to its node, or in the direct SITL to its latch.
#define SITL_TAKE(name, Sample, topic) name##_.take(sim_->name(), sim_->time_us());
        HAL_CAN_SENSORS(SITL_TAKE)
#undef SITL_TAKE
    }
    uint64_t now = sim_->time_us();
    clock_.set_us(now);

    // 2. The peripherals speak, the wire carries frames up to now.
    hal::GimbalStatus g = sim_->gimbal_status();
    gimbal_node_->set_status(g.pitch_rad, g.yaw_rad);
    gimbal_node_->set_silent(!g.online);  // SIM_GMB_OFF_*: an offline gimbal says nothing on the bus
#define SITL_SERVICE(name, Sample, topic) name##_.service(now);
    HAL_CAN_SENSORS(SITL_SERVICE)
#undef SITL_SERVICE
    gimbal_node_->service(now);
    if (vehicle_bus_) {
        nav_node_->service(now);
        esc_node_->service(now);
        camera_node_->service(now);
        // As on the HIL board: the firmware's tick starts once this step's frames are across.
        bus_->advance_to(now + tick_us_ / 2);
    } else {
        bus_->advance_to(now);
    }
    if (can_faults_) can_faults_->apply(*bus_, now);
    if (bridge_) bridge_->pump();

    // 3. Exactly one firmware tick.
    app_->tick();
}

void SitlVehicle::command(const std::string& line) { app_->console().execute(line.c_str()); }

std::string SitlVehicle::console_tail() const { return captured_ ? captured_->tail() : std::string(); }

}  // namespace sitl
