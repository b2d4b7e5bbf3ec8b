#pragma once
#include <Eigen/Core>

namespace estimator {

// Position and velocity in NED from the IMU's acceleration (rotated to NED, gravity added back)
// corrected by the position fix: a fixed-gain observer per axis, the steady state of a Kalman
// filter for a double integrator. The velocity also learns an acceleration bias so a slightly
// mis-scaled accelerometer does not leave a lag.
class PositionFilter {
public:
    struct Config {
        float pos_gain = 0.1f;     // per fix (0..1)
        float vel_gain = 0.3f;     // per fix, on the velocity error
        float pos_to_vel = 0.1f;   // per fix, velocity (m/s) from the position error (m)
        float bias_gain = 0.05f;   // 1/s^2 per fix
    };
    void configure(const Config& c) { config_ = c; }
    void reset(const Eigen::Vector3f& position, const Eigen::Vector3f& velocity);
    // a_ned: acceleration in NED (specific force rotated, plus g).
    void predict(const Eigen::Vector3f& a_ned, float dt);
    void correct(const Eigen::Vector3f& position, const Eigen::Vector3f& velocity, bool use_velocity);

    const Eigen::Vector3f& position() const { return p_; }
    const Eigen::Vector3f& velocity() const { return v_; }
    const Eigen::Vector3f& acceleration() const { return a_; }
    const Eigen::Vector3f& accel_bias() const { return bias_; }
    bool initialised() const { return initialised_; }

private:
    Config config_;
    Eigen::Vector3f p_ = Eigen::Vector3f::Zero();
    Eigen::Vector3f v_ = Eigen::Vector3f::Zero();
    Eigen::Vector3f a_ = Eigen::Vector3f::Zero();
    Eigen::Vector3f bias_ = Eigen::Vector3f::Zero();
    bool initialised_ = false;
};

}  // namespace estimator
