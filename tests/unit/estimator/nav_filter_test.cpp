#include <gtest/gtest.h>

#include <cmath>

#include "firmware/modules/estimator/nav_estimator.hpp"
#include "tests/unit/estimator/nav_scene.hpp"

using estimator::NavEstimator;
using estimator::NavEstimatorConfig;
using navtest::Scene;
using navtest::SceneConfig;

namespace {

NavEstimatorConfig config_for(const SceneConfig& s) {
    NavEstimatorConfig c;
    c.fix_delay_s = static_cast<float>(s.fix_delay_s);
    c.declination_rad = static_cast<float>(s.declination_rad);
    return c;
}

}  // namespace

// A field disturbed at start (0.3 G across the 0.25 G horizontal Earth field, as near steel on the
// ground: 0.88 rad of heading, strength +0.08 G, inclination -12 deg) is recognised by its strength
// and inclination against EST_MAG_STR/EST_MAG_INCL: yaw is not aligned from it, the samples are
// counted, and the first clean EST_MAG_CLEAN (1 s) of field aligns it. Without the check the
// heading is taken from the disturbed field.
namespace {
double yaw_error_after_disturbance(bool check, double t, msg::EstimatorStatus& st) {
    SceneConfig sc;
    sc.mag_disturbance = Eigen::Vector3d(0.0, 0.3, 0.0);
    sc.mag_disturbance_until_s = 3.0;
    const Eigen::Quaterniond pose = navtest::from_euler(0.0, 0.0, 1.0);
    Scene scene(sc, navtest::at_rest(pose));
    NavEstimatorConfig c = config_for(sc);
    if (!check) c.mag_strength_tol_gauss = 0.f;
    scene.nav().configure(c);
    scene.run_until(t);
    scene.nav().fill_status(st);
    return navtest::attitude_error(pose, scene.nav().output().q).z();
}
}  // namespace

TEST(NavEstimator, DisturbedMagneticFieldIsNotUsed) {
    msg::EstimatorStatus st;
    yaw_error_after_disturbance(true, 2.5, st);
    EXPECT_FALSE(st.yaw_aligned);
    EXPECT_FALSE(st.mag_used);
    EXPECT_TRUE(st.mag_disturbed_now);
    EXPECT_GE(st.mag_disturbed, 100u);  // 50 Hz for 2.3 s after alignment
    yaw_error_after_disturbance(true, 3.8, st);
    EXPECT_FALSE(st.mag_used);  // clean for 0.8 s only
    const double aligned = yaw_error_after_disturbance(true, 5.0, st);
    EXPECT_TRUE(st.mag_used);
    EXPECT_FALSE(st.mag_disturbed_now);
    EXPECT_LT(std::fabs(aligned), 0.02);
    msg::EstimatorStatus unchecked;
    const double wrong = yaw_error_after_disturbance(false, 2.5, unchecked);
    EXPECT_EQ(unchecked.mag_disturbed, 0u);
    EXPECT_GT(std::fabs(wrong), 0.5);  // atan(0.3 / 0.25) = 0.88 rad
}

// At rest at a set pose: roll and pitch from the averaged accelerometer, yaw from the
// magnetometer's field against the declination.
TEST(NavEstimator, StaticAlignmentFindsThePose) {
    SceneConfig sc;
    const Eigen::Quaterniond pose = navtest::from_euler(0.1, -0.2, 1.0);
    Scene scene(sc, navtest::at_rest(pose));
    scene.nav().configure(config_for(sc));
    scene.run_until(1.0);
    ASSERT_TRUE(scene.nav().tilt_aligned());
    msg::EstimatorStatus st;
    scene.nav().fill_status(st);
    EXPECT_TRUE(st.yaw_aligned);
    EXPECT_TRUE(st.mag_used);
    const Eigen::Vector3d e = navtest::attitude_error(pose, scene.nav().output().q);
    // 0.05 m/s^2 accelerometer noise averaged over 50 samples is 1 mrad; the heading fusion at
    // rest then shares its noise between yaw and the tilt about north (the field's vertical part
    // leaks into the heading), within the 0.01 rad prior the alignment starts from.
    EXPECT_LT(e.head<2>().norm(), 0.01);
    EXPECT_LT(std::fabs(e.z()), 0.02);  // 0.003 G noise on a 0.25 G horizontal field
}

// Without a magnetometer the heading is unknown: reported as not aligned.
TEST(NavEstimator, WithoutMagnetometerYawIsNotAligned) {
    SceneConfig sc;
    sc.with_mag = false;
    Scene scene(sc, navtest::at_rest(navtest::from_euler(0, 0, 0.7)));
    scene.nav().configure(config_for(sc));
    scene.run_until(5.0);
    msg::EstimatorStatus st;
    scene.nav().fill_status(st);
    EXPECT_TRUE(st.tilt_aligned);
    EXPECT_FALSE(st.yaw_aligned);
    EXPECT_FALSE(st.mag_used);
    EXPECT_FALSE(st.healthy);
}

// A constant body rate integrated for 10 s matches the closed form q(t) = q0 * exp(w t).
TEST(NavFilter, ConstantRateRotationMatchesClosedForm) {
    estimator::NavFilter f;
    estimator::NavState s;
    f.reset(s, 0.1f, true);
    const Eigen::Vector3f w(0.3f, -0.2f, 0.5f);
    const float dt = 0.004f;
    for (int k = 0; k < 2500; ++k) {
        estimator::ImuDelta d;
        d.time_us = static_cast<uint64_t>(k + 1) * 4000u;
        d.dt = dt;
        d.delta_angle = w * dt;
        // Specific force of a body held still against gravity while it turns.
        d.delta_velocity = (f.state().q.conjugate() * Eigen::Vector3f(0.f, 0.f, -estimator::kGravity)) * dt;
        f.predict(d);
    }
    const Eigen::Vector3d wd = w.cast<double>();
    const Eigen::Quaterniond expected(Eigen::AngleAxisd(wd.norm() * 10.0, wd.normalized()));
    EXPECT_LT(navtest::attitude_error(expected, f.state().q).norm(), 1e-3);
}

// One covariance prediction against the error dynamics' transition written densely in double:
// phi = I + A + A^2/2 (A from the attitude and the interval's specific force), P' = phi P phi^T
// plus the interval's noise. The filter writes phi block by block and multiplies only its
// non-zero blocks; this is the full 15x15 arithmetic.
TEST(NavFilter, CovariancePredictionIsTheDenseTransitionsProduct) {
    // Fixed-size: the tests, as the firmware, are built with EIGEN_NO_MALLOC.
    using M15 = Eigen::Matrix<double, 15, 15>;
    estimator::NavFilter f;
    estimator::NavState s;
    s.q = Eigen::Quaternionf(Eigen::AngleAxisf(0.7f, Eigen::Vector3f(0.2f, -0.4f, 0.9f).normalized()));
    f.reset(s, 0.3f, true);
    // Correlations in P first, so the product has more than a diagonal to carry.
    f.fuse_position(0, 0.4f, 0.04f, 100.f);
    f.fuse_velocity(1, -0.2f, 0.01f, 100.f);
    const M15 P0 = f.covariance().cast<double>();
    const float T = f.config().cov_interval_s;
    estimator::ImuDelta d;
    d.time_us = 20000;
    d.dt = T;
    const Eigen::Vector3f accel_body(1.5f, -2.f, -11.f);  // a tilted climb: f x dtheta matters
    d.delta_velocity = accel_body * T;
    const Eigen::Matrix3d R = f.state().q.toRotationMatrix().cast<double>();  // no rotation: the end's
    f.predict(d);                                                             // T reaches the covariance interval: one prediction
    const Eigen::Vector3d fn = R * accel_body.cast<double>();
    Eigen::Matrix3d fx;
    fx << 0, -fn.z(), fn.y(), fn.z(), 0, -fn.x(), -fn.y(), fn.x(), 0;
    M15 A = M15::Zero();
    A.block<3, 3>(0, 9) = -R * T;
    A.block<3, 3>(3, 0) = -fx * T;
    A.block<3, 3>(3, 12) = -R * T;
    A.block<3, 3>(6, 3) = Eigen::Matrix3d::Identity() * T;
    const M15 phi = M15::Identity() + A + 0.5 * A * A;
    M15 want = phi * P0 * phi.transpose();
    const estimator::NavFilterConfig& c = f.config();
    const double dv = c.accel_noise * T, da = c.gyro_noise * T;
    for (int i = 0; i < 3; ++i) {
        want(i, i) += da * da;
        want(3 + i, 3 + i) += dv * dv;
        want(6 + i, 6 + i) += dv * dv * T * T * 0.25;
        want(9 + i, 9 + i) += c.gyro_bias_noise * c.gyro_bias_noise * T;
        want(12 + i, 12 + i) += c.accel_bias_noise * c.accel_bias_noise * T;
    }
    const M15 got = f.covariance().cast<double>();
    for (int i = 0; i < 15; ++i)
        for (int j = 0; j < 15; ++j)
            EXPECT_NEAR(got(i, j), want(i, j), 2e-6 * std::sqrt(want(i, i) * want(j, j)) + 1e-12) << i << "," << j;
    // The scene is one where the second-order terms show: without A^2/2 some entry would be
    // off by far more than the tolerance above.
    const M15 first = M15::Identity() + A;
    const M15 without = first * P0 * first.transpose() - phi * P0 * phi.transpose();
    double worst = 0;
    for (int i = 0; i < 15; ++i)
        for (int j = 0; j < 15; ++j) worst = std::fmax(worst, std::fabs(without(i, j)) / std::sqrt(want(i, i) * want(j, j)));
    EXPECT_GT(worst, 1e-4);
}

// A coordinated turn with 3 m/s^2 of lateral acceleration held for 20 s (where a filter that
// trusts the accelerometer as "down" tilts by atan(3/g) = 0.3 rad): the fix's velocity keeps the
// tilt within 0.02 rad throughout.
TEST(NavEstimator, CoordinatedTurnKeepsTiltWithinTwoHundredthsOfARadian) {
    SceneConfig sc;
    sc.gyro_bias = Eigen::Vector3d(0.003, -0.002, 0.002);
    sc.accel_bias = Eigen::Vector3d(0.05, -0.04, 0.06);
    Scene scene(sc, navtest::coordinated_turn(10.0, 3.0, 30.0));
    scene.nav().configure(config_for(sc));
    double worst = 0, worst_yaw = 0;
    scene.run_until(50.0, [&] {
        if (scene.time() < 20.0) return;
        const Eigen::Vector3d e = navtest::attitude_error(scene.truth_at(scene.time()).q, scene.nav().output().q);
        worst = std::fmax(worst, e.head<2>().norm());
        worst_yaw = std::fmax(worst_yaw, std::fabs(e.z()));
    });
    EXPECT_LT(worst, 0.02);
    EXPECT_LT(worst_yaw, 0.03);
}

// Biases: a manoeuvring flight (turns left and right change the attitude, so every accelerometer
// axis sees gravity differently) recovers gyro bias within 1 mrad/s and accelerometer bias within
// 0.05 m/s^2 per axis.
TEST(NavEstimator, RecoversGyroAndAccelerometerBiases) {
    SceneConfig sc;
    sc.gyro_bias = Eigen::Vector3d(0.01, -0.008, 0.005);
    sc.accel_bias = Eigen::Vector3d(0.15, -0.12, 0.2);
    Scene scene(sc, navtest::coordinated_turn(8.0, 3.0, 20.0));
    scene.nav().configure(config_for(sc));
    scene.run_until(200.0);
    const estimator::NavState& s = scene.nav().filter().state();
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(s.gyro_bias(i), sc.gyro_bias(i), 1e-3) << "gyro axis " << i;
        EXPECT_NEAR(s.accel_bias(i), sc.accel_bias(i), 0.05) << "accel axis " << i;
    }
}

namespace {

// Velocity error RMS over a turn with a fix that is 200 ms late, the filter told delay_s, and how
// many of the fixes' groups (position and velocity) the gate rejected.
struct DelayOutcome {
    double velocity_rms = 0;
    uint32_t rejected = 0;
    uint32_t fused = 0;
    double nis_velocity = 0;  // mean
};

DelayOutcome fly_with_fix_delay(double delay_s) {
    SceneConfig sc;
    sc.fix_delay_s = 0.2;
    Scene scene(sc, navtest::coordinated_turn(10.0, 3.0, 20.0));
    NavEstimatorConfig c = config_for(sc);
    c.fix_delay_s = static_cast<float>(delay_s);
    scene.nav().configure(c);
    double sum = 0;
    long n = 0;
    scene.run_until(50.0, [&] {
        if (scene.time() < 25.0) return;
        const Eigen::Vector3d e = scene.truth_at(scene.time()).v - scene.nav().output().velocity.cast<double>();
        sum += e.squaredNorm();
        ++n;
    });
    msg::EstimatorStatus st;
    scene.nav().fill_status(st);
    return {std::sqrt(sum / static_cast<double>(n)), st.rejected_position + st.rejected_velocity,
            st.fused_position + st.fused_velocity, st.nis_velocity_mean};
}

}  // namespace

// A fix delayed by 200 ms is fused against the state of its measurement time: the velocity
// stays as good as the fix and no fix is rejected. Ignoring the delay compares each fix with a
// state 200 ms newer, which in a 3 m/s^2 turn is 0.6 m/s of disagreement, 12 times the fix's
// 0.05 m/s: the gate (5 SD) rejects most of them (and the velocity, reset to the late fix every
// EST_RESET_TIME, is worse).
TEST(NavEstimator, DelayedFixIsFusedAtItsMeasurementTime) {
    const DelayOutcome right = fly_with_fix_delay(0.2);
    const DelayOutcome ignored = fly_with_fix_delay(0.0);
    EXPECT_LT(right.velocity_rms, 0.05);
    EXPECT_EQ(right.rejected, 0u);
    EXPECT_GT(ignored.rejected, ignored.fused / 10);
    EXPECT_GT(ignored.velocity_rms, 3.0 * right.velocity_rms);
    std::printf("velocity RMS %.4f (delay known) %.4f (ignored); mean velocity NIS %.2f %.2f; rejected %u of %u\n",
                right.velocity_rms, ignored.velocity_rms, right.nis_velocity, ignored.nis_velocity, ignored.rejected,
                ignored.rejected + ignored.fused);
}

// A 20 m jump of the fix is rejected by the gate and counted; the estimate stays with the truth.
// The fix keeps saying so, and after EST_RESET_TIME the filter resets its position to it (a
// defined reset, counted) rather than drifting or clinging on.
TEST(NavEstimator, FixJumpIsRejectedThenResetAfterTimeout) {
    SceneConfig sc;
    sc.jump_time_s = 20.0;
    sc.jump = Eigen::Vector3d(20.0, 0.0, 0.0);
    Scene scene(sc, navtest::at_rest(Eigen::Quaterniond::Identity()));
    NavEstimatorConfig c = config_for(sc);
    c.reset_timeout_s = 5.f;
    scene.nav().configure(c);
    double worst_during = 0;
    scene.run_until(24.0, [&] {
        if (scene.time() > 20.0) worst_during = std::fmax(worst_during, scene.nav().output().position.norm());
    });
    msg::EstimatorStatus st;
    scene.nav().fill_status(st);
    EXPECT_LT(worst_during, 0.2);
    EXPECT_GE(st.rejected_position, 35u);  // 10 Hz for ~4 s
    EXPECT_EQ(st.resets_position, 0u);
    EXPECT_FALSE(st.healthy);
    scene.run_until(27.0);
    scene.nav().fill_status(st);
    EXPECT_EQ(st.resets_position, 1u);
    EXPECT_NEAR(scene.nav().output().position.x(), 20.0, 0.3);
    EXPECT_TRUE(st.healthy);
}

// A single wild fix is dropped and the filter carries on without a reset.
TEST(NavEstimator, SingleOutlierIsDroppedWithoutReset) {
    SceneConfig sc;
    Scene scene(sc, navtest::at_rest(Eigen::Quaterniond::Identity()));
    scene.nav().configure(config_for(sc));
    scene.run_until(10.0);
    estimator::FixMeasurement wild;
    wild.time_us = 10'000'000;
    wild.position = Eigen::Vector3f(0.f, 15.f, 0.f);
    wild.position_sd = 0.05f;
    scene.nav().add_fix(wild);
    scene.run_until(20.0);
    msg::EstimatorStatus st;
    scene.nav().fill_status(st);
    EXPECT_EQ(st.rejected_position, 1u);
    EXPECT_EQ(st.resets_position, 0u);
    EXPECT_LT(scene.nav().output().position.norm(), 0.1);
}

// Without a magnetometer, yaw becomes observable once the vehicle accelerates horizontally: an
// initial 0.4 rad heading error is removed by the turn, and then yaw counts as aligned.
TEST(NavEstimator, YawFromFixVelocityWhenMoving) {
    SceneConfig sc;
    sc.with_mag = false;
    const double yaw0 = 0.4;
    Scene scene(sc, [&](double t) {
        navtest::Truth s = navtest::coordinated_turn(10.0, 3.0, 20.0)(t);
        s.q = Eigen::AngleAxisd(yaw0, Eigen::Vector3d::UnitZ()) * s.q;
        s.p = Eigen::AngleAxisd(yaw0, Eigen::Vector3d::UnitZ()) * s.p;
        s.v = Eigen::AngleAxisd(yaw0, Eigen::Vector3d::UnitZ()) * s.v;
        s.a = Eigen::AngleAxisd(yaw0, Eigen::Vector3d::UnitZ()) * s.a;
        return s;
    });
    scene.nav().configure(config_for(sc));
    scene.run_until(60.0);
    msg::EstimatorStatus st;
    scene.nav().fill_status(st);
    EXPECT_TRUE(st.yaw_aligned);
    const Eigen::Vector3d e = navtest::attitude_error(scene.truth_at(scene.time()).q, scene.nav().output().q);
    EXPECT_LT(std::fabs(e.z()), 0.05);
}

// Consistency over a Monte Carlo of 20 seeds of the turn: the mean normalised estimation error
// squared of each 3-dof group at the fusion horizon lies inside the 95 % band for 3 dof averaged
// over the 100 samples (5 per run, 5 s apart).
TEST(NavEstimator, NeesInsideItsChiSquareBand) {
    const int runs = 20;
    double nees_att = 0, nees_vel = 0, nees_pos = 0;
    int samples = 0;
    for (int r = 0; r < runs; ++r) {
        SceneConfig sc;
        sc.seed = 100 + static_cast<unsigned>(r);
        sc.gyro_bias = Eigen::Vector3d(0.002, -0.001, 0.001);
        Scene scene(sc, navtest::coordinated_turn(10.0, 3.0, 20.0));
        // A consistency test: the filter is told the noise the scene really has.
        NavEstimatorConfig c = config_for(sc);
        c.filter.gyro_noise = static_cast<float>(sc.gyro_noise);
        c.filter.accel_noise = static_cast<float>(sc.accel_noise);
        c.heading_noise_rad = static_cast<float>(sc.mag_noise / (sc.field_gauss * std::cos(sc.inclination_rad)));
        scene.nav().configure(c);
        for (double t_check = 25.0; t_check <= 45.0; t_check += 5.0) {
            scene.run_until(t_check);
            const estimator::NavFilter& f = scene.nav().filter();
            const navtest::Truth tr = scene.truth_at(static_cast<double>(f.state().time_us) * 1e-6);
            const Eigen::Matrix<float, 15, 15>& P = f.covariance();
            const Eigen::Vector3d ea = navtest::attitude_error(tr.q, f.state().q);
            const Eigen::Vector3d ev = tr.v - f.state().velocity.cast<double>();
            const Eigen::Vector3d ep = tr.p - f.state().position.cast<double>();
            nees_att += ea.dot(P.block<3, 3>(0, 0).cast<double>().inverse() * ea);
            nees_vel += ev.dot(P.block<3, 3>(3, 3).cast<double>().inverse() * ev);
            nees_pos += ep.dot(P.block<3, 3>(6, 6).cast<double>().inverse() * ep);
            ++samples;
        }
    }
    // 100 samples 5 s apart (independent enough) of a 3-dof chi-square: the 95 % band of their
    // mean is [chi2inv(0.025, 300), chi2inv(0.975, 300)] / 100 = [2.54, 3.50].
    for (double nees : {nees_att, nees_vel, nees_pos}) {
        EXPECT_GT(nees / samples, 2.54);
        EXPECT_LT(nees / samples, 3.50);
    }
    std::printf("mean NEES over %d samples: attitude %.2f velocity %.2f position %.2f\n", samples,
                nees_att / samples, nees_vel / samples, nees_pos / samples);
}

// A clipped accelerometer sample (EST_ACC_CLIP) leaves the velocity short by an unknown amount:
// the covariance prediction adds clip_velocity_sd^2 to each velocity axis on top of the white
// noise (accel_noise * dt)^2 of every sample, and nothing else changes.
TEST(NavFilter, ClippedSampleAddsItsVelocityUncertainty) {
    estimator::NavFilterConfig c;
    c.cov_interval_s = 0.004f;  // one sample per covariance prediction
    estimator::NavFilter clean, clipped;
    clean.configure(c);
    clipped.configure(c);
    estimator::NavState s;
    clean.reset(s, 0.f, false);
    clipped.reset(s, 0.f, false);
    estimator::ImuDelta d;
    d.time_us = 4000;
    d.dt = 0.004f;
    d.delta_velocity = Eigen::Vector3f(0.f, 0.f, -9.80665f * d.dt);
    clean.predict(d);
    d.clipped = true;
    clipped.predict(d);
    const double extra = static_cast<double>(c.clip_velocity_sd) * c.clip_velocity_sd;  // 0.25 m^2/s^2
    for (int i = 0; i < 3; ++i) {
        const int k = estimator::NavFilter::kVel + i;
        EXPECT_NEAR(clipped.covariance()(k, k) - clean.covariance()(k, k), extra, 1e-5 * extra);
    }
    EXPECT_NEAR(clipped.covariance()(0, 0), clean.covariance()(0, 0), 1e-12);
}

// The filter's own gate: a position 20 sigma off (innovation^2 / S = 400 against a 5 sigma gate
// of 25) is refused whole: reported not fused with its test ratio 16, the state and covariance
// untouched; one 2 sigma off is fused. (NavEstimator gates the fix as a group before it calls
// this; the filter must not rely on that.)
TEST(NavFilter, InnovationBeyondTheGateIsNotFused) {
    estimator::NavFilter f;
    f.configure(estimator::NavFilterConfig{});
    estimator::NavState s;
    f.reset(s, 0.f, false);
    const float sd = std::sqrt(f.covariance()(estimator::NavFilter::kPos, estimator::NavFilter::kPos) + 0.01f);
    const auto before = f.covariance();
    const estimator::FusionResult far = f.fuse_position(0, 20.f * sd, 0.01f, 5.f);
    EXPECT_FALSE(far.fused);
    EXPECT_NEAR(far.test_ratio, 16.f, 1e-3f);
    EXPECT_EQ(f.state().position.x(), 0.f);
    EXPECT_EQ(f.covariance(), before);
    const estimator::FusionResult near = f.fuse_position(0, 2.f * sd, 0.01f, 5.f);
    EXPECT_TRUE(near.fused);
    EXPECT_GT(f.state().position.x(), 0.f);
}
