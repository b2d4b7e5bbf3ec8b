#include "firmware/modules/estimator/position_filter.hpp"

#include <gtest/gtest.h>

// Constant acceleration along x from rest: the truth is p = a t^2 / 2, v = a t.
TEST(PositionFilter, TracksConstantAccelerationExactly) {
    estimator::PositionFilter f;
    const float a = 1.5f, dt = 0.004f;
    f.correct(Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero(), 0.05f, 0.05f);
    for (int k = 1; k <= 2500; ++k) {
        f.predict(Eigen::Vector3f(a, 0.f, 0.f), dt);
        if (k % 25 == 0) {
            float t = k * dt;
            f.correct(Eigen::Vector3f(0.5f * a * t * t, 0.f, 0.f), Eigen::Vector3f(a * t, 0.f, 0.f), 0.05f, 0.05f);
        }
    }
    float t = 2500 * dt;
    EXPECT_NEAR(f.position().x(), 0.5f * a * t * t, 0.01f);
    EXPECT_NEAR(f.velocity().x(), a * t, 0.005f);
    EXPECT_NEAR(f.accel_bias().x(), 0.f, 0.01f);
}

TEST(PositionFilter, LearnsAnAccelerometerBias) {
    // The accelerometer says 0.3 m/s^2 while the vehicle stands still: the fixes teach the bias.
    estimator::PositionFilter f;
    f.correct(Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero(), 0.05f, 0.05f);
    for (int k = 1; k <= 250 * 60; ++k) {
        f.predict(Eigen::Vector3f(0.f, 0.f, 0.3f), 0.004f);
        if (k % 25 == 0) f.correct(Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero(), 0.05f, 0.05f);
    }
    EXPECT_NEAR(f.accel_bias().z(), 0.3f, 0.02f);
    EXPECT_NEAR(f.position().z(), 0.f, 0.02f);
}

TEST(PositionFilter, RefusesOutliersAndNonFiniteFixes) {
    estimator::PositionFilter f;
    f.correct(Eigen::Vector3f(1, 2, 3), Eigen::Vector3f::Zero(), 0.05f, 0.05f);
    for (int k = 0; k < 250; ++k) {
        f.predict(Eigen::Vector3f::Zero(), 0.004f);
        if (k % 25 == 0) f.correct(Eigen::Vector3f(1, 2, 3), Eigen::Vector3f::Zero(), 0.05f, 0.05f);
    }
    EXPECT_FALSE(f.correct(Eigen::Vector3f(101, 2, 3), Eigen::Vector3f::Zero(), 0.05f, 0.05f));
    EXPECT_FALSE(f.correct(Eigen::Vector3f(NAN, 2, 3), Eigen::Vector3f::Zero(), 0.05f, 0.05f));
    EXPECT_EQ(f.rejected(), 2u);
    EXPECT_NEAR(f.position().x(), 1.f, 0.01f);  // untouched on every axis
}

TEST(PositionFilter, ARunOfRefusalsResetsOntoTheFix) {
    estimator::PositionFilter f;
    f.correct(Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero(), 0.05f, 0.05f);
    for (int k = 0; k < 9; ++k) EXPECT_FALSE(f.correct(Eigen::Vector3f(50, 0, 0), Eigen::Vector3f::Zero(), 0.05f, 0.05f));
    EXPECT_TRUE(f.correct(Eigen::Vector3f(50, 0, 0), Eigen::Vector3f::Zero(), 0.05f, 0.05f));
    EXPECT_EQ(f.resets(), 1u);
    EXPECT_FLOAT_EQ(f.position().x(), 50.f);
}
