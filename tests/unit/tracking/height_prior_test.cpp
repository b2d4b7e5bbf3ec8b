#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "firmware/modules/tracking/height_prior.hpp"
#include "firmware/modules/tracking/turn_model.hpp"

using tracking::TurnMatrix;
using tracking::TurnVector;

namespace {
// A far detection's covariance: 5 m along a ray that descends 0.05 rad towards the north, 0.3 m
// across it and perpendicular to it in the vertical plane (the pixels).
Eigen::Matrix3f far_ray_covariance() {
    const float e = 0.05f;
    Eigen::Matrix3f axes;
    axes.col(0) = Eigen::Vector3f(std::cos(e), 0.f, std::sin(e));   // along the ray (down is +)
    axes.col(1) = Eigen::Vector3f(0.f, 1.f, 0.f);                   // across, horizontal
    axes.col(2) = Eigen::Vector3f(-std::sin(e), 0.f, std::cos(e));  // across, in the vertical plane
    const Eigen::Vector3f sd(5.f, 0.3f, 0.3f);
    return axes * sd.cwiseAbs2().asDiagonal() * axes.transpose();
}
}  // namespace

// On an uncorrelated start the height is the variance-weighted mean of the detection's and the
// prior's, its variance the harmonic sum; nothing else moves.
TEST(HeightPrior, UncorrelatedStartIsTheWeightedMean) {
    TurnVector x;
    x << 10.f, 20.f, -3.f, 1.f, 2.f, 0.5f, 0.1f;
    TurnVector var;
    var << 25.f, 25.f, 25.f, 16.f, 16.f, 16.f, 0.01f;
    TurnMatrix p = var.asDiagonal();
    tracking::apply_height_prior(x, p, 1.f, 0.01f, 0.02f);
    const float expect_var = 1.f / (1.f / 25.f + 1.f / 0.01f);
    EXPECT_NEAR(x(2), expect_var * (-3.f / 25.f + -1.f / 0.01f), 1e-5f);
    EXPECT_NEAR(p(2, 2), expect_var, 2e-6f);
    EXPECT_FLOAT_EQ(x(0), 10.f);
    EXPECT_FLOAT_EQ(x(1), 20.f);
    EXPECT_FLOAT_EQ(x(3), 1.f);
    EXPECT_FLOAT_EQ(x(5), 0.f);  // a road vehicle neither climbs nor sinks
    EXPECT_FLOAT_EQ(p(5, 5), 0.02f);
    EXPECT_FLOAT_EQ(p(0, 0), 25.f);
}

// Where the start covariance ties the height to the position along the ray (a far detection's),
// the prior moves the along-ray position too, and the result is the information-form posterior
// (P^-1 + H^T H / var)^-1 computed independently: the ray meets the prior's plane.
TEST(HeightPrior, CorrelatedStartMatchesTheInformationForm) {
    TurnVector x = TurnVector::Zero();
    // The detection 4 m too far along its ray: 4 cos e north, 4 sin e too low.
    const float e = 0.05f;
    x(0) = 50.f + 4.f * std::cos(e);
    x(2) = -1.f + 4.f * std::sin(e);
    TurnMatrix p = TurnMatrix::Identity();
    p.topLeftCorner<3, 3>() = far_ray_covariance();
    const TurnMatrix p0 = p;
    const TurnVector x0 = x;
    const float bed_var = 0.01f;
    tracking::apply_height_prior(x, p, 1.f, bed_var, 1.f);

    Eigen::Matrix3f info = p0.topLeftCorner<3, 3>().inverse();
    info(2, 2) += 1.f / bed_var;
    const Eigen::Matrix3f post = info.inverse();
    Eigen::Vector3f rhs = p0.topLeftCorner<3, 3>().inverse() * x0.head<3>();
    rhs(2) += -1.f / bed_var;
    const Eigen::Vector3f mean = post * rhs;
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(x(i), mean(i), 2e-3f) << i;
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(p(i, j), post(i, j), 2e-3f * std::sqrt(post(i, i) * post(j, j))) << i << j;
    }
    // By hand, in the ray's frame: the height sees the along-ray error a through sin(e), beside
    // the pixels' cos(e) c and the prior's own: a's variance falls from 25 to
    // 1 / (1/25 + sin^2 e / (cos^2 e 0.09 + 0.01)) = 15.4 m^2, and the 4 m error with it by
    // 15.4 / 25 (north is along the ray to cos^2 e = 0.998; the pixels' axis adds its little).
    const float sa2 = std::sin(e) * std::sin(e);
    const float along_var = 1.f / (1.f / 25.f + sa2 / (std::cos(e) * std::cos(e) * 0.09f + bed_var));
    EXPECT_NEAR(along_var, 15.4f, 0.1f);
    EXPECT_NEAR(p(0, 0), along_var, 0.1f);
    EXPECT_NEAR(x(0) - 50.f, 4.f * std::cos(e) * along_var / 25.f, 0.05f);
}

// No prior (a zero or non-finite variance): the state and covariance stay as they are.
TEST(HeightPrior, OffLeavesTheStart) {
    TurnVector x = TurnVector::Constant(2.f);
    TurnMatrix p = TurnMatrix::Identity() * 3.f;
    tracking::apply_height_prior(x, p, 1.f, 0.f, 0.01f);
    tracking::apply_height_prior(x, p, 1.f, NAN, 0.01f);
    EXPECT_EQ(x, TurnVector::Constant(2.f));
    EXPECT_EQ(p, TurnMatrix::Identity() * 3.f);
}
