#include "firmware/modules/estimator/position_filter.hpp"

#include <Eigen/LU>

#include <cmath>

namespace estimator {

void PositionFilter::reset(const Eigen::Vector3f& position, const Eigen::Vector3f& velocity) {
    for (int a = 0; a < 3; ++a) {
        x_[a] = Eigen::Vector3f(position[a], velocity[a], 0.f);
        p_[a] = Eigen::Vector3f(config_.initial_std_m * config_.initial_std_m, 1.f, 0.05f).asDiagonal();
    }
    initialised_ = true;
}

void PositionFilter::predict(const Eigen::Vector3f& acceleration, float dt) {
    if (!initialised_) return;
    Eigen::Matrix3f f;
    f << 1.f, dt, -0.5f * dt * dt, 0.f, 1.f, -dt, 0.f, 0.f, 1.f;
    Eigen::Vector3f g(0.5f * dt * dt, dt, 0.f);
    const float qa = config_.accel_noise_m_s2 * config_.accel_noise_m_s2;
    const float qb = config_.bias_walk_m_s3 * config_.bias_walk_m_s3 * dt;
    Eigen::Matrix3f q = g * g.transpose() * qa;
    q(2, 2) += qb;
    for (int a = 0; a < 3; ++a) {
        acceleration_[a] = acceleration[a] - x_[a][2];
        x_[a] = f * x_[a] + g * acceleration[a];
        p_[a] = f * p_[a] * f.transpose() + q;
    }
}

bool PositionFilter::correct(const Eigen::Vector3f& position, const Eigen::Vector3f& velocity, float position_std,
                             float velocity_std) {
    if (!position.allFinite() || !velocity.allFinite()) {
        ++rejected_;
        return false;
    }
    if (!initialised_) {
        reset(position, velocity);
        return true;
    }
    float sp = std::fmax(position_std, config_.min_position_std_m);
    float sv = std::fmax(velocity_std, config_.min_velocity_std_m_s);
    Eigen::Matrix<float, 2, 3> h;
    h << 1.f, 0.f, 0.f, 0.f, 1.f, 0.f;
    Eigen::Matrix2f r = Eigen::Vector2f(sp * sp, sv * sv).asDiagonal();
    // Gate on the whole fix first, so an outlier is refused on every axis or none.
    for (int a = 0; a < 3; ++a) {
        Eigen::Vector2f y = Eigen::Vector2f(position[a], velocity[a]) - h * x_[a];
        Eigen::Matrix2f s = h * p_[a] * h.transpose() + r;
        float d2 = y.dot(s.inverse() * y);
        if (!(d2 <= config_.gate_sigma * config_.gate_sigma)) {
            ++rejected_;
            // A filter that refuses every fix has diverged: a run of refusals resets it onto the
            // fix instead of locking it out for good.
            if (++rejected_in_row_ >= config_.max_rejections) {
                reset(position, velocity);
                ++resets_;
                rejected_in_row_ = 0;
                return true;
            }
            return false;
        }
    }
    rejected_in_row_ = 0;
    for (int a = 0; a < 3; ++a) {
        Eigen::Vector2f y = Eigen::Vector2f(position[a], velocity[a]) - h * x_[a];
        Eigen::Matrix2f s = h * p_[a] * h.transpose() + r;
        Eigen::Matrix<float, 3, 2> k = p_[a] * h.transpose() * s.inverse();
        x_[a] += k * y;
        // Joseph form: stays symmetric and positive in float.
        Eigen::Matrix3f i_kh = Eigen::Matrix3f::Identity() - k * h;
        p_[a] = i_kh * p_[a] * i_kh.transpose() + k * r * k.transpose();
    }
    return true;
}

Eigen::Vector3f PositionFilter::position() const { return {x_[0][0], x_[1][0], x_[2][0]}; }
Eigen::Vector3f PositionFilter::velocity() const { return {x_[0][1], x_[1][1], x_[2][1]}; }
Eigen::Vector3f PositionFilter::accel_bias() const { return {x_[0][2], x_[1][2], x_[2][2]}; }
Eigen::Vector3f PositionFilter::position_std() const {
    return {std::sqrt(p_[0](0, 0)), std::sqrt(p_[1](0, 0)), std::sqrt(p_[2](0, 0))};
}

}  // namespace estimator
