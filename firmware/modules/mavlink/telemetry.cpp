#include "firmware/modules/mavlink/telemetry.hpp"

#include <cmath>

#include "firmware/modules/mavlink/frames.hpp"

namespace mavlink_link {
namespace {

constexpr double kPi = 3.14159265358979323846;

int16_t to_cm_s(float v) {
    const float cm = std::round(v * 100.f);
    if (!(cm > -32767.f)) return -32767;
    if (!(cm < 32767.f)) return 32767;
    return static_cast<int16_t>(cm);
}

uint16_t to_cm(float m) {
    const float cm = std::round(m * 100.f);
    if (!(cm > 0.f)) return 0;
    if (!(cm < 65535.f)) return 65535;
    return static_cast<uint16_t>(cm);
}

uint8_t failsafe_bit(msg::FailsafeCondition c) { return static_cast<uint8_t>(1u << static_cast<uint8_t>(c)); }

}  // namespace

mavlink::Heartbeat heartbeat(const msg::VehicleStatus& vs, const msg::MissionStatus& ms, const msg::FailsafeStatus& fs) {
    using Mode = msg::VehicleStatus::Mode;
    mavlink::Heartbeat hb;
    hb.type = kMavTypeQuadrotor;
    hb.autopilot = kMavAutopilotGeneric;
    hb.base_mode = kModeFlagCustom;
    if (vs.armed) hb.base_mode |= kModeFlagArmed;
    if (msg::is_flight_mode(vs.mode)) hb.base_mode |= kModeFlagStabilize;
    if (vs.mode == Mode::Offboard) hb.base_mode |= kModeFlagGuided;
    if (ms.full_mission) hb.base_mode |= kModeFlagAuto;
    hb.custom_mode = static_cast<uint32_t>(vs.mode) | (static_cast<uint32_t>(ms.phase) << 8);
    hb.system_status = fs.triggered_mask != 0 ? kStateCritical : vs.armed ? kStateActive
                                                                          : kStateStandby;
    hb.mavlink_version = 3;
    return hb;
}

mavlink::SysStatus sys_status(const msg::EstimatorStatus& es, bool estimator_seen, const msg::FailsafeStatus& fs,
                              uint16_t load_permille) {
    using C = msg::FailsafeCondition;
    using namespace sensor;
    const uint32_t present =
        kGyro | kAccel | kGps | kLaser | kRateControl | kAttitude | kYaw | kAltitude | kPosition | kMotors | kAhrs;
    uint32_t health = present;
    if (!estimator_seen || !es.healthy) health &= ~(kAhrs | kGyro | kAccel);
    if ((fs.raised_mask & failsafe_bit(C::Navigation)) != 0) health &= ~(kGps | kPosition);
    if ((fs.raised_mask & failsafe_bit(C::Sonar)) != 0) health &= ~kLaser;
    if ((fs.raised_mask & failsafe_bit(C::Attitude)) != 0) health &= ~(kRateControl | kAttitude | kYaw);
    mavlink::SysStatus st;
    st.sensors_present = present;
    st.sensors_enabled = present;
    st.sensors_health = health;
    st.load = load_permille;
    return st;
}

void euler_from_quaternion(const float q[4], float& roll, float& pitch, float& yaw) {
    const float w = q[0], x = q[1], y = q[2], z = q[3];
    roll = std::atan2(2.f * (w * x + y * z), 1.f - 2.f * (x * x + y * y));
    const float s = 2.f * (w * y - z * x);
    pitch = std::asin(s > 1.f ? 1.f : (s < -1.f ? -1.f : s));
    yaw = std::atan2(2.f * (w * z + x * y), 1.f - 2.f * (y * y + z * z));
}

mavlink::Attitude attitude(const msg::VehicleAttitude& a, uint32_t time_boot_ms) {
    mavlink::Attitude m;
    m.time_boot_ms = time_boot_ms;
    euler_from_quaternion(a.q, m.roll, m.pitch, m.yaw);
    m.rollspeed = a.rates_rad_s[0];
    m.pitchspeed = a.rates_rad_s[1];
    m.yawspeed = a.rates_rad_s[2];
    return m;
}

mavlink::LocalPositionNed local_position(const msg::VehicleLocalPosition& p, uint32_t time_boot_ms) {
    mavlink::LocalPositionNed m;
    m.time_boot_ms = time_boot_ms;
    m.x = p.position_m[0];
    m.y = p.position_m[1];
    m.z = p.position_m[2];
    m.vx = p.velocity_m_s[0];
    m.vy = p.velocity_m_s[1];
    m.vz = p.velocity_m_s[2];
    return m;
}

mavlink::GlobalPositionInt global_position(const msg::VehicleLocalPosition& p, const msg::VehicleAttitude& a,
                                           const Home& home, uint32_t time_boot_ms) {
    mavlink::GlobalPositionInt m;
    m.time_boot_ms = time_boot_ms;
    const double lat = home.lat_deg + static_cast<double>(p.position_m[0]) / kEarthRadiusM * 180.0 / kPi;
    const double lon = home.lon_deg + static_cast<double>(p.position_m[1]) /
                                          (kEarthRadiusM * std::cos(home.lat_deg * kPi / 180.0)) * 180.0 / kPi;
    m.lat = static_cast<int32_t>(std::lround(lat * 1e7));
    m.lon = static_cast<int32_t>(std::lround(lon * 1e7));
    m.alt = static_cast<int32_t>(std::lround((static_cast<double>(home.alt_m) - p.position_m[2]) * 1000.0));
    m.relative_alt = static_cast<int32_t>(std::lround(-static_cast<double>(p.position_m[2]) * 1000.0));
    m.vx = to_cm_s(p.velocity_m_s[0]);
    m.vy = to_cm_s(p.velocity_m_s[1]);
    m.vz = to_cm_s(p.velocity_m_s[2]);
    float roll, pitch, yaw;
    euler_from_quaternion(a.q, roll, pitch, yaw);
    float deg = yaw * 180.f / static_cast<float>(kPi);
    if (deg < 0.f) deg += 360.f;
    const long cdeg = std::lround(deg * 100.f);
    m.hdg = static_cast<uint16_t>(cdeg >= 36000 ? 0 : cdeg);
    return m;
}

mavlink::DistanceSensor distance_sensor(const msg::DistanceSensor& d, uint32_t time_boot_ms) {
    mavlink::DistanceSensor m;
    m.time_boot_ms = time_boot_ms;
    m.min_distance = to_cm(d.min_range_m);
    m.max_distance = to_cm(d.max_range_m);
    // Out of range or stale: max_distance + 1, the specification's "no object detected".
    m.current_distance = d.valid ? to_cm(d.distance_m) : static_cast<uint16_t>(m.max_distance + 1);
    return m;
}

mavlink::GimbalDeviceAttitudeStatus gimbal_status(const msg::GimbalStatus& g, uint32_t time_boot_ms) {
    constexpr uint32_t kCommsError = 128;  // GIMBAL_DEVICE_ERROR_FLAGS_COMMS_ERROR
    mavlink::GimbalDeviceAttitudeStatus m;
    m.time_boot_ms = time_boot_ms;
    const float cy = std::cos(g.yaw_rad * 0.5f), sy = std::sin(g.yaw_rad * 0.5f);
    const float cp = std::cos(g.pitch_rad * 0.5f), sp = std::sin(g.pitch_rad * 0.5f);
    // q = q_yaw(z) * q_pitch(y)
    m.q[0] = cy * cp;
    m.q[1] = -sy * sp;
    m.q[2] = cy * sp;
    m.q[3] = sy * cp;
    m.angular_velocity_x = m.angular_velocity_y = m.angular_velocity_z = NAN;  // not measured
    m.failure_flags = g.online ? 0 : kCommsError;
    return m;
}

mavlink::LandingTarget landing_target(const msg::TargetPositionNedFiltered& t, const msg::VehicleLocalPosition& p,
                                      uint64_t time_us) {
    constexpr uint8_t kTypeVisionOther = 3;  // LANDING_TARGET_TYPE_VISION_OTHER: the camera's truck
    mavlink::LandingTarget m;
    m.time_usec = time_us;
    m.frame = kFrameLocalNed;
    m.x = t.position_m[0];
    m.y = t.position_m[1];
    m.z = t.position_m[2];
    const float dx = t.position_m[0] - p.position_m[0];
    const float dy = t.position_m[1] - p.position_m[1];
    const float dz = t.position_m[2] - p.position_m[2];
    m.distance = std::sqrt(dx * dx + dy * dy + dz * dz);
    m.type = kTypeVisionOther;
    m.position_valid = t.valid ? 1 : 0;
    return m;
}

}  // namespace mavlink_link
