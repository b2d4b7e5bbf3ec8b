#include "firmware/modules/mavlink/mavlink_module.hpp"

#include <cstring>

#include "firmware/core/format.hpp"

#include "firmware/modules/mavlink/commands.hpp"

namespace mavlink_link {
namespace {

using P = MavlinkModule::Params;

constexpr core::ParamField<P> kParams[] = {
    core::param(&P::sysid, "MAV_SYS_ID", 1, 1, 254, "", "MAVLink system ID of this vehicle"),
    core::param(&P::compid, "MAV_COMP_ID", 1, 1, 254, "", "MAVLink component ID of the autopilot"),
    core::param(&P::heartbeat_hz, "MAV_HB_RATE", 1.f, 0.f, 10.f, "Hz", "HEARTBEAT and SYS_STATUS rate (0: off)"),
    core::param(&P::position_hz, "MAV_POS_RATE", 10.f, 0.f, 50.f, "Hz",
                "ATTITUDE, LOCAL_POSITION_NED, GLOBAL_POSITION_INT rate (0: off)"),
    core::param(&P::sensors_hz, "MAV_SENS_RATE", 5.f, 0.f, 50.f, "Hz",
                "DISTANCE_SENSOR, GIMBAL_DEVICE_ATTITUDE_STATUS, LANDING_TARGET rate"),
    // Float degrees: 1e-6 degree steps near 46 degrees (0.4 m), a fixed offset of the whole
    // flight, not noise.
    core::param(&P::home_lat, "MAV_HOME_LAT", 46.5191f, -90.f, 90.f, "deg", "latitude of the local NED origin"),
    core::param(&P::home_lon, "MAV_HOME_LON", 6.5668f, -180.f, 180.f, "deg", "longitude of the local NED origin"),
    core::param(&P::home_alt, "MAV_HOME_ALT", 380.f, -500.f, 9000.f, "m", "altitude (AMSL) of the local NED origin"),
    core::param(&P::text_level, "MAV_TXT_LVL", 1, 0, 4, "", "log lines sent as STATUSTEXT from: 0 debug .. 3 error, 4 none"),
    core::param(&P::sign_enable, "MAV_SIGN_EN", 0, 0, 1, "", "1: only frames signed with MAV_SIGN_K* accepted"),
#define DC_SIGN_KEY(n) \
    core::param(&P::k##n, "MAV_SIGN_K" #n, 0, 0, 65535, "", "signing key, bytes 2x" #n " and 2x" #n "+1 (LE)")
    DC_SIGN_KEY(0),
    DC_SIGN_KEY(1),
    DC_SIGN_KEY(2),
    DC_SIGN_KEY(3),
    DC_SIGN_KEY(4),
    DC_SIGN_KEY(5),
    DC_SIGN_KEY(6),
    DC_SIGN_KEY(7),
    DC_SIGN_KEY(8),
    DC_SIGN_KEY(9),
    DC_SIGN_KEY(10),
    DC_SIGN_KEY(11),
    DC_SIGN_KEY(12),
    DC_SIGN_KEY(13),
    DC_SIGN_KEY(14),
    DC_SIGN_KEY(15),
#undef DC_SIGN_KEY
};

constexpr core::IntParam P::*kKeyWords[16] = {&P::k0, &P::k1, &P::k2, &P::k3, &P::k4, &P::k5, &P::k6, &P::k7,
                                              &P::k8, &P::k9, &P::k10, &P::k11, &P::k12, &P::k13, &P::k14, &P::k15};

uint64_t period_us(float hz) { return hz > 0.f ? static_cast<uint64_t>(1e6f / hz) : 0; }

// MAV_SEVERITY of a log level.
uint8_t severity(core::LogLevel level) {
    switch (level) {
        case core::LogLevel::Debug: return 7;
        case core::LogLevel::Info: return 6;
        case core::LogLevel::Warn: return 4;
        default: return 3;
    }
}

}  // namespace

MavlinkModule::MavlinkModule(const modules::ModuleContext& c)
    : vehicle_status_(c.topics.vehicle_status), mission_status_(c.topics.mission_status),
      failsafe_(c.topics.failsafe_status), estimator_(c.topics.estimator_status), attitude_(c.topics.vehicle_attitude),
      position_(c.topics.vehicle_local_position), distance_(c.topics.distance_sensor), gimbal_(c.topics.gimbal_status),
      track_(c.topics.target_position_ned_filtered), vehicle_command_(c.topics.vehicle_command),
      mission_command_(c.topics.mission_command), registry_(c.params), clock_(c.clock), param_protocol_(c.params),
      mission_protocol_(c.params) {}

MavlinkModule::~MavlinkModule() {
    core::Log::remove_tap(this);
}

bool MavlinkModule::init() {
    if (!params_.add(registry_, kParams, p_)) return false;
    // Without the trajectory's parameters (a vehicle, or a test, without it) uploads are refused.
    mission_protocol_.bind();
    configure();
    return true;
}

void MavlinkModule::attach(hal::Serial* serial, bool datagrams) {
    link_.attach(serial, datagrams);
    // Only a vehicle with a link formats its log lines a second time.
    if (serial != nullptr) {
        core::Log::add_tap(this);
    } else {
        core::Log::remove_tap(this);
    }
}

void MavlinkModule::configure() {
    link_.set_ids(static_cast<uint8_t>(params_.get(p_.sysid)), static_cast<uint8_t>(params_.get(p_.compid)));
    heartbeat_.period_us = period_us(params_.get(p_.heartbeat_hz));
    position_stream_.period_us = period_us(params_.get(p_.position_hz));
    sensors_.period_us = period_us(params_.get(p_.sensors_hz));
    home_.lat_deg = static_cast<double>(params_.get(p_.home_lat));
    home_.lon_deg = static_cast<double>(params_.get(p_.home_lon));
    home_.alt_m = params_.get(p_.home_alt);
    text_level_ = static_cast<core::LogLevel>(params_.get(p_.text_level));
    mission_protocol_.set_home(home_);
    signing_on_ = params_.get(p_.sign_enable) != 0;
    uint8_t key[mavlink::kSigningKeyLen];
    for (size_t k = 0; k < 16; ++k) {
        const auto word = static_cast<uint16_t>(params_.get(p_.*kKeyWords[k]));
        key[2 * k] = static_cast<uint8_t>(word & 0xFF);
        key[2 * k + 1] = static_cast<uint8_t>(word >> 8);
    }
    signing_.set_key(key);
}

template <class Message>
bool MavlinkModule::send(uint32_t msgid, const Message& m) {
    uint8_t payload[mavlink::kMaxPayload];
    const size_t len = mavlink::pack(m, payload);
    return link_.send(msgid, payload, len);
}

void MavlinkModule::update() {
    if (!link_.attached()) return;
    if (params_.changed()) configure();
    link_.receive(kRxBytesPerTick, [this](const mavlink::Frame& f) { handle(f); });
    const uint64_t now = clock_.now_us();
    send_streams(now);
    reply(mission_protocol_.poll(now), mission_peer_[0], mission_peer_[1]);
    mavlink::ParamValue v;
    for (size_t k = 0; k < kParamsPerTick && param_protocol_.next(v); ++k) {
        // A list outruns a slow UART (8 values a run at 50 Hz is 15 KB/s): what does not fit now
        // goes next run, so the ground station gets the whole table without asking again.
        if (!send(mavlink::kParamValue, v)) {
            param_protocol_.unsend();
            break;
        }
    }
}

bool MavlinkModule::due(Stream& s, uint64_t now) {
    if (s.period_us == 0 || now < s.next_us) return false;
    // Due times advance by whole periods, so a rate holds on average; after a long gap the
    // stream restarts from now rather than bursting.
    s.next_us += s.period_us;
    if (s.next_us <= now) s.next_us = now + s.period_us;
    return true;
}

void MavlinkModule::send_streams(uint64_t now) {
    const uint32_t ms = static_cast<uint32_t>(now / 1000);
    if (due(heartbeat_, now)) {
        send(mavlink::kHeartbeat, heartbeat(vehicle_status_.peek(), mission_status_.peek(), failsafe_.peek()));
        send(mavlink::kSysStatus, sys_status(estimator_.peek(), estimator_.published(), failsafe_.peek(), 0));
    }
    if (due(position_stream_, now)) {
        if (attitude_.published()) send(mavlink::kAttitude, attitude(attitude_.peek(), ms));
        if (position_.published() && position_.peek().valid) {
            send(mavlink::kLocalPositionNed, local_position(position_.peek(), ms));
            send(mavlink::kGlobalPositionInt, global_position(position_.peek(), attitude_.peek(), home_, ms));
        }
    }
    if (due(sensors_, now)) {
        if (distance_.published()) send(mavlink::kDistanceSensor, distance_sensor(distance_.peek(), ms));
        if (gimbal_.published()) send(mavlink::kGimbalDeviceAttitudeStatus, gimbal_status(gimbal_.peek(), ms));
        if (track_.published() && track_.peek().valid) {
            send(mavlink::kLandingTarget, landing_target(track_.peek(), position_.peek(), now));
        }
    }
}

bool MavlinkModule::for_us(uint8_t target_system, uint8_t target_component) const {
    // 0 is the broadcast address of both.
    const mavlink::Sender& me = link_.sender();
    return (target_system == 0 || target_system == me.sysid) &&
           (target_component == 0 || target_component == me.compid);
}

void MavlinkModule::handle(const mavlink::Frame& f) {
    // With signing on, nothing unsigned, badly signed or replayed is acted on (counted by verdict).
    if (signing_on_ && signing_.check(f) != mavlink::SignatureCheck::Verdict::Accepted) return;
    switch (f.msgid) {
        case mavlink::kParamRequestList: {
            mavlink::TargetOnly t;
            mavlink::unpack(f, t);
            if (for_us(t.target_system, t.target_component)) {
                param_protocol_.request_list();
            } else {
                ++not_for_us_;
            }
            break;
        }
        case mavlink::kParamRequestRead: {
            mavlink::ParamRequestRead r;
            mavlink::unpack(f, r);
            if (!for_us(r.target_system, r.target_component)) {
                ++not_for_us_;
                break;
            }
            mavlink::ParamValue v;
            if (param_protocol_.read(r, v)) send(mavlink::kParamValue, v);
            break;
        }
        case mavlink::kParamSet: on_param_set(f); break;
        case mavlink::kCommandLong: on_command(f); break;
        default: on_mission(f); break;  // else heartbeats of ground stations and the like: no answer
    }
}

void MavlinkModule::on_mission(const mavlink::Frame& f) {
    const uint64_t now = clock_.now_us();
    MissionProtocol::Reply r;
    switch (f.msgid) {
        case mavlink::kMissionCount: {
            mavlink::MissionCount m;
            mavlink::unpack(f, m);
            if (!for_us(m.target_system, m.target_component)) return not_for_us();
            mission_peer_[0] = f.sysid;
            mission_peer_[1] = f.compid;
            r = mission_protocol_.on_count(m, now);
            break;
        }
        case mavlink::kMissionItemInt: {
            mavlink::MissionItemInt m;
            mavlink::unpack(f, m);
            if (!for_us(m.target_system, m.target_component)) return not_for_us();
            r = mission_protocol_.on_item(m, now);
            break;
        }
        case mavlink::kMissionRequestList:
        case mavlink::kMissionClearAll: {
            mavlink::MissionTarget m;
            mavlink::unpack(f, m);
            if (!for_us(m.target_system, m.target_component)) return not_for_us();
            r = f.msgid == mavlink::kMissionClearAll ? mission_protocol_.on_clear(m) : mission_protocol_.on_request_list(m);
            break;
        }
        case mavlink::kMissionRequestInt: {
            mavlink::MissionRequestInt m;
            mavlink::unpack(f, m);
            if (!for_us(m.target_system, m.target_component)) return not_for_us();
            r = mission_protocol_.on_request(m);
            break;
        }
        default: return;  // MISSION_ACK of a download, heartbeats...: nothing to answer
    }
    reply(r, f.sysid, f.compid);
}

void MavlinkModule::reply(const MissionProtocol::Reply& r, uint8_t sysid, uint8_t compid) {
    using K = MissionProtocol::Reply::Kind;
    switch (r.kind) {
        case K::None: return;
        case K::Count: {
            mavlink::MissionCount m = r.count;
            m.target_system = sysid;
            m.target_component = compid;
            send(mavlink::kMissionCount, m);
            return;
        }
        case K::Request: {
            mavlink::MissionRequestInt m = r.request;
            m.target_system = sysid;
            m.target_component = compid;
            send(mavlink::kMissionRequestInt, m);
            return;
        }
        case K::Item: {
            mavlink::MissionItemInt m = r.item;
            m.target_system = sysid;
            m.target_component = compid;
            send(mavlink::kMissionItemInt, m);
            return;
        }
        case K::Ack: {
            mavlink::MissionAck m = r.ack;
            m.target_system = sysid;
            m.target_component = compid;
            send(mavlink::kMissionAck, m);
            if (m.type != mission_result::kAccepted) {
                char text[mavlink::Statustext::kTextLen + 1];
                core::format(text, sizeof(text), "mission: upload refused (MAV_MISSION_RESULT %u)", m.type);
                statustext(4, text);
            }
            return;
        }
    }
}

void MavlinkModule::on_param_set(const mavlink::Frame& f) {
    mavlink::ParamSet s;
    mavlink::unpack(f, s);
    if (!for_us(s.target_system, s.target_component)) {
        ++not_for_us_;
        return;
    }
    mavlink::ParamValue v;
    char reason[mavlink::Statustext::kTextLen + 1];
    const core::ParamSetResult r = param_protocol_.set(s, v, reason, sizeof(reason));
    // The protocol's answer to a set is the value the parameter has now; a refusal says why too.
    if (r != core::ParamSetResult::UnknownName) send(mavlink::kParamValue, v);
    if (r != core::ParamSetResult::Ok) statustext(4, reason);
}

void MavlinkModule::on_command(const mavlink::Frame& f) {
    mavlink::CommandLong c;
    mavlink::unpack(f, c);
    if (!for_us(c.target_system, c.target_component)) {
        ++not_for_us_;
        return;
    }
    ++commands_;
    const CommandDecision d = decide(c);
    const uint64_t now = clock_.now_us();
    if (d.vehicle != msg::VehicleCommand::Command::None) {
        msg::VehicleCommand vc;
        vc.timestamp_us = now;
        vc.command = d.vehicle;
        vc.param = d.vehicle_param;
        vehicle_command_.publish(vc);
    }
    if (d.mission.request != msg::MissionCommand::Request::None) {
        msg::MissionCommand mc = d.mission;
        mc.timestamp_us = now;
        mission_command_.publish(mc);
    }
    if (d.result != kResultAccepted) ++commands_refused_;
    if (d.reason != nullptr) statustext(4, d.reason);
    mavlink::CommandAck ack;
    ack.command = c.command;
    ack.result = d.result;
    ack.target_system = f.sysid;
    ack.target_component = f.compid;
    send(mavlink::kCommandAck, ack);
}

void MavlinkModule::statustext(uint8_t sev, const char* text) {
    mavlink::Statustext st;
    st.severity = sev;
    std::strncpy(st.text, text, mavlink::Statustext::kTextLen);
    st.text[mavlink::Statustext::kTextLen] = '\0';
    send(mavlink::kStatustext, st);
}

void MavlinkModule::line(core::LogLevel level, const char* text) {
    // A line logged while a STATUSTEXT is being sent (by the serial, say) is not sent again.
    if (!link_.attached() || level < text_level_ || in_tap_) return;
    in_tap_ = true;
    statustext(severity(level), text);
    in_tap_ = false;
}

core::ConsoleCommand MavlinkModule::console_command() {
    return core::ConsoleCommand{"mavlink", "mavlink: link state and counters (frames, drops and why)",
                                &MavlinkModule::run, this};
}

bool MavlinkModule::run(void* context, const core::Args& args, core::Printer& out) {
    const MavlinkModule& self = *static_cast<const MavlinkModule*>(context);
    if (args.count != 1) {
        out.print("usage: mavlink\n");
        return false;
    }
    if (!self.link_.attached()) {
        out.print("mavlink: no link on this vehicle (SITL: --mavlink udp:HOST:PORT)\n");
        return true;
    }
    const mavlink::ParserCounters& rx = self.link_.rx_counters();
    const LinkCounters& tx = self.link_.counters();
    const mavlink::Sender& me = self.link_.sender();
    out.printf("mavlink: system %u component %u, tx seq %u\n", me.sysid, me.compid, me.seq);
    out.printf("  tx frames %lu dropped %lu\n", static_cast<unsigned long>(tx.tx_frames),
               static_cast<unsigned long>(tx.tx_dropped));
    out.printf("  rx bytes %lu frames %lu (v1 %lu, signed %lu)\n", static_cast<unsigned long>(tx.rx_bytes),
               static_cast<unsigned long>(rx.frames), static_cast<unsigned long>(rx.v1_frames),
               static_cast<unsigned long>(rx.signed_frames));
    out.printf("  dropped: bad_crc %lu unknown_msg %lu truncated %lu overlong %lu bad_flags %lu noise_bytes %lu\n",
               static_cast<unsigned long>(rx.bad_crc), static_cast<unsigned long>(rx.unknown_msg),
               static_cast<unsigned long>(rx.truncated), static_cast<unsigned long>(rx.overlong),
               static_cast<unsigned long>(rx.bad_flags), static_cast<unsigned long>(rx.noise_bytes));
    const mavlink::SigningCounters& sc = self.signing_.counters();
    out.printf("  signing %s: accepted %lu unsigned %lu bad_signature %lu replayed %lu\n", self.signing_on_ ? "on" : "off",
               static_cast<unsigned long>(sc.accepted), static_cast<unsigned long>(sc.unsigned_refused),
               static_cast<unsigned long>(sc.bad_signature), static_cast<unsigned long>(sc.replayed));
    out.printf("  commands %lu refused %lu, not for this vehicle %lu\n", static_cast<unsigned long>(self.commands_),
               static_cast<unsigned long>(self.commands_refused_), static_cast<unsigned long>(self.not_for_us_));
    return true;
}

}  // namespace mavlink_link
