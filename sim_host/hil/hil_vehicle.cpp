#include "sim_host/hil/hil_vehicle.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "drivers/cyphal/can_id.hpp"
#include "boards/common/network/can_network_params.hpp"
#include "firmware/core/params.hpp"
#include "firmware/modules/base_rate.hpp"
#include "sim_host/can/peripheral_configs.hpp"
#include "sim_host/world/compass_calibration.hpp"

namespace simhil {
namespace {

constexpr uint8_t kGroundStationNodeId = 100;

std::string last_lines(const std::string& text, size_t n = 6) {
    size_t pos = text.size();
    for (size_t k = 0; k < n && pos > 0; ++k) pos = text.rfind('\n', pos - 1);
    return pos == std::string::npos ? text : text.substr(pos + 1);
}

}  // namespace

HilVehicle::HilVehicle(const HilSetup& setup) : setup_(setup) {
    // The network the board will be told to use: defaults plus --set, as the board reads them.
    core::ParamRegistry net;
    boards::CanNetworkSettings network;
    network.add(net);
    const uint32_t base_rate = modules::kBaseRateHz;
    for (const auto& [name, value] : setup.firmware_sets) {
        if (net.find(name.c_str()).valid()) net.set_from_text(name.c_str(), value.c_str());
        if (name == "HIL_DONE_SUBJ") done_subject_ = static_cast<uint16_t>(std::stoi(value));
    }
    can_network::CanNetworkConfig can = network.config();
    board_node_id_ = can.node.node_id;

    std::string error;
    if (!setup.mavlink.empty()) {
        // The UDP side first: a bad --mavlink is refused before QEMU starts.
        mavlink_udp_ = std::make_unique<simhal::UdpLinks>();
        for (const std::string& spec : setup.mavlink) {
            if (!mavlink_udp_->add(spec, error)) throw std::runtime_error(error);
        }
    }
    if (setup.ethernet) {
        eth_ = std::make_unique<EthCanLink>();
        if (!eth_->open(error)) throw std::runtime_error(error);
    }
    if (!board_.start(setup.qemu, setup.firmware, mavlink_udp_ != nullptr, error, setup.semihosting_dir,
                      eth_ ? eth_->port() : 0)) {
        throw std::runtime_error(error);
    }
    if (eth_ && !eth_->connect_to(board_.ethernet_port(), error)) throw std::runtime_error(error);
    if (mavlink_udp_) {
        mavlink_uart_ = std::make_unique<FdSerial>(board_.mavlink_fd());
        mavlink_bridge_ = std::make_unique<MavlinkBridge>(*mavlink_uart_, *mavlink_udp_);
    }
    if (!board_.expect("dronecourse firmware on", 20.0)) {
        throw std::runtime_error("the board printed no banner: " + last_lines(board_.console_log()));
    }
    auto set = [&](const std::string& name, const std::string& value) {
        board_.type("param set " + name + " " + value);
        if (!board_.expect(name, 5.0)) throw std::runtime_error("the board did not answer 'param set " + name + "'");
        board_.read_console(0.05);
        std::string tail = last_lines(board_.console_log(), 2);
        if (tail.find("refused") != std::string::npos || tail.find("unknown") != std::string::npos ||
            tail.find("not a") != std::string::npos) {
            throw std::runtime_error("board: " + tail.substr(0, tail.find('\n')));
        }
    };
    for (const auto& [name, value] : sim::with_compass_calibration(setup.sim_config.magnetometer, setup.firmware_sets)) {
        set(name, value);
    }
    set("HIL_LOCKSTEP", "1");
    set("CAN_LINK", setup.ethernet ? "1" : "0");
    board_.type("param save");
    if (!board_.expect("parameters saved", 5.0)) throw std::runtime_error("the board could not save its parameters");
    board_.type("reboot");
    if (!board_.expect("HIL lockstep", 20.0)) {
        throw std::runtime_error("the board did not restart in lockstep: " + last_lines(board_.console_log()));
    }
    const char* link_name = setup.ethernet ? "CAN on Ethernet" : "CAN on SLCAN";
    if (!board_.expect(link_name, 5.0)) {
        throw std::runtime_error(std::string("the board did not say '") + link_name + "': " + last_lines(board_.console_log()));
    }
    link_ = std::make_unique<FdSerial>(board_.can_fd());
    // What the board sent before it restarted in lockstep (free-running ticks, as many as wall
    // time allowed) is not part of the flight: drain it until the link has been quiet for 100 ms.
    // In lockstep the board sends nothing until the first time message.
    for (int quiet_ms = 0; quiet_ms < 100;) {
        uint8_t junk[512];
        const bool any = link_->read(junk, sizeof junk) > 0;
        if (any || (eth_ && eth_->drain() > 0)) {
            quiet_ms = 0;
        } else {
            link_->wait_readable(10);
            quiet_ms += 10;
        }
    }
    link_->reset_counters();  // the flight's traffic only
    slcan_ = std::make_unique<slcan::SlcanBus>(*link_);
    can_ = eth_ ? static_cast<hal::CanBus*>(eth_.get()) : slcan_.get();

    sim_ = std::make_unique<sim::Simulation>(setup.sim_config, setup.seed);
    sim::Rng& rng = sim_->rng();
    bus_ = std::make_unique<simcan::VirtualBus>([&rng] { return rng.uniform01(); });
    // Only with a fault planned: a run without one leaves the bus alone every tick.
    if (setup.sim_config.can.any()) {
        can_faults_ = std::make_unique<simcan::FaultPlanRunner>(simcan::fault_plan(setup.sim_config.can));
    }
    bridge_ = &bus_->add_endpoint("board");
    if (setup.pcap) {
        pcap_ = std::make_unique<simcan::PcapWriter>(setup.pcap);
        bus_->add_tap(*pcap_);
    }
    if (setup.candump) {
        candump_ = std::make_unique<simcan::CandumpWriter>(setup.candump, "vcan0");
        bus_->add_tap(*candump_);
    }
    nav_ = std::make_unique<simcan::SimNavNode>(bus_->add_endpoint("nav"), can.nav, can.mag);
    esc_ = std::make_unique<simcan::SimEscNode>(bus_->add_endpoint("esc"), 30, can.esc);
    // The endpoints in the SITL's order (SIM_CAN_BUSOFF_EP): the registered sensors the direct
    // SITL has on CAN (the sonar) before the gimbal, the others after the camera.
#define HIL_SENSOR_JOIN(name, Sample, topic)                             \
    if (simcan::SimPeripheral<hal::Sample>::kOnBusInDirectSitl == first) \
        name##_ = simcan::SimPeripheral<hal::Sample>::make(bus_->add_endpoint(#name), can.name, setup.sim_config);
    const auto join_registered = [&](bool first) { HAL_CAN_SENSORS(HIL_SENSOR_JOIN) };
#undef HIL_SENSOR_JOIN
    join_registered(true);
    gimbal_ = std::make_unique<simcan::SimGimbalNode>(bus_->add_endpoint("gimbal"), simcan::gimbal_node_config(can));
    camera_ = std::make_unique<simcan::SimCameraNode>(bus_->add_endpoint("camera"), can.camera);
    join_registered(false);
    ground_ = std::make_unique<simcan::GroundStationNode>(bus_->add_endpoint("ground_station"), kGroundStationNodeId,
                                                          board_node_id_, can.telemetry);
    for (const auto& [name, value] : setup.firmware_sets) {
        if (name == "HIL_TIME_SUBJ") time_subject_ = static_cast<uint16_t>(std::stoi(value));
    }
    // Lowest priority: on the wire it follows every sensor frame queued with it.
    time_pub_ = nav_->node().advertise(time_subject_, "uavcan.time.SynchronizedTimestamp.1.0", cyphal::Priority::Optional);

    tick_us_ = 1000000u / base_rate;
    steps_per_tick_ = static_cast<int>(tick_us_ / sim_->config().world.step_us);
    if (steps_per_tick_ < 1 || tick_us_ % sim_->config().world.step_us != 0) {
        throw std::runtime_error("the scheduler period is not a whole number of physics steps");
    }
}

void HilVehicle::tick() {
    // 1. Physics under what the ESCs and the gimbal were last told.
    sim_->set_motor_command(esc_->command());
    if (gimbal_->has_command()) {
        gimbal::AngularCommand c = gimbal_->last_command();
        sim_->set_gimbal_command(c.pitch_rad, c.yaw_rad);
    }
    uint64_t now = 0;
    for (int k = 0; k < steps_per_tick_; ++k) {
        sim_->step();
        now = sim_->time_us();
        if (sim_->imu().fresh) nav_->publish_imu(sim_->imu().sample, now);
        if (sim_->position_fix().fresh) nav_->publish_fix(sim_->position_fix().sample, now);
        if (sim_->magnetometer().fresh) nav_->publish_mag(sim_->magnetometer().sample, now);
        if (sim_->camera().fresh) camera_->publish(sim_->camera().sample, now);
#define HIL_SENSOR_FEED(name, Sample, topic) \
    if (sim_->name().fresh) simcan::SimPeripheral<hal::Sample>::feed(*name##_, sim_->name().sample, now);
        HAL_CAN_SENSORS(HIL_SENSOR_FEED)
#undef HIL_SENSOR_FEED
    }
    hal::GimbalStatus g = sim_->gimbal_status();
    gimbal_->set_status(g.pitch_rad, g.yaw_rad);
    gimbal_->set_silent(!g.online);  // SIM_GMB_OFF_*: an offline gimbal says nothing on the bus
    nav_->service(now);
    esc_->service(now);
#define HIL_SENSOR_SERVICE(name, Sample, topic) name##_->service(now);
    HAL_CAN_SENSORS(HIL_SENSOR_SERVICE)
#undef HIL_SENSOR_SERVICE
    gimbal_->service(now);
    camera_->service(now);
    ground_->service(now);

    // 2. The step's time goes out after its sensors; the wire carries them to the board.
    uint8_t stamp[7];
    for (int i = 0; i < 7; ++i) stamp[i] = static_cast<uint8_t>(now >> (8 * i));
    nav_->node().publish(time_pub_, stamp, sizeof stamp, now);
    if (can_faults_) can_faults_->apply(*bus_, now);
    bool time_sent = false;
    for (uint64_t t = now + 250; !time_sent && t <= now + tick_us_; t += 250) {
        bus_->advance_to(t);
        hal::CanFrame f;
        while (bridge_->receive(f)) {
            can_->send(f);
            uint32_t subject = (f.id >> 8) & 0x1FFFu;
            bool single_frame = f.len == 8 && (f.data[7] & 0xC0u) == 0xC0u;
            if (subject == time_subject_ && (f.id & 0x7Fu) == nav_->node().node_id() && single_frame) {
                uint64_t t_msg = 0;
                for (int i = 0; i < 7; ++i) t_msg |= static_cast<uint64_t>(f.data[i]) << (8 * i);
                time_sent = time_sent || t_msg == now;
            }
        }
    }
    flush_link();
    if (!time_sent) throw std::runtime_error("the virtual bus could not carry the step's time within one tick");

    // 3. The board's tick: wait for its step-done; its outputs go onto the bus as they come.
    wait_step_done(now);
    ++steps_;
    // 4. The ground station's link, outside the lockstep: its bytes never touch the bus or the
    // simulator, so the flight is the same whether anyone listens.
    service_mavlink();
}

std::string HilVehicle::ask(const std::string& line, const std::string& until, double timeout_s) {
    board_.read_console(0.0);
    size_t from = board_.console_log().size();
    board_.type(line);
    // Only what came after the line was typed: an earlier prompt or answer is not this one.
    if (!board_.expect(until, timeout_s, from)) return std::string();
    const std::string& log = board_.console_log();
    size_t end = log.find(until, from);
    return end == std::string::npos ? std::string() : log.substr(from, end + until.size() - from);
}

void HilVehicle::flush_link() {
    if (eth_) {
        eth_->flush();
    } else {
        slcan_->flush();
    }
}

bool HilVehicle::link_readable(int timeout_ms) const {
    return eth_ ? eth_->wait_readable(timeout_ms) : link_->wait_readable(timeout_ms);
}

std::string HilVehicle::link_report() const {
    const double ticks = steps_ > 0 ? static_cast<double>(steps_) : 1.0;
    char line[320];
    if (eth_) {
        const EthCanLinkCounters& c = eth_->link_counters();
        std::snprintf(line, sizeof line,
                      "CAN link: Ethernet, to the board %llu bytes in %llu packets, from it %llu bytes in %llu packets "
                      "(%.0f and %.0f bytes a tick); %llu bad, %llu of another protocol, %llu lost, %llu bad frames",
                      static_cast<unsigned long long>(c.bytes_sent), static_cast<unsigned long long>(c.packets_sent),
                      static_cast<unsigned long long>(c.bytes_received),
                      static_cast<unsigned long long>(c.packets_received), static_cast<double>(c.bytes_sent) / ticks,
                      static_cast<double>(c.bytes_received) / ticks, static_cast<unsigned long long>(c.bad_packets),
                      static_cast<unsigned long long>(c.other_packets), static_cast<unsigned long long>(c.sequence_gaps),
                      static_cast<unsigned long long>(c.bad_records));
    } else {
        std::snprintf(line, sizeof line,
                      "CAN link: SLCAN, to the board %llu bytes in %llu writes, from it %llu bytes in %llu reads "
                      "(%.0f and %.0f bytes a tick); %lu bad lines",
                      static_cast<unsigned long long>(link_->bytes_written()),
                      static_cast<unsigned long long>(link_->writes()),
                      static_cast<unsigned long long>(link_->bytes_read()), static_cast<unsigned long long>(link_->reads()),
                      static_cast<double>(link_->bytes_written()) / ticks, static_cast<double>(link_->bytes_read()) / ticks,
                      static_cast<unsigned long>(slcan_->bad_lines()));
    }
    return line;
}

void HilVehicle::wait_step_done(uint64_t t_us) {
    auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(setup_.step_timeout_s);
    for (;;) {
        hal::CanFrame f;
        while (can_->receive(f)) {
            f.timestamp_us = t_us;
            bridge_->send(f);
            bool from_board = (f.id & 0x7Fu) == board_node_id_ && (f.id & (1u << 25)) == 0;
            if (from_board && ((f.id >> 8) & 0x1FFFu) == done_subject_ && f.len == 8) {
                uint64_t done = 0;
                for (int i = 0; i < 7; ++i) done |= static_cast<uint64_t>(f.data[i]) << (8 * i);
                if (done == t_us) return;
            }
        }
        board_.read_console(0.0);
        service_mavlink();  // a long tick must not fill QEMU's socket
        // Whether QEMU still runs (a waitpid) is asked only when the link went quiet: it sends
        // a byte at a time, and asking on every byte cost a system call per byte.
        const bool quiet = !link_readable(5);
        if (std::chrono::steady_clock::now() >= deadline || (quiet && !board_.running())) {
            throw std::runtime_error("the board stopped answering at t = " + std::to_string(static_cast<double>(t_us) * 1e-6) +
                                     " s: " + last_lines(board_.console_log()));
        }
    }
}

}  // namespace simhil
