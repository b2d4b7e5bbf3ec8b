#include "firmware/modules/estimator/position_filter.hpp"

namespace estimator {

void PositionFilter::reset(const Eigen::Vector3f& position, const Eigen::Vector3f& velocity) {
    p_ = position;
    v_ = velocity;
    a_.setZero();
    bias_.setZero();
    initialised_ = true;
}

void PositionFilter::predict(const Eigen::Vector3f& a_ned, float dt) {
    if (!initialised_) return;
    a_ = a_ned - bias_;
    p_ += v_ * dt + 0.5f * a_ * dt * dt;
    v_ += a_ * dt;
}

void PositionFilter::correct(const Eigen::Vector3f& position, const Eigen::Vector3f& velocity, bool use_velocity) {
    if (!initialised_) {
        reset(position, use_velocity ? velocity : Eigen::Vector3f::Zero());
        return;
    }
    const Eigen::Vector3f ep = position - p_;
    p_ += config_.pos_gain * ep;
    Eigen::Vector3f ev = config_.pos_to_vel * ep;
    if (use_velocity) ev += config_.vel_gain * (velocity - v_);
    v_ += ev;
    bias_ -= config_.bias_gain * ev;
}

}  // namespace estimator
