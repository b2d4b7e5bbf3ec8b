#include "firmware/mavlink/messages.hpp"

#include <cstring>

#include "firmware/mavlink/wire.hpp"

namespace mavlink {
namespace {

// Starts a payload from zeros, so unset extension fields truncate away.
uint8_t* clear(uint8_t* out, size_t len) {
    std::memset(out, 0, len);
    return out;
}

}  // namespace

size_t pack(const Heartbeat& m, uint8_t* out) {
    uint8_t* p = clear(out, 9);
    put_u32(p, 0, m.custom_mode);
    put_u8(p, 4, m.type);
    put_u8(p, 5, m.autopilot);
    put_u8(p, 6, m.base_mode);
    put_u8(p, 7, m.system_status);
    put_u8(p, 8, m.mavlink_version);
    return 9;
}

void unpack(const Frame& f, Heartbeat& m) {
    const uint8_t* p = f.payload;
    m.custom_mode = get_u32(p, 0);
    m.type = get_u8(p, 4);
    m.autopilot = get_u8(p, 5);
    m.base_mode = get_u8(p, 6);
    m.system_status = get_u8(p, 7);
    m.mavlink_version = get_u8(p, 8);
}

size_t pack(const SysStatus& m, uint8_t* out) {
    uint8_t* p = clear(out, 43);
    put_u32(p, 0, m.sensors_present);
    put_u32(p, 4, m.sensors_enabled);
    put_u32(p, 8, m.sensors_health);
    put_u16(p, 12, m.load);
    put_u16(p, 14, m.voltage_battery);
    put_i16(p, 16, m.current_battery);
    put_u16(p, 18, m.drop_rate_comm);
    put_u16(p, 20, m.errors_comm);
    // errors_count1..4 (22..29) stay zero
    put_u8(p, 30, static_cast<uint8_t>(m.battery_remaining));
    // the *_extended sensor words (31..42) stay zero: no sensor beyond bit 31 here
    return 43;
}

size_t pack(const Attitude& m, uint8_t* out) {
    uint8_t* p = clear(out, 28);
    put_u32(p, 0, m.time_boot_ms);
    put_f32(p, 4, m.roll);
    put_f32(p, 8, m.pitch);
    put_f32(p, 12, m.yaw);
    put_f32(p, 16, m.rollspeed);
    put_f32(p, 20, m.pitchspeed);
    put_f32(p, 24, m.yawspeed);
    return 28;
}

size_t pack(const LocalPositionNed& m, uint8_t* out) {
    uint8_t* p = clear(out, 28);
    put_u32(p, 0, m.time_boot_ms);
    put_f32(p, 4, m.x);
    put_f32(p, 8, m.y);
    put_f32(p, 12, m.z);
    put_f32(p, 16, m.vx);
    put_f32(p, 20, m.vy);
    put_f32(p, 24, m.vz);
    return 28;
}

size_t pack(const GlobalPositionInt& m, uint8_t* out) {
    uint8_t* p = clear(out, 28);
    put_u32(p, 0, m.time_boot_ms);
    put_i32(p, 4, m.lat);
    put_i32(p, 8, m.lon);
    put_i32(p, 12, m.alt);
    put_i32(p, 16, m.relative_alt);
    put_i16(p, 20, m.vx);
    put_i16(p, 22, m.vy);
    put_i16(p, 24, m.vz);
    put_u16(p, 26, m.hdg);
    return 28;
}

size_t pack(const DistanceSensor& m, uint8_t* out) {
    uint8_t* p = clear(out, 39);
    put_u32(p, 0, m.time_boot_ms);
    put_u16(p, 4, m.min_distance);
    put_u16(p, 6, m.max_distance);
    put_u16(p, 8, m.current_distance);
    put_u8(p, 10, m.type);
    put_u8(p, 11, m.id);
    put_u8(p, 12, m.orientation);
    put_u8(p, 13, m.covariance);
    // extensions (fov, quaternion, signal quality) zero: "unknown"
    return 39;
}

size_t pack(const GimbalDeviceAttitudeStatus& m, uint8_t* out) {
    uint8_t* p = clear(out, 49);
    put_u32(p, 0, m.time_boot_ms);
    for (size_t k = 0; k < 4; ++k) put_f32(p, 4 + 4 * k, m.q[k]);
    put_f32(p, 20, m.angular_velocity_x);
    put_f32(p, 24, m.angular_velocity_y);
    put_f32(p, 28, m.angular_velocity_z);
    put_u32(p, 32, m.failure_flags);
    put_u16(p, 36, m.flags);
    put_u8(p, 38, m.target_system);
    put_u8(p, 39, m.target_component);
    return 49;
}

size_t pack(const LandingTarget& m, uint8_t* out) {
    uint8_t* p = clear(out, 60);
    put_u64(p, 0, m.time_usec);
    put_f32(p, 8, m.angle_x);
    put_f32(p, 12, m.angle_y);
    put_f32(p, 16, m.distance);
    put_f32(p, 20, m.size_x);
    put_f32(p, 24, m.size_y);
    put_u8(p, 28, m.target_num);
    put_u8(p, 29, m.frame);
    put_f32(p, 30, m.x);
    put_f32(p, 34, m.y);
    put_f32(p, 38, m.z);
    for (size_t k = 0; k < 4; ++k) put_f32(p, 42 + 4 * k, m.q[k]);
    put_u8(p, 58, m.type);
    put_u8(p, 59, m.position_valid);
    return 60;
}

size_t pack(const Statustext& m, uint8_t* out) {
    uint8_t* p = clear(out, 54);
    put_u8(p, 0, m.severity);
    put_chars(p, 1, Statustext::kTextLen, m.text);
    return 54;
}

size_t pack(const ParamValue& m, uint8_t* out) {
    uint8_t* p = clear(out, 25);
    put_f32(p, 0, m.value);
    put_u16(p, 4, m.count);
    put_u16(p, 6, m.index);
    put_chars(p, 8, ParamValue::kIdLen, m.id);
    put_u8(p, 24, m.type);
    return 25;
}

size_t pack(const ParamSet& m, uint8_t* out) {
    uint8_t* p = clear(out, 23);
    put_f32(p, 0, m.value);
    put_u8(p, 4, m.target_system);
    put_u8(p, 5, m.target_component);
    put_chars(p, 6, ParamValue::kIdLen, m.id);
    put_u8(p, 22, m.type);
    return 23;
}

void unpack(const Frame& f, ParamSet& m) {
    const uint8_t* p = f.payload;
    m.value = get_f32(p, 0);
    m.target_system = get_u8(p, 4);
    m.target_component = get_u8(p, 5);
    get_chars(p, 6, ParamValue::kIdLen, m.id);
    m.type = get_u8(p, 22);
}

void unpack(const Frame& f, ParamRequestRead& m) {
    const uint8_t* p = f.payload;
    m.index = get_i16(p, 0);
    m.target_system = get_u8(p, 2);
    m.target_component = get_u8(p, 3);
    get_chars(p, 4, ParamValue::kIdLen, m.id);
}

void unpack(const Frame& f, TargetOnly& m) {
    m.target_system = get_u8(f.payload, 0);
    m.target_component = get_u8(f.payload, 1);
}

size_t pack(const CommandLong& m, uint8_t* out) {
    uint8_t* p = clear(out, 33);
    for (size_t k = 0; k < 7; ++k) put_f32(p, 4 * k, m.param[k]);
    put_u16(p, 28, m.command);
    put_u8(p, 30, m.target_system);
    put_u8(p, 31, m.target_component);
    put_u8(p, 32, m.confirmation);
    return 33;
}

void unpack(const Frame& f, CommandLong& m) {
    const uint8_t* p = f.payload;
    for (size_t k = 0; k < 7; ++k) m.param[k] = get_f32(p, 4 * k);
    m.command = get_u16(p, 28);
    m.target_system = get_u8(p, 30);
    m.target_component = get_u8(p, 31);
    m.confirmation = get_u8(p, 32);
}

size_t pack(const CommandAck& m, uint8_t* out) {
    uint8_t* p = clear(out, 10);
    put_u16(p, 0, m.command);
    put_u8(p, 2, m.result);
    put_u8(p, 3, m.progress);
    put_i32(p, 4, m.result_param2);
    put_u8(p, 8, m.target_system);
    put_u8(p, 9, m.target_component);
    return 10;
}

void unpack(const Frame& f, CommandAck& m) {
    const uint8_t* p = f.payload;
    m.command = get_u16(p, 0);
    m.result = get_u8(p, 2);
    m.progress = get_u8(p, 3);
    m.result_param2 = get_i32(p, 4);
    m.target_system = get_u8(p, 8);
    m.target_component = get_u8(p, 9);
}

size_t pack(const MissionCount& m, uint8_t* out) {
    uint8_t* p = clear(out, 9);
    put_u16(p, 0, m.count);
    put_u8(p, 2, m.target_system);
    put_u8(p, 3, m.target_component);
    put_u8(p, 4, m.mission_type);
    put_u32(p, 5, m.opaque_id);
    return 9;
}

void unpack(const Frame& f, MissionCount& m) {
    const uint8_t* p = f.payload;
    m.count = get_u16(p, 0);
    m.target_system = get_u8(p, 2);
    m.target_component = get_u8(p, 3);
    m.mission_type = get_u8(p, 4);
    m.opaque_id = get_u32(p, 5);
}

size_t pack(const MissionRequestInt& m, uint8_t* out) {
    uint8_t* p = clear(out, 5);
    put_u16(p, 0, m.seq);
    put_u8(p, 2, m.target_system);
    put_u8(p, 3, m.target_component);
    put_u8(p, 4, m.mission_type);
    return 5;
}

void unpack(const Frame& f, MissionRequestInt& m) {
    const uint8_t* p = f.payload;
    m.seq = get_u16(p, 0);
    m.target_system = get_u8(p, 2);
    m.target_component = get_u8(p, 3);
    m.mission_type = get_u8(p, 4);
}

size_t pack(const MissionItemInt& m, uint8_t* out) {
    uint8_t* p = clear(out, 38);
    for (size_t k = 0; k < 4; ++k) put_f32(p, 4 * k, m.param[k]);
    put_i32(p, 16, m.x);
    put_i32(p, 20, m.y);
    put_f32(p, 24, m.z);
    put_u16(p, 28, m.seq);
    put_u16(p, 30, m.command);
    put_u8(p, 32, m.target_system);
    put_u8(p, 33, m.target_component);
    put_u8(p, 34, m.frame);
    put_u8(p, 35, m.current);
    put_u8(p, 36, m.autocontinue);
    put_u8(p, 37, m.mission_type);
    return 38;
}

void unpack(const Frame& f, MissionItemInt& m) {
    const uint8_t* p = f.payload;
    for (size_t k = 0; k < 4; ++k) m.param[k] = get_f32(p, 4 * k);
    m.x = get_i32(p, 16);
    m.y = get_i32(p, 20);
    m.z = get_f32(p, 24);
    m.seq = get_u16(p, 28);
    m.command = get_u16(p, 30);
    m.target_system = get_u8(p, 32);
    m.target_component = get_u8(p, 33);
    m.frame = get_u8(p, 34);
    m.current = get_u8(p, 35);
    m.autocontinue = get_u8(p, 36);
    m.mission_type = get_u8(p, 37);
}

size_t pack(const MissionAck& m, uint8_t* out) {
    uint8_t* p = clear(out, 8);
    put_u8(p, 0, m.target_system);
    put_u8(p, 1, m.target_component);
    put_u8(p, 2, m.type);
    put_u8(p, 3, m.mission_type);
    put_u32(p, 4, m.opaque_id);
    return 8;
}

void unpack(const Frame& f, MissionAck& m) {
    const uint8_t* p = f.payload;
    m.target_system = get_u8(p, 0);
    m.target_component = get_u8(p, 1);
    m.type = get_u8(p, 2);
    m.mission_type = get_u8(p, 3);
    m.opaque_id = get_u32(p, 4);
}

void unpack(const Frame& f, MissionTarget& m) {
    m.target_system = get_u8(f.payload, 0);
    m.target_component = get_u8(f.payload, 1);
    m.mission_type = get_u8(f.payload, 2);
}

}  // namespace mavlink
