#include "firmware/modules/estimator/nav_filter.hpp"

#include <cmath>

#include "firmware/core/angles.hpp"

namespace estimator {

using core::wrap_pi;

namespace {

Eigen::Matrix3f skew(const Eigen::Vector3f& v) {
    Eigen::Matrix3f m;
    m << 0.f, -v.z(), v.y(), v.z(), 0.f, -v.x(), -v.y(), v.x(), 0.f;
    return m;
}

// Variances are kept inside bounds so float rounding can neither make one negative nor let an
// unobserved one (yaw without a heading reference) grow until the linearisation is meaningless.
constexpr float kMinVariance = 1e-12f;
constexpr float kMaxVariance[5] = {1.f, 1e4f, 1e6f, 0.01f, 1.f};  // att, vel, pos, gyro bias, accel bias

}  // namespace

void NavFilter::reset(const NavState& state, float yaw_sd, bool yaw_known) {
    state_ = state;
    P_.setZero();
    const float tilt = config_.init_tilt_sd * config_.init_tilt_sd;
    const float yaw = yaw_known ? yaw_sd * yaw_sd : config_.init_yaw_sd * config_.init_yaw_sd;
    const float vel = config_.init_velocity_sd * config_.init_velocity_sd;
    const float pos = config_.init_position_sd * config_.init_position_sd;
    const float gb = config_.init_gyro_bias_sd * config_.init_gyro_bias_sd;
    const float ab = config_.init_accel_bias_sd * config_.init_accel_bias_sd;
    const float diag[kStates] = {tilt, tilt, yaw, vel, vel, vel, pos, pos, pos, gb, gb, gb, ab, ab, ab};
    for (int i = 0; i < kStates; ++i) P_(i, i) = diag[i];
    // Roll and pitch were levelled on the accelerometer at rest, so the tilt error is the
    // horizontal accelerometer bias seen as gravity: at rest 0 = dtheta x f - R dba with
    // f = (0, 0, -g), i.e. dtheta_x = (R dba)_y / g, dtheta_y = -(R dba)_x / g. Left
    // uncorrelated, tilt and bias would each keep their own prior where only their sum is
    // observed (in hover), and a noisy fix would tilt the estimate to explain its noise.
    Eigen::Matrix<float, 2, 3> M;
    M << 0.f, 1.f / kGravity, 0.f, -1.f / kGravity, 0.f, 0.f;
    const Eigen::Matrix<float, 2, 3> J = M * state.q.toRotationMatrix();  // dtheta_xy per dba
    P_.block<2, 3>(kAtt, kAccelBias) = ab * J;
    P_.block<3, 2>(kAccelBias, kAtt) = ab * J.transpose();
    P_.block<2, 2>(kAtt, kAtt) += ab * J * J.transpose();
    acc_dt_ = 0.f;
    acc_dvel_ned_.setZero();
    acc_dangle_var_ = 0.f;
    acc_dvel_var_ = 0.f;
    initialised_ = true;
}

void NavFilter::predict(const ImuDelta& d) {
    const Eigen::Vector3f dvel_ned = propagate(state_, d);
    acc_dt_ += d.dt;
    acc_dvel_ned_ += dvel_ned - Eigen::Vector3f(0.f, 0.f, kGravity * d.dt);
    const float da = config_.gyro_noise * d.dt;
    const float dv = config_.accel_noise * d.dt;
    acc_dangle_var_ += da * da;
    acc_dvel_var_ += dv * dv;
    if (d.clipped) acc_dvel_var_ += config_.clip_velocity_sd * config_.clip_velocity_sd;
    if (d.lost > 0 && d.near_surface) acc_dvel_var_ += static_cast<float>(d.lost) * config_.gap_velocity_sd * config_.gap_velocity_sd;
    if (acc_dt_ >= config_.cov_interval_s) flush_covariance();
}

void NavFilter::flush_covariance() {
    const float T = acc_dt_;
    if (!(T > 0.f)) return;
    // Error dynamics (NED attitude error): dtheta' = -R dbg, dv' = -[f]x dtheta - R dba,
    // dp' = dv, biases random walks. The transition to second order in T, on the interval's mean
    // specific force and the attitude at its end.
    const Eigen::Matrix3f R = state_.q.toRotationMatrix();
    const Eigen::Vector3f f = acc_dvel_ned_ / T;
    // A's four non-zero blocks; A^2's are three products of them (A's bias rows are zero):
    // velocity on the gyro bias (through attitude), position on attitude and on the
    // accelerometer bias (through velocity). phi - I = A + A^2/2 is written block by block, the
    // values the dense 15x15 products would give (their other terms are exact zeros), at a
    // fraction of their cost. Coefficient-wise (lazy) products: Eigen's blocked GEMM path would
    // want a heap workspace on the board.
    const Eigen::Matrix3f a_att_gb = -R * T;
    const Eigen::Matrix3f a_vel_att = -skew(f) * T;
    const Eigen::Matrix3f a_vel_ab = -R * T;
    const Eigen::Matrix3f a_pos_vel = Eigen::Matrix3f::Identity() * T;
    Matrix phi = Matrix::Zero();
    phi.block<3, 3>(kAtt, kGyroBias) = a_att_gb;
    phi.block<3, 3>(kVel, kAtt) = a_vel_att;
    phi.block<3, 3>(kVel, kAccelBias) = a_vel_ab;
    phi.block<3, 3>(kPos, kVel) = a_pos_vel;
    phi.block<3, 3>(kVel, kGyroBias) = 0.5f * a_vel_att.lazyProduct(a_att_gb);
    phi.block<3, 3>(kPos, kAtt) = 0.5f * a_pos_vel.lazyProduct(a_vel_att);
    phi.block<3, 3>(kPos, kAccelBias) = 0.5f * a_pos_vel.lazyProduct(a_vel_ab);
    // phi = I + A + A^2/2 has 7 non-zero 3x3 blocks off its identity diagonal (attitude and
    // velocity on the gyro bias, velocity on attitude and accelerometer bias, position on
    // attitude, velocity and accelerometer bias): phi P phi^T is P plus those blocks' products,
    // a third of the dense product's multiplications (the worst estimator tick has one).
    P_ = propagate_covariance(phi);
    const float gb = config_.gyro_bias_noise * config_.gyro_bias_noise * T;
    const float ab = config_.accel_bias_noise * config_.accel_bias_noise * T;
    for (int i = 0; i < 3; ++i) {
        P_(kAtt + i, kAtt + i) += acc_dangle_var_;
        P_(kVel + i, kVel + i) += acc_dvel_var_;
        P_(kPos + i, kPos + i) += acc_dvel_var_ * T * T * 0.25f;
        P_(kGyroBias + i, kGyroBias + i) += gb;
        P_(kAccelBias + i, kAccelBias + i) += ab;
    }
    condition();
    acc_dt_ = 0.f;
    acc_dvel_ned_.setZero();
    acc_dangle_var_ = 0.f;
    acc_dvel_var_ = 0.f;
}

NavFilter::Matrix NavFilter::propagate_covariance(const Matrix& a) const {
    // a = phi - I. Block (row, column) pairs where it is not zero, in units of 3 states.
    constexpr int kBlocks = 7;
    constexpr int kRow[kBlocks] = {0, 1, 1, 1, 2, 2, 2};
    constexpr int kCol[kBlocks] = {3, 0, 3, 4, 0, 1, 4};
    // (I + a) P = P + a P, only the non-zero blocks of a multiplying.
    Matrix phiP = P_;
    for (int b = 0; b < kBlocks; ++b) {
        const int r = 3 * kRow[b], c = 3 * kCol[b];
        phiP.middleRows<3>(r).noalias() += a.block<3, 3>(r, c).lazyProduct(P_.middleRows<3>(c));
    }
    // (phi P) (I + a)^T = phi P + (phi P) a^T.
    Matrix out = phiP;
    for (int b = 0; b < kBlocks; ++b) {
        const int r = 3 * kRow[b], c = 3 * kCol[b];
        out.middleCols<3>(r).noalias() += phiP.middleCols<3>(c).lazyProduct(a.block<3, 3>(r, c).transpose());
    }
    return out;
}

FusionResult NavFilter::fuse(const Vector& ph, float hph, float innovation, float r, float gate) {
    FusionResult res;
    res.innovation = innovation;
    res.variance = hph + r;
    if (!(res.variance > 0.f) || !std::isfinite(innovation)) return res;
    res.test_ratio = gate > 0.f ? innovation * innovation / (gate * gate * res.variance) : 0.f;
    if (gate > 0.f && res.test_ratio > 1.f) return res;
    const Vector k = ph / res.variance;
    P_.noalias() -= k * ph.transpose();
    inject(k * innovation);
    condition();
    res.fused = true;
    return res;
}

FusionResult NavFilter::fuse_position(int axis, float measured, float r, float gate) {
    flush_covariance();
    const int i = kPos + axis;
    return fuse(P_.col(i), P_(i, i), measured - state_.position(axis), r, gate);
}

FusionResult NavFilter::fuse_velocity(int axis, float measured, float r, float gate) {
    flush_covariance();
    const int i = kVel + axis;
    return fuse(P_.col(i), P_(i, i), measured - state_.velocity(axis), r, gate);
}

float NavFilter::heading_innovation(const Eigen::Vector3f& field_body, float declination) const {
    const Eigen::Vector3f m = state_.q * field_body;
    return wrap_pi(declination - std::atan2(m.y(), m.x()));
}

FusionResult NavFilter::fuse_heading(const Eigen::Vector3f& field_body, float declination, float r, float gate) {
    flush_covariance();
    const Eigen::Vector3f m = state_.q * field_body;
    const float horizontal = std::hypot(m.x(), m.y());
    if (!(horizontal > 1e-3f)) return FusionResult{};
    // A tilt error leaks the field's vertical part into the horizontal plane, so the heading
    // measurement depends on roll and pitch too: d(innovation)/d(dtheta) =
    // (-(Z/H) cos(psi), -(Z/H) sin(psi), 1), psi the field's heading, Z/H its vertical to
    // horizontal ratio (about 1.7 here). psi is taken where the model predicts it (the
    // declination), not as measured: a Jacobian built from the noisy measurement correlates with
    // the innovation's noise and drives roll and pitch away on average. This needs a calibrated
    // magnetometer (CAL_MAG_*OFF): an uncompensated hard iron would be explained partly as tilt.
    const float psi = std::atan2(m.y(), m.x());
    const float zh = m.z() / horizontal;
    const Eigen::Vector3f h(-zh * std::cos(declination), -zh * std::sin(declination), 1.f);
    const Vector ph = P_.leftCols<3>() * h;
    const float hph = h.dot(ph.head<3>());
    return fuse(ph, hph, wrap_pi(declination - psi), r, gate);
}

void NavFilter::inject(const Vector& dx) {
    state_.q = (rotation_vector_to_quaternion(dx.segment<3>(kAtt)) * state_.q).normalized();
    state_.velocity += dx.segment<3>(kVel);
    state_.position += dx.segment<3>(kPos);
    state_.gyro_bias += dx.segment<3>(kGyroBias);
    state_.accel_bias += dx.segment<3>(kAccelBias);
}

void NavFilter::clear_correlations(int index) {
    const float keep = P_(index, index);
    P_.row(index).setZero();
    P_.col(index).setZero();
    P_(index, index) = keep;
}

void NavFilter::reset_position(const Eigen::Vector3f& p, float variance) {
    flush_covariance();
    state_.position = p;
    for (int i = 0; i < 3; ++i) {
        clear_correlations(kPos + i);
        P_(kPos + i, kPos + i) = variance;
    }
}

void NavFilter::reset_velocity(const Eigen::Vector3f& v, float variance) {
    flush_covariance();
    state_.velocity = v;
    for (int i = 0; i < 3; ++i) {
        clear_correlations(kVel + i);
        P_(kVel + i, kVel + i) = variance;
    }
}

void NavFilter::reset_yaw(float yaw_change, float variance) {
    flush_covariance();
    state_.q = (Eigen::Quaternionf(Eigen::AngleAxisf(yaw_change, Eigen::Vector3f::UnitZ())) * state_.q).normalized();
    // The tilt error belongs to the body's horizontal axes (it is what the accelerometer
    // levelled), so in NED it turns with the heading.
    const float c = std::cos(yaw_change), s = std::sin(yaw_change);
    for (int j = 0; j < kStates; ++j) {
        const float x = P_(kAtt, j), y = P_(kAtt + 1, j);
        P_(kAtt, j) = c * x - s * y;
        P_(kAtt + 1, j) = s * x + c * y;
    }
    for (int i = 0; i < kStates; ++i) {
        const float x = P_(i, kAtt), y = P_(i, kAtt + 1);
        P_(i, kAtt) = c * x - s * y;
        P_(i, kAtt + 1) = s * x + c * y;
    }
    clear_correlations(kAtt + 2);
    P_(kAtt + 2, kAtt + 2) = variance;
}

void NavFilter::condition() {
    const Matrix sym = 0.5f * (P_ + P_.transpose());
    P_ = sym;
    for (int i = 0; i < kStates; ++i) {
        const float hi = kMaxVariance[i / 3];
        if (!(P_(i, i) > kMinVariance)) P_(i, i) = kMinVariance;
        if (P_(i, i) > hi) P_(i, i) = hi;
    }
}

}  // namespace estimator
