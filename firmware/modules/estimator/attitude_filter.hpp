#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace estimator {

// Mahony-style complementary attitude filter with gyro-bias estimate. The accelerometer measures
// specific force f = R^T (a - g); rather than assume a = 0, the filter takes the vehicle's NED
// acceleration (from the position loop) as the reference, so manoeuvres do not tilt it, and the
// same correction makes yaw observable whenever the vehicle accelerates horizontally (there is no
// magnetometer on this vehicle). That reference comes from the position fixes, low-passed and a
// little late; the accelerometer reading is brought through the same lag before the two are
// compared, so that the reference's lag does not pull the attitude at every change of
// acceleration (measured before: 0.1-0.4 rad of roll error in the follower's turns).
class AttitudeFilter {
public:
    struct Config {
        float kp = 1.0f;       // correction gain, 1/s
        float ki = 0.05f;      // bias gain, 1/s^2
        float max_bias = 0.1f; // rad/s
        float reference_tau_s = 0.5f;    // low-pass time constant of the acceleration reference
        float reference_delay_s = 0.1f;  // its age beyond that: fix differencing and hold (10 Hz)
    };
    void configure(const Config& c) { config_ = c; }
    // Aligns roll and pitch with a specific-force reading at rest; yaw as given.
    void reset(const Eigen::Vector3f& accel_body, float yaw_rad);

    // gyro, accel: body FRD; accel_ned: the vehicle's estimated acceleration in NED.
    void update(const Eigen::Vector3f& gyro, const Eigen::Vector3f& accel, const Eigen::Vector3f& accel_ned, float dt);

    const Eigen::Quaternionf& attitude() const { return q_; }
    const Eigen::Vector3f& gyro_bias() const { return bias_; }
    const Eigen::Vector3f& rates() const { return rates_; }
    bool initialised() const { return initialised_; }

private:
    Config config_;
    Eigen::Quaternionf q_ = Eigen::Quaternionf::Identity();
    Eigen::Vector3f bias_ = Eigen::Vector3f::Zero();
    Eigen::Vector3f rates_ = Eigen::Vector3f::Zero();
    // The measured specific force in NED through the reference's lag (two first-order stages).
    Eigen::Vector3f lagged_f_ned_[2] = {Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero()};
    bool lag_primed_ = false;
    bool initialised_ = false;
};

}  // namespace estimator
