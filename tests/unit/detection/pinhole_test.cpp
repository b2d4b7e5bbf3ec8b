#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "firmware/modules/detection/frames.hpp"
#include "firmware/modules/detection/pinhole.hpp"

using namespace detection;

namespace {
constexpr float kPi = 3.14159265358979f;

Eigen::Quaternionf random_attitude(std::mt19937& rng, float max_tilt) {
    std::uniform_real_distribution<float> tilt(-max_tilt, max_tilt), yaw(-kPi, kPi);
    return Eigen::Quaternionf(Eigen::AngleAxisf(yaw(rng), Eigen::Vector3f::UnitZ()) *
                              Eigen::AngleAxisf(tilt(rng), Eigen::Vector3f::UnitY()) *
                              Eigen::AngleAxisf(tilt(rng), Eigen::Vector3f::UnitX()));
}
}  // namespace

// The course's number: 1.0 rad over 1024 px gives 512 / tan(0.5) = 937.20968 px.
TEST(Pinhole, FocalLengthFromHorizontalFieldOfView) {
    EXPECT_NEAR(focal_length_px(1.0f, 1024.f), 937.20968f, 1e-3f);
    EXPECT_NEAR(focal_length_px(1.0f, 640.f), 585.75605f, 1e-3f);
}

// A level vehicle with the camera straight down sees, at the image centre, a point right below.
TEST(Pinhole, ImageCentreLooksAlongTheOpticalAxis) {
    const CameraModel cam = make_camera(1.0f, 640.f, 480.f);
    CameraPose pose;
    pose.vehicle_position_ned = Eigen::Vector3f(3.f, 4.f, -10.f);
    pose.gimbal_pitch_rad = -kPi / 2;
    ImageMeasurement m{320.f, 240.f, 10.f, 16.f, 16.f, 1.f};
    const PointEstimate p = image_to_ned(cam, m, pose);
    EXPECT_NEAR(p.position.x(), 3.f, 1e-4f);
    EXPECT_NEAR(p.position.y(), 4.f, 1e-4f);
    EXPECT_NEAR(p.position.z(), 0.f, 1e-4f);
    // By hand at the centre: s = d / f, var(X) = var(Y) = s^2 var(u), var(Z) = var(d). Looking down
    // with yaw 0, image right is east and image down is south, so the variances only permute.
    const float s = 10.f / cam.focal_px;
    EXPECT_NEAR(p.covariance(0, 0), s * s * 16.f, 1e-6f);
    EXPECT_NEAR(p.covariance(1, 1), s * s * 16.f, 1e-6f);
    EXPECT_NEAR(p.covariance(2, 2), 1.f, 1e-5f);
}

// A pixel right of centre on a forward-looking camera is a target to the right (east, yaw 0).
TEST(Pinhole, RightOfCentreIsToTheRight) {
    const CameraModel cam = make_camera(1.0f, 640.f, 480.f);
    CameraPose pose;
    ImageMeasurement m{320.f + cam.focal_px, 240.f, std::sqrt(2.f) * 5.f, 0.f, 0.f, 0.f};
    const PointEstimate p = image_to_ned(cam, m, pose);
    EXPECT_NEAR(p.position.x(), 5.f, 1e-4f);
    EXPECT_NEAR(p.position.y(), 5.f, 1e-4f);
    EXPECT_NEAR(p.position.z(), 0.f, 1e-4f);
}

// Round trip: a known target projected through a known pose and gimbal into pixels, then back.
TEST(Pinhole, RoundTripThroughRandomPosesAndGimbalAngles) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> pos(-50.f, 50.f), pitch(-1.4f, 0.2f), gyaw(-kPi, kPi);
    const CameraModel cam = make_camera(1.0f, 640.f, 480.f);
    int checked = 0;
    for (int i = 0; i < 2000 && checked < 500; ++i) {
        CameraPose pose;
        pose.q_body_to_ned = random_attitude(rng, 0.4f);
        pose.vehicle_position_ned = Eigen::Vector3f(pos(rng), pos(rng), -std::fabs(pos(rng)) - 2.f);
        pose.gimbal_pitch_rad = pitch(rng);
        pose.gimbal_yaw_rad = gyaw(rng);
        const Eigen::Vector3f target(pos(rng), pos(rng), 0.f);
        float u, v, d;
        if (!ned_to_image(cam, pose, target, u, v, d)) continue;
        if (u < 0.f || u > 640.f || v < 0.f || v > 480.f) continue;  // outside the image
        ++checked;
        const PointEstimate back = image_to_ned(cam, ImageMeasurement{u, v, d, 16.f, 16.f, 0.01f * d * d}, pose);
        EXPECT_LT((back.position - target).norm(), 1e-4f * (1.f + d)) << "case " << i;
    }
    EXPECT_GE(checked, 100);
}

// Covariance propagation (eq. 3.1-3.4) against a Monte Carlo estimate: noisy (u, v, d) drawn
// around one detection, each transformed exactly, their sample covariance compared.
TEST(Pinhole, CovarianceMatchesMonteCarlo) {
    const CameraModel cam = make_camera(1.0f, 640.f, 480.f);
    CameraPose pose;
    pose.q_body_to_ned = Eigen::Quaternionf(Eigen::AngleAxisf(0.7f, Eigen::Vector3f::UnitZ()) *
                                            Eigen::AngleAxisf(0.15f, Eigen::Vector3f::UnitY()) *
                                            Eigen::AngleAxisf(-0.1f, Eigen::Vector3f::UnitX()));
    pose.vehicle_position_ned = Eigen::Vector3f(5.f, -20.f, -12.f);
    pose.gimbal_pitch_rad = -0.6f;
    pose.gimbal_yaw_rad = 0.4f;
    const float d = 25.f;
    const ImageMeasurement m{410.f, 170.f, d, 16.f, 16.f, (0.1f * d) * (0.1f * d)};
    const PointEstimate predicted = image_to_ned(cam, m, pose);

    std::mt19937 rng(2024);
    std::normal_distribution<double> nu(m.u_px, 4.0), nv(m.v_px, 4.0), nd(d, 0.1 * d);
    const int n = 20000;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d sum2 = Eigen::Matrix3d::Zero();
    for (int i = 0; i < n; ++i) {
        const ImageMeasurement s{static_cast<float>(nu(rng)), static_cast<float>(nv(rng)),
                                 static_cast<float>(nd(rng)), 0.f, 0.f, 0.f};
        const Eigen::Vector3d p = image_to_ned(cam, s, pose).position.cast<double>();
        sum += p;
        sum2 += p * p.transpose();
    }
    const Eigen::Vector3d mean = sum / n;
    const Eigen::Matrix3d sample = (sum2 - n * mean * mean.transpose()) / (n - 1);
    const Eigen::Matrix3d expected = predicted.covariance.cast<double>();
    // Sampling error of a covariance entry is about sqrt((s_ii s_jj + s_ij^2) / n), under 1.5 % of
    // the scale here; the first-order propagation adds a little more. 4 % of the largest variance.
    const double scale = expected.diagonal().maxCoeff();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            EXPECT_NEAR(sample(i, j), expected(i, j), 0.04 * scale) << "entry " << i << "," << j;
    EXPECT_LT((mean - predicted.position.cast<double>()).norm(), 0.05 * std::sqrt(scale));
}

// With an exact distance all the uncertainty is the pixels', yet the scale s = d / l still varies
// with them through l. Z = s f depends on the pixels only through s, so its variance by the course's
// rules is exactly the first-order one, J W J^T, with J = dZ/d(u, v) taken here by central
// differences in double (a second method). Dropping the pixel term of var(s) makes it 0.
TEST(Pinhole, PixelNoiseReachesTheScaleVariance) {
    const CameraModel cam = make_camera(1.0f, 640.f, 480.f);
    const ImageMeasurement m{600.f, 60.f, 20.f, 16.f, 9.f, 0.f};  // far off centre, distance exact
    const PointEstimate est = image_to_camera(cam, m);
    const double f = cam.focal_px;
    auto z = [&](double u, double v) {
        const double x = u - 320.0, y = v - 240.0;
        return 20.0 * f / std::sqrt(x * x + y * y + f * f);
    };
    const double h = 1e-3;
    const double dz_du = (z(m.u_px + h, m.v_px) - z(m.u_px - h, m.v_px)) / (2 * h);
    const double dz_dv = (z(m.u_px, m.v_px + h) - z(m.u_px, m.v_px - h)) / (2 * h);
    const double expected = dz_du * dz_du * 16.0 + dz_dv * dz_dv * 9.0;
    ASSERT_GT(expected, 1e-3);  // 0.0023 m^2, a 5 cm standard deviation: not negligible
    EXPECT_NEAR(est.covariance(2, 2), expected, 1e-3 * expected);
}

TEST(Pinhole, ImplausibleMeasurementsAreRecognised) {
    EXPECT_TRUE(measurement_is_plausible(ImageMeasurement{1.f, 2.f, 3.f, 1.f, 1.f, 1.f}));
    EXPECT_FALSE(measurement_is_plausible(ImageMeasurement{1.f, 2.f, 0.f, 1.f, 1.f, 1.f}));
    EXPECT_FALSE(measurement_is_plausible(ImageMeasurement{NAN, 2.f, 3.f, 1.f, 1.f, 1.f}));
    EXPECT_FALSE(measurement_is_plausible(ImageMeasurement{1.f, 2.f, 3.f, -1.f, 1.f, 1.f}));
    EXPECT_FALSE(measurement_is_plausible(ImageMeasurement{1.f, INFINITY, 3.f, 1.f, 1.f, 1.f}));
}

TEST(Frames, PitchDownLooksDown) {
    const Eigen::Vector3f axis = camera_axis_body(-kPi / 2, 0.3f);
    EXPECT_NEAR(axis.z(), 1.f, 1e-6f);
    const Eigen::Vector3f right = camera_axis_body(0.f, kPi / 2);
    EXPECT_NEAR(right.y(), 1.f, 1e-6f);
}
