#pragma once
#include <Eigen/Core>

namespace estimator {

// Position and velocity in local NED: per axis a three-state Kalman filter (position, velocity,
// accelerometer bias) driven at IMU rate by the NED acceleration the attitude gives, and
// corrected by each position fix (position and velocity). The axes are independent because the
// acceleration input is already in NED.
class PositionFilter {
public:
    struct Config {
        float accel_noise_m_s2 = 0.35f;     // white noise on the acceleration input
        float bias_walk_m_s3 = 0.02f;       // random walk of the accelerometer bias
        float min_position_std_m = 0.02f;   // floor on the fix's stated accuracy
        float min_velocity_std_m_s = 0.02f;
        float initial_std_m = 1.0f;
        float gate_sigma = 8.0f;            // innovations beyond this many sigma are refused
        uint32_t max_rejections = 10;       // in a row: then the fix is right and we are not
    };

    void configure(const Config& c) { config_ = c; }
    void reset(const Eigen::Vector3f& position, const Eigen::Vector3f& velocity);
    bool initialised() const { return initialised_; }

    // acceleration: NED, gravity removed (m/s^2).
    void predict(const Eigen::Vector3f& acceleration, float dt);
    // Returns false when the fix was refused (non-finite or an innovation outside the gate).
    bool correct(const Eigen::Vector3f& position, const Eigen::Vector3f& velocity, float position_std,
                 float velocity_std);

    Eigen::Vector3f position() const;
    Eigen::Vector3f velocity() const;
    Eigen::Vector3f accel_bias() const;
    // Bias-corrected acceleration of the last prediction.
    const Eigen::Vector3f& acceleration() const { return acceleration_; }
    Eigen::Vector3f position_std() const;
    uint32_t rejected() const { return rejected_; }
    uint32_t resets() const { return resets_; }

private:
    Config config_;
    Eigen::Vector3f x_[3];  // per axis: position, velocity, bias
    Eigen::Matrix3f p_[3];
    Eigen::Vector3f acceleration_ = Eigen::Vector3f::Zero();
    bool initialised_ = false;
    uint32_t rejected_ = 0;
    uint32_t rejected_in_row_ = 0;
    uint32_t resets_ = 0;
};

}  // namespace estimator
