#pragma once
#include <Eigen/Core>

#include "firmware/modules/control/pid.hpp"

namespace control {

// Body-rate PID -> normalised torque (-1..1), D on the measured rate.
class RateController {
public:
    struct Config {
        Eigen::Vector3f kp = Eigen::Vector3f(0.15f, 0.15f, 1.0f);
        Eigen::Vector3f ki = Eigen::Vector3f(0.2f, 0.2f, 0.1f);
        Eigen::Vector3f kd = Eigen::Vector3f(0.003f, 0.003f, 0.f);
        Eigen::Vector3f integrator_limit = Eigen::Vector3f(0.3f, 0.3f, 0.3f);
    };
    void configure(const Config& config);
    void reset() { pid_.reset(); }
    // angular_accel: measured derivative of the rates (zero when unknown).
    Eigen::Vector3f update(const Eigen::Vector3f& rate_setpoint, const Eigen::Vector3f& rates,
                           const Eigen::Vector3f& angular_accel, float dt);
    // Tells the integrator which axes the mixer cut.
    void hold_integrator(const Eigen::Vector3f& saturation_sign) { pid_.hold_integrator(saturation_sign); }

private:
    Pid3 pid_;
};

}  // namespace control
