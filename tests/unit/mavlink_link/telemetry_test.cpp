// The topic -> message mappings, each on a scene whose answer is known by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "firmware/modules/mavlink/telemetry.hpp"

using namespace mavlink_link;

TEST(MavlinkTelemetry, HeartbeatSaysArmedModeAndPhase) {
    msg::VehicleStatus vs;
    msg::MissionStatus ms;
    msg::FailsafeStatus fs;
    mavlink::Heartbeat hb = heartbeat(vs, ms, fs);
    EXPECT_EQ(hb.type, kMavTypeQuadrotor);
    EXPECT_EQ(hb.base_mode, kModeFlagCustom);
    EXPECT_EQ(hb.system_status, kStateStandby);
    vs.armed = true;
    vs.mode = msg::VehicleStatus::Mode::Takeoff;
    ms.phase = msg::MissionPhase::Waypoints;
    ms.full_mission = true;
    hb = heartbeat(vs, ms, fs);
    EXPECT_EQ(hb.base_mode, kModeFlagCustom | kModeFlagArmed | kModeFlagStabilize | kModeFlagAuto);
    EXPECT_EQ(hb.custom_mode, 2u | (3u << 8));
    EXPECT_EQ(hb.system_status, kStateActive);
    fs.triggered_mask = 1;
    EXPECT_EQ(heartbeat(vs, ms, fs).system_status, kStateCritical);
}

TEST(MavlinkTelemetry, SysStatusHealthFromEstimatorAndFailsafe) {
    msg::EstimatorStatus es;
    msg::FailsafeStatus fs;
    es.healthy = true;
    mavlink::SysStatus st = sys_status(es, true, fs, 0);
    EXPECT_EQ(st.sensors_health, st.sensors_present);
    EXPECT_EQ(sys_status(es, false, fs, 0).sensors_health & sensor::kAhrs, 0u);
    fs.raised_mask = 1u << static_cast<int>(msg::FailsafeCondition::Navigation);
    st = sys_status(es, true, fs, 0);
    EXPECT_EQ(st.sensors_health & sensor::kGps, 0u);
    EXPECT_NE(st.sensors_health & sensor::kLaser, 0u);
    fs.raised_mask = 1u << static_cast<int>(msg::FailsafeCondition::Sonar);
    EXPECT_EQ(sys_status(es, true, fs, 0).sensors_health & sensor::kLaser, 0u);
}

TEST(MavlinkTelemetry, EulerOfAYawAndARoll) {
    const float h = std::sqrt(0.5f);
    const float yaw90[4] = {h, 0, 0, h};
    float r, p, y;
    euler_from_quaternion(yaw90, r, p, y);
    EXPECT_NEAR(y, 1.5707963f, 1e-6f);
    EXPECT_NEAR(r, 0.f, 1e-6f);
    const float roll30[4] = {std::cos(0.2618f), std::sin(0.2618f), 0, 0};
    euler_from_quaternion(roll30, r, p, y);
    EXPECT_NEAR(r, 0.5236f, 1e-4f);
    EXPECT_NEAR(p, 0.f, 1e-6f);
}

TEST(MavlinkTelemetry, GlobalPositionFromHome) {
    msg::VehicleLocalPosition p;
    p.position_m[0] = 111.195f;  // 0.001 degree of latitude on a 6371 km sphere
    p.position_m[1] = 0.f;
    p.position_m[2] = -10.f;
    p.velocity_m_s[0] = 1.234f;
    p.velocity_m_s[2] = -400.f;  // beyond int16 cm/s: clamped
    msg::VehicleAttitude a;
    const float h = std::sqrt(0.5f);
    a.q[0] = h;
    a.q[3] = -h;  // yaw -90 degrees: heading 270
    Home home{46.0, 6.0, 400.f};
    mavlink::GlobalPositionInt g = global_position(p, a, home, 42);
    EXPECT_NEAR(g.lat, 460010000, 2);
    EXPECT_EQ(g.lon, 60000000);
    EXPECT_EQ(g.alt, 410000);
    EXPECT_EQ(g.relative_alt, 10000);
    EXPECT_EQ(g.vx, 123);
    EXPECT_EQ(g.vz, -32767);
    EXPECT_EQ(g.hdg, 27000);
    EXPECT_EQ(g.time_boot_ms, 42u);
    // East: 0.001 degree of longitude is cos(lat) times shorter.
    p.position_m[0] = 0.f;
    p.position_m[1] = static_cast<float>(111.195 * std::cos(46.0 * 3.14159265358979 / 180.0));
    EXPECT_NEAR(global_position(p, a, home, 0).lon, 60010000, 2);
}

TEST(MavlinkTelemetry, DistanceSensorInCentimetresNoObjectPastMax) {
    msg::DistanceSensor d;
    d.min_range_m = 0.02f;
    d.max_range_m = 5.f;
    d.distance_m = 1.234f;
    d.valid = true;
    mavlink::DistanceSensor m = distance_sensor(d, 0);
    EXPECT_EQ(m.min_distance, 2);
    EXPECT_EQ(m.max_distance, 500);
    EXPECT_EQ(m.current_distance, 123);
    d.valid = false;
    EXPECT_EQ(distance_sensor(d, 0).current_distance, 501);
}

TEST(MavlinkTelemetry, GimbalQuaternionLooksWhereItPoints) {
    msg::GimbalStatus g;
    g.pitch_rad = -1.5707963f;  // straight down
    g.yaw_rad = 0.f;
    g.online = true;
    mavlink::GimbalDeviceAttitudeStatus m = gimbal_status(g, 0);
    // The camera's forward axis (x) rotated by q points down (+z in FRD).
    const float w = m.q[0], x = m.q[1], y = m.q[2], z = m.q[3];
    const float fx = 1 - 2 * (y * y + z * z), fz = 2 * (x * z - w * y);
    EXPECT_NEAR(fx, 0.f, 1e-6f);
    EXPECT_NEAR(fz, 1.f, 1e-6f);
    EXPECT_EQ(m.failure_flags, 0u);
    g.online = false;
    EXPECT_NE(gimbal_status(g, 0).failure_flags, 0u);
}

TEST(MavlinkTelemetry, LandingTargetIsTheTrack) {
    msg::TargetPositionNedFiltered t;
    t.position_m[0] = 3.f;
    t.position_m[1] = 4.f;
    t.valid = true;
    msg::VehicleLocalPosition p;
    mavlink::LandingTarget m = landing_target(t, p, 7);
    EXPECT_EQ(m.x, 3.f);
    EXPECT_EQ(m.y, 4.f);
    EXPECT_NEAR(m.distance, 5.f, 1e-6f);
    EXPECT_EQ(m.position_valid, 1);
    EXPECT_EQ(m.frame, 1);
    EXPECT_EQ(m.time_usec, 7u);
}
