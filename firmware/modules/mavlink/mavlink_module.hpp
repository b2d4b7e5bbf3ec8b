#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/core/console.hpp"
#include "firmware/core/log.hpp"
#include "firmware/core/param_set.hpp"
#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/mavlink/signing.hpp"
#include "firmware/modules/mavlink/link.hpp"
#include "firmware/modules/mavlink/mission_protocol.hpp"
#include "firmware/modules/mavlink/param_protocol.hpp"
#include "firmware/modules/mavlink/telemetry.hpp"
#include "firmware/modules/module_context.hpp"
#include "hal/serial.hpp"

namespace mavlink_link {

// The ground-station link: MAVLink 2 on a byte stream the board or the SITL hands over (a UART,
// UDP). It streams the vehicle's state at parameter rates (HEARTBEAT and SYS_STATUS; ATTITUDE,
// LOCAL_POSITION_NED and GLOBAL_POSITION_INT; DISTANCE_SENSOR, GIMBAL_DEVICE_ATTITUDE_STATUS and
// LANDING_TARGET), log lines as STATUSTEXT, answers the parameter protocol on the firmware's table
// and COMMAND_LONG with COMMAND_ACK. Without a stream attached it does nothing at all, so a flight
// without a ground station is the flight it was before the link existed.
class MavlinkModule : public core::LogTap {
public:
    struct Params {
        core::IntParam sysid, compid, text_level;
        core::FloatParam heartbeat_hz, position_hz, sensors_hz;
        core::FloatParam home_lat, home_lon, home_alt;
        core::IntParam sign_enable;
        // The 32-byte key, 16 bits a parameter (exact as a float, which MAVLink carries values as).
        core::IntParam k0, k1, k2, k3, k4, k5, k6, k7, k8, k9, k10, k11, k12, k13, k14, k15;
    };
    static constexpr uint16_t kRateHz = 50;
    static constexpr size_t kParamsPerTick = 8;  // a PARAM_REQUEST_LIST answered over a few ticks
    static constexpr size_t kRxBytesPerTick = 1024;

    explicit MavlinkModule(const modules::ModuleContext& context);
    ~MavlinkModule() override;
    bool init();
    // The stream, once the board has chosen it (null: no link); datagrams as in hal::Devices.
    void attach(hal::Serial* serial, bool datagrams);
    void update();

    core::ConsoleCommand console_command();
    void line(core::LogLevel level, const char* text) override;

    const Link& link() const { return link_; }
    uint32_t commands_received() const { return commands_; }
    uint32_t commands_refused() const { return commands_refused_; }
    const MissionProtocol& missions() const { return mission_protocol_; }
    const mavlink::SigningCounters& signing() const { return signing_.counters(); }

private:
    struct Stream {
        uint64_t period_us = 0;  // 0: off
        uint64_t next_us = 0;
    };
    static bool run(void* context, const core::Args& args, core::Printer& out);
    void configure();
    void handle(const mavlink::Frame& frame);
    bool for_us(uint8_t target_system, uint8_t target_component) const;
    void on_command(const mavlink::Frame& frame);
    void on_param_set(const mavlink::Frame& frame);
    void on_mission(const mavlink::Frame& frame);
    void not_for_us() { ++not_for_us_; }
    void reply(const MissionProtocol::Reply& r, uint8_t sysid, uint8_t compid);
    void send_streams(uint64_t now);
    static bool due(Stream& s, uint64_t now);
    void statustext(uint8_t severity, const char* text);
    template <class Message>
    bool send(uint32_t msgid, const Message& m);

    core::Subscription<msg::VehicleStatus> vehicle_status_;
    core::Subscription<msg::MissionStatus> mission_status_;
    core::Subscription<msg::FailsafeStatus> failsafe_;
    core::Subscription<msg::EstimatorStatus> estimator_;
    core::Subscription<msg::VehicleAttitude> attitude_;
    core::Subscription<msg::VehicleLocalPosition> position_;
    core::Subscription<msg::DistanceSensor> distance_;
    core::Subscription<msg::GimbalStatus> gimbal_;
    core::Subscription<msg::TargetPositionNedFiltered> track_;
    core::Topic<msg::VehicleCommand, 8>& vehicle_command_;
    core::Topic<msg::MissionCommand>& mission_command_;
    core::ParamRegistry& registry_;
    const hal::Clock& clock_;
    core::ParamBinding params_;
    Params p_{};
    Link link_;
    ParamProtocol param_protocol_;
    MissionProtocol mission_protocol_;
    mavlink::SignatureCheck signing_;
    bool signing_on_ = false;
    Home home_;
    uint8_t mission_peer_[2] = {0, 0};  // who the upload in progress is from
    Stream heartbeat_, position_stream_, sensors_;
    core::LogLevel text_level_ = core::LogLevel::Info;
    bool in_tap_ = false;
    uint32_t commands_ = 0;
    uint32_t commands_refused_ = 0;
    uint32_t not_for_us_ = 0;
};

}  // namespace mavlink_link
