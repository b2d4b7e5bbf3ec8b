#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/LU>

#include "firmware/modules/detection/bed_plane.hpp"
#include "firmware/modules/detection/ray_plane.hpp"

using namespace detection;

namespace {
struct Scene {
    CameraModel camera = make_camera(1.0f, 640.f, 480.f);
    CameraPose pose;
    Eigen::Vector3f target{14.f, -46.f, -1.f};  // a bed 1 m above the ground
    Scene(float pitch) {
        pose.q_body_to_ned = Eigen::Quaternionf(Eigen::AngleAxisf(0.4f, Eigen::Vector3f::UnitZ()) *
                                                Eigen::AngleAxisf(0.05f, Eigen::Vector3f::UnitX()));
        pose.vehicle_position_ned = Eigen::Vector3f(10.f, -50.f, -7.f);
        // Point the gimbal at the target (yaw in the body frame, then pitch), so it is near the
        // image centre.
        const Eigen::Vector3f d = pose.q_body_to_ned.inverse() * (target - pose.vehicle_position_ned);
        pose.gimbal_yaw_rad = std::atan2(d.y(), d.x());
        pose.gimbal_pitch_rad = pitch;
    }
};

struct MonteCarlo {
    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
    Eigen::Matrix3f cov = Eigen::Matrix3f::Zero();
    double nees = 0.0;  // mean of e^T P^-1 e with the function's own covariance
    Eigen::Matrix3f predicted = Eigen::Matrix3f::Zero();
};

// Noisy pixels (4 px), distance (10 %) and plane height (sd), each run through the function.
MonteCarlo run(const Scene& s, float plane_sd, int n) {
    float u, v, d;
    EXPECT_TRUE(ned_to_image(s.camera, s.pose, s.target, u, v, d));
    std::mt19937 rng(7);
    std::normal_distribution<float> g(0.f, 1.f);
    MonteCarlo mc;
    std::vector<Eigen::Vector3f> errors;
    for (int k = 0; k < n; ++k) {
        ImageMeasurement m{u + 4.f * g(rng), v + 4.f * g(rng), d * (1.f + 0.1f * g(rng)), 16.f, 16.f, 0.01f * d * d};
        const float plane = s.target.z() + plane_sd * g(rng);
        PointEstimate p;
        EXPECT_TRUE(intersect_with_plane(s.camera, m, s.pose, plane, plane_sd * plane_sd, p));
        const Eigen::Vector3f e = p.position - s.target;
        errors.push_back(e);
        mc.mean += e / static_cast<float>(n);
        mc.nees += e.dot(p.covariance.inverse() * e) / n;
        mc.predicted += p.covariance / static_cast<float>(n);
    }
    for (const auto& e : errors) mc.cov += (e - mc.mean) * (e - mc.mean).transpose() / static_cast<float>(n - 1);
    return mc;
}
}  // namespace

// Against a Monte Carlo of the noise it models: the point is unbiased (to well under its spread),
// its covariance is the sample covariance (per element within 12 %, the NEES within 3 +- 0.2),
// looking down steeply and at a shallow 20 degrees.
TEST(RayPlane, CovarianceMatchesMonteCarlo) {
    for (float pitch : {-1.2f, -0.35f}) {
        const Scene s(pitch);
        const MonteCarlo mc = run(s, 0.05f, 4000);
        for (int i = 0; i < 3; ++i) {
            EXPECT_LT(std::fabs(mc.mean(i)), 0.1f * std::sqrt(mc.cov(i, i)) + 2e-3f) << "pitch " << pitch << " axis " << i;
            EXPECT_NEAR(mc.predicted(i, i), mc.cov(i, i), 0.12f * mc.cov(i, i)) << "pitch " << pitch << " axis " << i;
        }
        EXPECT_NEAR(mc.nees, 3.0, 0.2) << "pitch " << pitch;
    }
}

// The plane is what beats the distance noise: the horizontal spread of the plane point is a
// fraction of the distance-only point's (the course's), and the height is the plane's own.
TEST(RayPlane, BeatsTheDistanceAlone) {
    const Scene s(-0.35f);
    float u, v, d;
    ASSERT_TRUE(ned_to_image(s.camera, s.pose, s.target, u, v, d));
    const ImageMeasurement m{u, v, d, 16.f, 16.f, 0.01f * d * d};
    const PointEstimate course = image_to_ned(s.camera, m, s.pose);
    PointEstimate plane;
    ASSERT_TRUE(intersect_with_plane(s.camera, m, s.pose, s.target.z(), 0.05f * 0.05f, plane));
    EXPECT_NEAR((plane.position - s.target).norm(), 0.f, 1e-3f);  // noise-free: the target itself
    const float course_h = course.covariance.topLeftCorner<2, 2>().trace();
    const float plane_h = plane.covariance.topLeftCorner<2, 2>().trace();
    EXPECT_LT(plane_h, 0.25f * course_h);
    EXPECT_LT(plane.covariance(2, 2), 0.05f * 0.05f * 1.001f);
    // Without a plane (infinite variance) the point is the course's and so, to first order, is
    // the covariance along the ray (the distance's variance).
    PointEstimate none;
    ASSERT_TRUE(intersect_with_plane(s.camera, m, s.pose, 0.f, 1e12f, none));
    EXPECT_NEAR((none.position - course.position).norm(), 0.f, 1e-3f);
    const Eigen::Vector3f ray = (s.target - s.pose.vehicle_position_ned).normalized();
    EXPECT_NEAR(ray.dot(none.covariance * ray), 0.01f * d * d, 0.02f * 0.01f * d * d);
}

TEST(RayPlane, RefusesDegenerateInput) {
    const Scene s(-0.35f);
    PointEstimate p;
    EXPECT_FALSE(intersect_with_plane(s.camera, ImageMeasurement{320.f, 240.f, -3.f, 16.f, 16.f, 1.f}, s.pose, -1.f, 0.01f, p));
    EXPECT_FALSE(intersect_with_plane(s.camera, ImageMeasurement{320.f, 240.f, 10.f, 16.f, 16.f, 1.f}, s.pose, NAN, 0.01f, p));
}

// The bed's height from the sonar, only when the reading is one of the bed.
TEST(BedPlane, TakesOnlyReadingsOfTheBed) {
    BedPlane plane;
    BedPlane::Reading r;
    r.sonar_valid = true;
    r.cos_tilt = std::cos(0.1f);
    r.vehicle_down_m = -3.f;                // 3 m above the ground
    r.sonar_distance_m = 2.f / r.cos_tilt;  // 2 m down to the bed: bed top at -1 m
    r.track_valid = true;
    r.track_offset_m = 0.2f;
    r.track_down_m = -1.2f;
    r.track_var_down_m2 = 0.04f;
    EXPECT_TRUE(plane.observe(r));
    EXPECT_NEAR(plane.down_m(), -1.f, 1e-5f);
    r.sonar_distance_m = 2.2f / r.cos_tilt;
    EXPECT_TRUE(plane.observe(r));
    EXPECT_NEAR(plane.down_m(), -0.9f, 1e-5f);  // the mean of -1 and -0.8
    EXPECT_EQ(plane.samples(), 2u);
    BedPlane::Reading off = r;
    off.track_offset_m = 0.8f;  // beside the centre: the cone may hold the cab
    EXPECT_FALSE(plane.observe(off));
    BedPlane::Reading ground = r;
    ground.sonar_distance_m = 2.8f / r.cos_tilt;  // within the step of the ground
    EXPECT_FALSE(plane.observe(ground));
    BedPlane::Reading cab = r;
    cab.sonar_distance_m = 0.8f / r.cos_tilt;  // 1.2 m above the track's bed height: the cab
    EXPECT_FALSE(plane.observe(cab));
    EXPECT_EQ(plane.refused(), 1u);
    // Even with a track unsure of its height, no step of more than 0.5 m from it is taken.
    cab.track_var_down_m2 = 1.f;
    EXPECT_FALSE(plane.observe(cab));
    EXPECT_EQ(plane.refused(), 2u);
    BedPlane::Reading far = r;
    far.vehicle_down_m = -6.f;
    far.sonar_distance_m = 4.8f;  // the cone too wide to be sure it holds only the bed
    EXPECT_FALSE(plane.observe(far));
    BedPlane::Reading lost = r;
    lost.track_valid = false;
    EXPECT_FALSE(plane.observe(lost));
    EXPECT_EQ(plane.samples(), 2u);
    EXPECT_NEAR(plane.var_m2(), 0.05f * 0.05f, 1e-9f);
}
