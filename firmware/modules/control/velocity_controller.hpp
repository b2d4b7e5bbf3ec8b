#pragma once
#include <Eigen/Core>

#include "firmware/modules/control/pid.hpp"

namespace control {

// Velocity PID in local NED -> desired acceleration -> normalised thrust vector. Thrust is taken
// proportional to throttle, so hovering (specific force g up) needs hover_throttle:
// T = hover * (a_sp - g_ned) / g. Vertical thrust is limited first, then the tilt and the
// horizontal part get what is left of max thrust (altitude before position, as PX4 does).
class VelocityController {
public:
    struct Config {
        Eigen::Vector3f kp = Eigen::Vector3f(1.8f, 1.8f, 4.f);
        Eigen::Vector3f ki = Eigen::Vector3f(0.4f, 0.4f, 2.f);
        Eigen::Vector3f kd = Eigen::Vector3f(0.2f, 0.2f, 0.f);
        float hover_throttle = 0.5f;
        float thrust_min = 0.08f;
        float thrust_max = 0.9f;
        float max_tilt_rad = 0.6f;
        float max_accel_m_s2 = 8.f;
    };

    void configure(const Config& config);
    void reset() { pid_.reset(); }

    // velocity, acceleration: estimates in NED; accel_ff: acceleration wanted on top of the PID's
    // (a turning target's centripetal one, so the integrator need not learn each bend). Returns
    // the thrust vector (NED, normalised).
    Eigen::Vector3f update(const Eigen::Vector3f& velocity_setpoint, const Eigen::Vector3f& velocity,
                           const Eigen::Vector3f& acceleration, float dt,
                           const Eigen::Vector3f& accel_ff = Eigen::Vector3f::Zero());

    const Pid3& pid() const { return pid_; }

private:
    Config config_;
    Pid3 pid_;
};

}  // namespace control
