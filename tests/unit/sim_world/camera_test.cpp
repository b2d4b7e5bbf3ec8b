#include <cmath>

#include <gtest/gtest.h>

#include "sim_host/world/camera_model.hpp"
#include "sim_host/world/pinhole.hpp"
#include "sim_host/world/simulation.hpp"

namespace {

using sim::Mat3;
using sim::Vec3;

constexpr double kFocal = 585.7560709479847;  // 320 / tan(0.5), computed by hand

TEST(SimCamera, FocalLengthFromHorizontalFieldOfView) {
    sim::PinholeCamera cam;
    EXPECT_NEAR(cam.focal_px(), kFocal, 1e-9);
}

TEST(SimCamera, ProjectionRoundTrip) {
    sim::PinholeCamera cam;
    const Vec3 p(1.5, -0.7, 12.0);
    double u, v;
    ASSERT_TRUE(cam.project(p, u, v));
    EXPECT_NEAR(u, 320 + kFocal * 1.5 / 12.0, 1e-9);
    EXPECT_NEAR(v, 240 - kFocal * 0.7 / 12.0, 1e-9);
    const Vec3 back = cam.unproject(u, v, p.norm());
    EXPECT_NEAR((back - p).norm(), 0.0, 1e-9);
    EXPECT_FALSE(cam.project(Vec3(0, 0, -1), u, v));   // behind
    EXPECT_FALSE(cam.project(Vec3(10, 0, 10), u, v));  // 45 deg right, outside 0.5 rad
}

TEST(SimCamera, LookingDownTopOfImageIsForward) {
    sim::Rng rng(1);
    sim::CameraModel cam(sim::CameraConfig{}, rng);
    double u, v, d;
    // Level vehicle at 10 m heading north, gimbal straight down; target 2 m north of the
    // point below: camera coordinates (0, -2, 10) (x right = east, y down-image = south).
    ASSERT_TRUE(cam.observe(Vec3(0, 0, -10), Mat3::Identity(), -M_PI / 2, 0, Vec3(2, 0, 0), u, v, d));
    EXPECT_NEAR(u, 320.0, 1e-9);
    EXPECT_NEAR(v, 240.0 - kFocal * 2.0 / 10.0, 1e-9);
    EXPECT_NEAR(d, std::sqrt(104.0), 1e-12);
    // Heading east instead: forward is east, right is south.
    const Mat3 east = sim::rotation_from_euler(0, 0, M_PI / 2);
    ASSERT_TRUE(cam.observe(Vec3(0, 0, -10), east, -M_PI / 2, 0, Vec3(-3, 0, 0), u, v, d));
    EXPECT_NEAR(u, 320.0 + kFocal * 3.0 / 10.0, 1e-9);
    EXPECT_NEAR(v, 240.0, 1e-9);
}

TEST(SimCamera, GimbalYawTurnsTheViewRight) {
    sim::Rng rng(1);
    sim::CameraModel cam(sim::CameraConfig{}, rng);
    double u, v, d;
    // Gimbal level, yawed +90 deg on a north-facing vehicle: it looks east. A target 20 m east
    // and 5 m north is left of centre; one 2 m below the camera height is below centre.
    ASSERT_TRUE(cam.observe(Vec3(0, 0, -10), Mat3::Identity(), 0, M_PI / 2, Vec3(5, 20, -8), u, v, d));
    EXPECT_NEAR(u, 320.0 - kFocal * 5.0 / 20.0, 1e-9);
    EXPECT_NEAR(v, 240.0 + kFocal * 2.0 / 20.0, 1e-9);
    // The same target with the gimbal looking north is far out of view.
    EXPECT_FALSE(cam.observe(Vec3(0, 0, -10), Mat3::Identity(), 0, 0, Vec3(5, 20, -8), u, v, d));
}

TEST(SimCamera, RangeLimits) {
    sim::Rng rng(1);
    sim::CameraModel cam(sim::CameraConfig{}, rng);
    double u, v, d;
    EXPECT_FALSE(cam.observe(Vec3(0, 0, -10), Mat3::Identity(), 0, 0, Vec3(90, 0, -10), u, v, d));
    EXPECT_TRUE(cam.observe(Vec3(0, 0, -10), Mat3::Identity(), 0, 0, Vec3(70, 0, -10), u, v, d));
    EXPECT_FALSE(cam.observe(Vec3(0, 0, -10), Mat3::Identity(), 0, 0, Vec3(0.2, 0, -10), u, v, d));
}

TEST(SimCamera, DetectionNoiseVariancesAndGimbalAngles) {
    sim::Rng rng(5);
    sim::CameraConfig config;
    config.delay_s = 0;  // each detection comes out of the step that took it
    sim::CameraModel cam(config, rng);
    const Vec3 target(0, 0, 0);
    const double pitch = -M_PI / 2, yaw = 0.3;
    double u0, v0, d0;
    ASSERT_TRUE(cam.observe(Vec3(0, 0, -20), Mat3::Identity(), pitch, yaw, target, u0, v0, d0));
    double su = 0, su2 = 0, sd = 0, sd2 = 0;
    constexpr int kN = 4000;
    int seen = 0;
    for (int k = 0; k < kN; ++k) {
        hal::CameraDetection det;
        if (!cam.step(k * 500000ull, Vec3(0, 0, -20), Mat3::Identity(), pitch, yaw, target, det)) continue;
        ++seen;
        su += det.u_px - u0;
        su2 += (det.u_px - u0) * (det.u_px - u0);
        sd += det.distance_m - d0;
        sd2 += (det.distance_m - d0) * (det.distance_m - d0);
        EXPECT_FLOAT_EQ(det.var_u_px2, 16.0f);
        EXPECT_FLOAT_EQ(det.var_v_px2, 16.0f);
        EXPECT_FLOAT_EQ(det.var_distance_m2, static_cast<float>(0.01 * 400.0));
        EXPECT_FLOAT_EQ(det.gimbal_pitch_rad, static_cast<float>(pitch));
        EXPECT_FLOAT_EQ(det.gimbal_yaw_rad, static_cast<float>(yaw));
        EXPECT_EQ(det.timestamp_us, k * 500000ull);
    }
    EXPECT_EQ(seen, kN);
    EXPECT_NEAR(su / kN, 0.0, 0.3);
    EXPECT_NEAR(std::sqrt(su2 / kN), 4.0, 0.2);
    EXPECT_NEAR(sd / kN, 0.0, 0.1);
    EXPECT_NEAR(std::sqrt(sd2 / kN), 2.0, 0.1);  // 0.1 * 20 m
}

TEST(SimCamera, SimulationDetectsParkedTruckBelowAtTwoHertz) {
    sim::SimConfig c;
    c.truck.speed_m_s = 0;
    c.camera.pixel_noise_px = 0;
    c.camera.distance_noise = 0;
    c.imu.gyro_bias_rad_s = 0;
    sim::Simulation sim(c, 2);
    const Vec3 bed = sim.truck().bed_top_centre_ned;
    EXPECT_NEAR(bed.x(), 0.0, 1e-9);
    EXPECT_NEAR(bed.y(), -50.0, 1e-9);
    sim::VehicleState above;
    above.position_ned = bed + Vec3(0, 0, -15);
    sim.set_gimbal_command(-M_PI / 2, 0);
    int detections = 0;
    for (int i = 0; i < 2500; ++i) {  // 5 s, holding the vehicle in place
        sim.reset_vehicle(above, 0.5);
        sim.step();
        if (sim.camera().fresh) {
            ++detections;
            if (sim.gimbal_pitch() == -M_PI / 2) {
                EXPECT_NEAR(sim.camera().sample.u_px, 320.0, 1e-3);
                EXPECT_NEAR(sim.camera().sample.v_px, 240.0, 1e-3);
                EXPECT_NEAR(sim.camera().sample.distance_m, 15.0, 1e-4);
            }
        }
    }
    // Captures at the first step (t = 0.002 s), then t = 0.5 s .. 5 s; the gimbal (2 rad/s)
    // points down after 0.79 s, before which the truck is out of view. The one of 5 s is still
    // on its way (SIM_CAM_DELAY, 0.1 s).
    EXPECT_EQ(sim.camera_captures(), 11u);
    EXPECT_EQ(detections, 8);
}

// An exposure at t reaches the reader at t + delay, stamped t, seen with the pose of time t: the
// vehicle moves 1 m north per second past a target 10 m below, so the pixel row says when.
TEST(SimCamera, ExposureAtTArrivesAtTPlusDelayStampedTWithThePoseOfT) {
    sim::Rng rng(1);
    sim::CameraConfig config;
    config.pixel_noise_px = 0;
    config.distance_noise = 0;
    config.rate_hz = 10;
    config.delay_s = 0.25;
    sim::CameraModel cam(config, rng);
    const Vec3 target(0, 0, 0);
    int delivered = 0;
    for (uint64_t now = 2000; now <= 2000000; now += 2000) {
        const double t = static_cast<double>(now) * 1e-6;
        const Vec3 vehicle(t - 1.0, 0, -10);  // over the target at t = 1 s
        hal::CameraDetection det;
        if (!cam.step(now, vehicle, Mat3::Identity(), -M_PI / 2, 0, target, det)) continue;
        ++delivered;
        EXPECT_EQ(now, det.timestamp_us + 250000u);
        double u, v, d;
        const Vec3 then(static_cast<double>(det.timestamp_us) * 1e-6 - 1.0, 0, -10);
        ASSERT_TRUE(cam.observe(then, Mat3::Identity(), -M_PI / 2, 0, target, u, v, d));
        EXPECT_NEAR(det.u_px, u, 1e-3);
        EXPECT_NEAR(det.v_px, v, 1e-3);
        EXPECT_NEAR(det.distance_m, d, 1e-4);
    }
    // Exposures at 2 ms, 100 ms, ..., 1.9 s, 2 s (21) of which those after 1.75 s are on their
    // way; every exposure sees the target (within 1 m of nadir at 10 m, inside the field).
    EXPECT_EQ(delivered, 18);
}

}  // namespace
