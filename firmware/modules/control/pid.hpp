#pragma once
#include <Eigen/Core>

namespace control {

// Per-axis PID on 3-vectors, with an integrator clamp and conditional integration (the
// integrator does not grow while the output is saturated in the same direction): the
// anti-windup every autopilot loop here relies on.
class Pid3 {
public:
    struct Gains {
        Eigen::Vector3f kp = Eigen::Vector3f::Zero();
        Eigen::Vector3f ki = Eigen::Vector3f::Zero();
        Eigen::Vector3f kd = Eigen::Vector3f::Zero();
        Eigen::Vector3f integrator_limit = Eigen::Vector3f::Constant(1.f);
        Eigen::Vector3f output_limit = Eigen::Vector3f::Constant(1e9f);
    };

    void set_gains(const Gains& gains) { gains_ = gains; }
    const Gains& gains() const { return gains_; }
    void reset() { integrator_.setZero(); }
    const Eigen::Vector3f& integrator() const { return integrator_; }

    // error = setpoint - measurement; error_rate is its derivative (passed in, usually minus the
    // measured rate, so a setpoint step does not kick the D term).
    Eigen::Vector3f update(const Eigen::Vector3f& error, const Eigen::Vector3f& error_rate, float dt);

    // Stops integration on axes where an outer limiter cut the output (sign: the direction in
    // which the output was cut).
    void hold_integrator(const Eigen::Vector3f& saturation_sign) { outer_saturation_ = saturation_sign; }

private:
    Gains gains_;
    Eigen::Vector3f integrator_ = Eigen::Vector3f::Zero();
    Eigen::Vector3f outer_saturation_ = Eigen::Vector3f::Zero();
};

}  // namespace control
