#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/mavlink/frame.hpp"

namespace mavlink {

// The messages this firmware sends and reads, as plain structs, with their payload layout
// (common.xml: fields ordered by size, largest first, extensions after in declared order).
// pack_*() writes the full payload (extensions included) into out[kMaxPayload] and returns its
// length; unpack_*() reads a received frame, whose payload is already zero-extended.

struct Heartbeat {
    uint32_t custom_mode = 0;
    uint8_t type = 0;
    uint8_t autopilot = 0;
    uint8_t base_mode = 0;
    uint8_t system_status = 0;
    uint8_t mavlink_version = 3;
};
size_t pack(const Heartbeat& m, uint8_t* out);
void unpack(const Frame& f, Heartbeat& m);

struct SysStatus {
    uint32_t sensors_present = 0;
    uint32_t sensors_enabled = 0;
    uint32_t sensors_health = 0;
    uint16_t load = 0;                  // d%
    uint16_t voltage_battery = 0xFFFF;  // mV, UINT16_MAX: not sent by this vehicle
    int16_t current_battery = -1;       // cA, -1: not sent
    uint16_t drop_rate_comm = 0;
    uint16_t errors_comm = 0;
    int8_t battery_remaining = -1;  // %, -1: not sent
};
size_t pack(const SysStatus& m, uint8_t* out);

struct Attitude {
    uint32_t time_boot_ms = 0;
    float roll = 0, pitch = 0, yaw = 0;
    float rollspeed = 0, pitchspeed = 0, yawspeed = 0;
};
size_t pack(const Attitude& m, uint8_t* out);

struct LocalPositionNed {
    uint32_t time_boot_ms = 0;
    float x = 0, y = 0, z = 0;
    float vx = 0, vy = 0, vz = 0;
};
size_t pack(const LocalPositionNed& m, uint8_t* out);

struct GlobalPositionInt {
    uint32_t time_boot_ms = 0;
    int32_t lat = 0, lon = 0;        // degE7
    int32_t alt = 0;                 // mm above mean sea level
    int32_t relative_alt = 0;        // mm above home
    int16_t vx = 0, vy = 0, vz = 0;  // cm/s, NED
    uint16_t hdg = 0xFFFF;           // cdeg, UINT16_MAX: unknown
};
size_t pack(const GlobalPositionInt& m, uint8_t* out);

struct DistanceSensor {
    uint32_t time_boot_ms = 0;
    uint16_t min_distance = 0, max_distance = 0, current_distance = 0;  // cm
    uint8_t type = 1;                                                   // MAV_DISTANCE_SENSOR_ULTRASOUND
    uint8_t id = 0;
    uint8_t orientation = 25;  // MAV_SENSOR_ROTATION_PITCH_270: facing down
    uint8_t covariance = 255;  // unknown
};
size_t pack(const DistanceSensor& m, uint8_t* out);

struct GimbalDeviceAttitudeStatus {
    uint32_t time_boot_ms = 0;
    float q[4] = {1, 0, 0, 0};  // w, x, y, z
    float angular_velocity_x = 0, angular_velocity_y = 0, angular_velocity_z = 0;
    uint32_t failure_flags = 0;
    uint16_t flags = 0;
    uint8_t target_system = 0, target_component = 0;
};
size_t pack(const GimbalDeviceAttitudeStatus& m, uint8_t* out);

struct LandingTarget {
    uint64_t time_usec = 0;
    float angle_x = 0, angle_y = 0, distance = 0, size_x = 0, size_y = 0;
    uint8_t target_num = 0;
    uint8_t frame = 1;  // MAV_FRAME_LOCAL_NED
    float x = 0, y = 0, z = 0;
    float q[4] = {1, 0, 0, 0};
    uint8_t type = 0;
    uint8_t position_valid = 0;
};
size_t pack(const LandingTarget& m, uint8_t* out);

struct Statustext {
    static constexpr size_t kTextLen = 50;
    uint8_t severity = 6;  // MAV_SEVERITY_INFO
    char text[kTextLen + 1] = {};
};
size_t pack(const Statustext& m, uint8_t* out);

struct ParamValue {
    static constexpr size_t kIdLen = 16;
    float value = 0;
    uint16_t count = 0;
    uint16_t index = 0;
    char id[kIdLen + 1] = {};
    uint8_t type = 9;  // MAV_PARAM_TYPE_REAL32
};
size_t pack(const ParamValue& m, uint8_t* out);

struct ParamSet {
    float value = 0;
    uint8_t target_system = 0, target_component = 0;
    char id[ParamValue::kIdLen + 1] = {};
    uint8_t type = 0;
};
size_t pack(const ParamSet& m, uint8_t* out);
void unpack(const Frame& f, ParamSet& m);

struct ParamRequestRead {
    int16_t index = -1;  // -1: by name
    uint8_t target_system = 0, target_component = 0;
    char id[ParamValue::kIdLen + 1] = {};
};
void unpack(const Frame& f, ParamRequestRead& m);

struct TargetOnly {  // PARAM_REQUEST_LIST, MISSION_REQUEST_LIST, MISSION_CLEAR_ALL
    uint8_t target_system = 0, target_component = 0;
};
void unpack(const Frame& f, TargetOnly& m);

struct CommandLong {
    float param[7] = {};
    uint16_t command = 0;
    uint8_t target_system = 0, target_component = 0;
    uint8_t confirmation = 0;
};
size_t pack(const CommandLong& m, uint8_t* out);
void unpack(const Frame& f, CommandLong& m);

struct CommandAck {
    uint16_t command = 0;
    uint8_t result = 0;
    uint8_t progress = 0;
    int32_t result_param2 = 0;
    uint8_t target_system = 0, target_component = 0;
};
size_t pack(const CommandAck& m, uint8_t* out);
void unpack(const Frame& f, CommandAck& m);

// The mission protocol. mission_type 0 is MAV_MISSION_TYPE_MISSION (the waypoints).
struct MissionCount {
    uint16_t count = 0;
    uint8_t target_system = 0, target_component = 0;
    uint8_t mission_type = 0;
    uint32_t opaque_id = 0;
};
size_t pack(const MissionCount& m, uint8_t* out);
void unpack(const Frame& f, MissionCount& m);

struct MissionRequestInt {
    uint16_t seq = 0;
    uint8_t target_system = 0, target_component = 0;
    uint8_t mission_type = 0;
};
size_t pack(const MissionRequestInt& m, uint8_t* out);
void unpack(const Frame& f, MissionRequestInt& m);

struct MissionItemInt {
    float param[4] = {};
    int32_t x = 0, y = 0;  // local frames: metres x 1e4; global: degE7
    float z = 0;
    uint16_t seq = 0;
    uint16_t command = 0;
    uint8_t target_system = 0, target_component = 0;
    uint8_t frame = 0;
    uint8_t current = 0;
    uint8_t autocontinue = 0;
    uint8_t mission_type = 0;
};
size_t pack(const MissionItemInt& m, uint8_t* out);
void unpack(const Frame& f, MissionItemInt& m);

struct MissionAck {
    uint8_t target_system = 0, target_component = 0;
    uint8_t type = 0;  // MAV_MISSION_RESULT
    uint8_t mission_type = 0;
    uint32_t opaque_id = 0;
};
size_t pack(const MissionAck& m, uint8_t* out);
void unpack(const Frame& f, MissionAck& m);

// MISSION_REQUEST_LIST and MISSION_CLEAR_ALL: the target and the mission type.
struct MissionTarget {
    uint8_t target_system = 0, target_component = 0;
    uint8_t mission_type = 0;
};
void unpack(const Frame& f, MissionTarget& m);

}  // namespace mavlink
