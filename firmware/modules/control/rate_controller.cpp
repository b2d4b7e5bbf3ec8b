#include "firmware/modules/control/rate_controller.hpp"

namespace control {

void RateController::configure(const Config& config) {
    Pid3::Gains g;
    g.kp = config.kp;
    g.ki = config.ki;
    g.kd = config.kd;
    g.integrator_limit = config.integrator_limit;
    g.output_limit = Eigen::Vector3f::Constant(1.f);
    pid_.set_gains(g);
}

Eigen::Vector3f RateController::update(const Eigen::Vector3f& rate_setpoint, const Eigen::Vector3f& rates,
                                       const Eigen::Vector3f& angular_accel, float dt) {
    return pid_.update(rate_setpoint - rates, -angular_accel, dt);
}

}  // namespace control
