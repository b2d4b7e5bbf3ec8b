#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace estimator {

// Mahony-style complementary attitude filter with gyro-bias estimate. The accelerometer measures
// specific force f = R^T (a - g); rather than assume a = 0, the filter takes the vehicle's NED
// acceleration (from the position loop) as the reference, so manoeuvres do not tilt it, and the
// same correction makes yaw observable whenever the vehicle accelerates horizontally (there is no
// magnetometer on this vehicle).
class AttitudeFilter {
public:
    struct Config {
        float kp = 1.0f;       // correction gain, 1/s
        float ki = 0.05f;      // bias gain, 1/s^2
        float max_bias = 0.1f; // rad/s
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
    bool initialised_ = false;
};

}  // namespace estimator
