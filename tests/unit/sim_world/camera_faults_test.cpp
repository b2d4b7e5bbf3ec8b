// Camera faults: missed and false detections at their rates, false ones in the image and on the
// ground.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "sim_host/world/camera_model.hpp"
#include "sim_host/world/pinhole.hpp"

namespace {

using sim::Mat3;
using sim::Vec3;

const Vec3 kVehicle(0, 0, -10);  // level, heading north, 10 m up; gimbal straight down
constexpr double kDown = -M_PI / 2;

// n captures at 25 Hz with no delay, the target at `target`; the detections that came out.
std::vector<hal::CameraDetection> capture(const sim::CameraConfig& base, const Vec3& target, long n) {
    sim::CameraConfig c = base;
    c.rate_hz = 25.0;  // 40 ms: a whole number of 2 ms steps
    c.delay_s = 0.0;
    sim::Rng rng(11);
    sim::CameraModel cam(c, rng);
    std::vector<hal::CameraDetection> out;
    hal::CameraDetection d;
    for (long i = 0; i < n; ++i)
        if (cam.step(static_cast<uint64_t>(i) * 40000, kVehicle, Mat3::Identity(), kDown, 0, target, d)) out.push_back(d);
    EXPECT_EQ(cam.captures(), static_cast<uint32_t>(n));
    return out;
}

void expect_binomial(size_t hits, long n, double p) {
    const double sigma = std::sqrt(static_cast<double>(n) * p * (1 - p));
    EXPECT_NEAR(static_cast<double>(hits), static_cast<double>(n) * p, 4 * sigma) << hits << " of " << n;
}

TEST(SimCameraFaults, MissedDetectionsAtTheirRate) {
    sim::CameraConfig c;
    ASSERT_EQ(capture(c, Vec3(1, 1, 0), 4000).size(), 4000u);  // always in view without the fault
    c.faults.miss_rate = 0.3;
    expect_binomial(capture(c, Vec3(1, 1, 0), 4000).size(), 4000, 0.7);
}

// The target is behind the vehicle's camera (above it): every detection is a false one. Each lies
// inside the image, and its pixel's ray at its distance lands on the ground (z = 0).
TEST(SimCameraFaults, FalseDetectionsAtTheirRateInTheImageOnTheGround) {
    sim::CameraConfig c;
    c.faults.false_rate = 0.2;
    const auto got = capture(c, Vec3(0, 0, -50), 5000);
    expect_binomial(got.size(), 5000, 0.2);
    const sim::PinholeCamera pin{c.hfov_rad, c.width_px, c.height_px};
    const Mat3 ned_from_camera = sim::body_from_gimbal(kDown, 0) * sim::gimbal_from_camera();
    double u_sum = 0;
    for (const hal::CameraDetection& d : got) {
        EXPECT_GE(d.u_px, 0.0f);
        EXPECT_LT(d.u_px, 640.0f);
        EXPECT_GE(d.v_px, 0.0f);
        EXPECT_LT(d.v_px, 480.0f);
        const Vec3 point = kVehicle + ned_from_camera * pin.unproject(d.u_px, d.v_px, d.distance_m);
        EXPECT_NEAR(point.z(), 0.0, 1e-4) << d.u_px << " " << d.v_px;
        u_sum += d.u_px;
    }
    // Uniform across the width: mean 320 px within four standard errors (640 / sqrt(12 n)).
    const double se = 640.0 / std::sqrt(12.0 * static_cast<double>(got.size()));
    EXPECT_NEAR(u_sum / static_cast<double>(got.size()), 320.0, 4 * se);
}

}  // namespace
