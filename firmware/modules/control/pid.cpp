#include "firmware/modules/control/pid.hpp"

#include <cmath>

namespace control {

Eigen::Vector3f Pid3::update(const Eigen::Vector3f& error, const Eigen::Vector3f& error_rate, float dt) {
    Eigen::Vector3f out;
    for (int i = 0; i < 3; ++i) {
        const float pd = gains_.kp(i) * error(i) + gains_.kd(i) * error_rate(i);
        const float unsat = pd + integrator_(i);
        const float limit = gains_.output_limit(i);
        const float sat = std::fmax(-limit, std::fmin(limit, unsat));
        const float step = gains_.ki(i) * error(i) * dt;
        // Integrate unless that pushes further into a saturation (ours or an outer limiter's).
        const bool own_sat = (unsat > limit && step > 0.f) || (unsat < -limit && step < 0.f);
        const bool outer_sat = outer_saturation_(i) * step > 0.f;
        if (!own_sat && !outer_sat) {
            const float il = gains_.integrator_limit(i);
            integrator_(i) = std::fmax(-il, std::fmin(il, integrator_(i) + step));
        }
        out(i) = sat;
    }
    outer_saturation_.setZero();
    return out;
}

}  // namespace control
