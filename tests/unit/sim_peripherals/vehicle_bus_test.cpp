#include <gtest/gtest.h>

#include "drivers/camera/cyphal_camera.hpp"
#include "drivers/esc/cyphal_motors.hpp"
#include "drivers/mag/cyphal_mag.hpp"
#include "drivers/nav/cyphal_nav.hpp"
#include "drivers/telemetry/cyphal_telemetry.hpp"
#include "sim_host/can/ground_station_node.hpp"
#include "sim_host/can/sim_camera_node.hpp"
#include "sim_host/can/sim_esc_node.hpp"
#include "sim_host/can/sim_nav_node.hpp"
#include "two_nodes.hpp"

// The whole vehicle bus of the HIL set-up, end to end: the simulator's navigation and ESC nodes
// on one side, the flight controller's drivers on the other.
TEST(VehicleBus, ImuFixAndMotorsCrossTheBus) {
    TwoNodes r;  // node a: flight controller (id 1); b is unused here
    simcan::SimNavNode nav_node(r.bus.add_endpoint("nav"), nav::CyphalNavConfig{}, mag::CyphalMagConfig{});
    simcan::SimEscNode esc_node(r.bus.add_endpoint("esc"), 30, esc::CyphalMotorsConfig{});
    nav::CyphalNav nav(r.a, nav::CyphalNavConfig{});
    esc::CyphalMotors motors(r.a, esc::CyphalMotorsConfig{});

    int imu_samples = 0;
    for (int tick = 0; tick < 250; ++tick) {  // one second at 250 Hz
        hal::ImuSample s;
        s.timestamp_us = r.now;
        s.gyro_rad_s[2] = 0.01f * static_cast<float>(tick);
        s.accel_m_s2[2] = -9.81f;
        nav_node.publish_imu(s, r.now);
        if (tick % 25 == 0) {
            hal::PositionFixSample f;
            f.timestamp_us = r.now;
            f.position_m[0] = static_cast<float>(tick);
            f.valid = true;
            nav_node.publish_fix(f, r.now);
        }
        for (int ms = 0; ms < 4; ++ms) {
            nav_node.service(r.now);
            esc_node.service(r.now);
            motors.service(r.now);
            r.run_ms(1);
        }
        hal::ImuSample got;
        if (nav.read(got)) ++imu_samples;
        hal::MotorCommand c;
        c.armed = tick >= 100;
        for (float& t : c.throttle) t = 0.55f;
        c.timestamp_us = r.now;
        motors.write(c);
    }
    EXPECT_EQ(imu_samples, 250);  // every sample crossed, none lost, none merged
    EXPECT_EQ(nav.unpaired_halves(), 0u);
    hal::PositionFixSample fix;
    ASSERT_TRUE(nav.read(fix));
    EXPECT_FLOAT_EQ(fix.position_m[0], 225.f);
    hal::MotorCommand spinning = esc_node.command();
    EXPECT_TRUE(spinning.armed);
    EXPECT_NEAR(spinning.throttle[2], 0.55f, 0.001f);
    EXPECT_GT(esc_node.setpoints_received(), 240u);
    // At 250 Hz this traffic loads a 1 Mbit/s bus by about a fifth.
    EXPECT_GT(r.bus.stats().load, 0.10);
    EXPECT_LT(r.bus.stats().load, 0.40);
}

// The navigation node sends each sample when the simulator hands it over; the drivers see the
// time it was measured: a fix 100 ms old, a magnetometer sample of this instant.
TEST(VehicleBus, MagnetometerAndDelayedFixKeepTheirMeasurementTimes) {
    TwoNodes r;
    simcan::SimNavNode nav_node(r.bus.add_endpoint("nav"), nav::CyphalNavConfig{}, mag::CyphalMagConfig{});
    nav::CyphalNav nav(r.a, nav::CyphalNavConfig{});
    mag::CyphalMag mag(r.a, mag::CyphalMagConfig{});
    ASSERT_TRUE(mag.subscribed());
    r.run_ms(200);
    hal::PositionFixSample f;
    f.timestamp_us = r.now - 100000;
    f.position_m[2] = -3.f;
    f.valid = true;
    nav_node.publish_fix(f, r.now);
    hal::MagSample m;
    m.timestamp_us = r.now;
    m.field_gauss[0] = 0.2496f;
    m.field_gauss[1] = 0.0131f;
    m.field_gauss[2] = 0.4330f;
    nav_node.publish_mag(m, r.now);
    r.run_ms(3);
    hal::PositionFixSample got_fix;
    ASSERT_TRUE(nav.read(got_fix));
    EXPECT_EQ(got_fix.timestamp_us, f.timestamp_us);
    EXPECT_FLOAT_EQ(got_fix.position_m[2], -3.f);
    hal::MagSample got_mag;
    ASSERT_TRUE(mag.read(got_mag));
    EXPECT_EQ(got_mag.timestamp_us, m.timestamp_us);
    for (int i = 0; i < 3; ++i) EXPECT_FLOAT_EQ(got_mag.field_gauss[i], m.field_gauss[i]);
    EXPECT_EQ(mag.truncated(), 0u);
}

TEST(VehicleBus, EscsStopWhenTheFlightControllerGoesSilent) {
    TwoNodes r;
    simcan::SimEscNode esc_node(r.bus.add_endpoint("esc"), 30, esc::CyphalMotorsConfig{}, 300000);
    esc::CyphalMotors motors(r.a, esc::CyphalMotorsConfig{});
    hal::MotorCommand c;
    c.armed = true;
    for (float& t : c.throttle) t = 0.6f;
    motors.write(c);
    for (int ms = 0; ms < 200; ++ms) {
        motors.service(r.now);
        esc_node.service(r.now);
        r.run_ms(1);
    }
    EXPECT_TRUE(esc_node.command().armed);
    for (int ms = 0; ms < 400; ++ms) {  // the flight controller stops servicing: no readiness
        esc_node.service(r.now);
        r.run_ms(1);
    }
    EXPECT_FALSE(esc_node.command().armed);
    EXPECT_EQ(esc_node.command().throttle[0], 0.f);
}

// The camera model's detections reach the flight controller's camera driver as they left the
// simulator, at the camera's rate, with the node's own ID as source (the driver filters on it).
TEST(VehicleBus, CameraDetectionsCrossTheBus) {
    TwoNodes r;
    camera::CyphalCameraConfig config;  // defaults: node 23, subject 1310, as CAN_CAM_*
    simcan::SimCameraNode camera_node(r.bus.add_endpoint("camera"), config);
    camera::CyphalCamera driver(r.a, config);
    int received = 0;
    for (int k = 0; k < 10; ++k) {  // 2 Hz for 5 s
        hal::CameraDetection d;
        d.timestamp_us = r.now;
        d.u_px = 100.f + static_cast<float>(k);
        d.v_px = 240.f;
        d.distance_m = 30.f - static_cast<float>(k);
        d.var_u_px2 = d.var_v_px2 = 16.f;
        d.var_distance_m2 = 9.f;
        d.gimbal_pitch_rad = -0.5f;
        d.gimbal_yaw_rad = 0.01f * static_cast<float>(k);
        camera_node.publish(d, r.now);
        for (int ms = 0; ms < 500; ++ms) {
            camera_node.service(r.now);
            r.run_ms(1);
        }
        hal::CameraDetection got;
        ASSERT_TRUE(driver.read(got)) << k;
        EXPECT_EQ(got.timestamp_us, d.timestamp_us);
        EXPECT_EQ(got.u_px, d.u_px);
        EXPECT_EQ(got.distance_m, d.distance_m);
        EXPECT_EQ(got.gimbal_yaw_rad, d.gimbal_yaw_rad);
        ++received;
    }
    EXPECT_EQ(received, 10);
    EXPECT_EQ(camera_node.published(), 10u);
    EXPECT_EQ(driver.ignored_sources(), 0u);
    EXPECT_EQ(driver.overwritten(), 0u);
}

// The flight controller's telemetry reaches a listener on the bus (the HIL referee's ground
// station) as it was sent; the listener ignores the same subject from any other node.
TEST(VehicleBus, TargetTelemetryReachesTheGroundStation) {
    TwoNodes r;  // a: flight controller (id 1), b: an impostor (id 22)
    telemetry::CyphalTelemetryConfig config;
    telemetry::CyphalTelemetry fc(r.a, config);
    telemetry::CyphalTelemetry impostor(r.b, config);
    simcan::GroundStationNode ground(r.bus.add_endpoint("ground"), 100, 1, config);
    ASSERT_TRUE(fc.advertised());
    cyphal::TargetEstimate got;
    EXPECT_FALSE(ground.latest_target(got));
    hal::TargetTelemetry e;
    e.timestamp_us = 5000;
    e.position_m[0] = 49.5f;
    e.position_m[1] = 109.25f;
    e.velocity_m_s[1] = 2.0f;
    e.var_position_m2[2] = 0.5f;
    e.valid = true;
    fc.send_target(e, r.now);
    hal::TargetTelemetry wrong = e;
    wrong.position_m[0] = -1.f;
    impostor.send_target(wrong, r.now);
    for (int ms = 0; ms < 5; ++ms) {
        ground.service(r.now);
        r.run_ms(1);
    }
    ground.service(r.now);
    ASSERT_TRUE(ground.latest_target(got));
    EXPECT_EQ(ground.target_estimates(), 1u);
    EXPECT_EQ(got.timestamp_us, 5000u);
    EXPECT_EQ(got.position_m[0], 49.5f);
    EXPECT_EQ(got.position_m[1], 109.25f);
    EXPECT_EQ(got.velocity_m_s[1], 2.0f);
    EXPECT_EQ(got.var_position_m2[2], 0.5f);
    EXPECT_TRUE(got.valid);
    EXPECT_EQ(fc.sent(), 1u);
}
