#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace estimator {

// Attitude from the IMU, Mahony style: the gyro is integrated and a proportional-integral
// correction (whose integral is the gyro bias) pulls the estimate towards a reference.
//
// Without aiding the reference is gravity: the accelerometer's specific force must point up.
// That is wrong whenever the vehicle accelerates (the estimate tilts into the turn), and it
// says nothing about heading. With a position fix the reference becomes the specific force the
// fix's own acceleration implies, a_fix - g: compared with the specific force the estimate
// predicts in NED (both low-passed alike so their delays match), it corrects tilt during
// manoeuvres and, whenever the vehicle accelerates horizontally, heading as well (velocity-aided
// heading, as autopilots do without a compass). Quaternion w,x,y,z rotates body FRD into NED.
class AttitudeFilter {
public:
    struct Config {
        float kp = 1.0f;               // 1/s: tilt correction
        float ki = 0.005f;             // 1/s^2: gyro bias learning (tilt); more destabilises the aided loop
        float heading_kp = 0.5f;       // 1/s: heading correction while accelerating
        float heading_ki = 0.001f;     // 1/s^2: z gyro bias learning from heading
        float heading_min_accel_m_s2 = 0.6f;  // horizontal acceleration that makes heading observable
        float accel_gate_m_s2 = 2.5f;  // unaided: trust the accelerometer when | |f| - g | is below
        float bias_limit_rad_s = 0.05f;
    };

    void configure(const Config& c) { config_ = c; }
    // Levels the estimate from one accelerometer sample, with the given heading.
    void align(const Eigen::Vector3f& accel_m_s2, float yaw_rad = 0.f);

    // gyro (rad/s) and accel (specific force, m/s^2) in body FRD; dt in seconds. When aided is
    // true the last correct() stands and the raw gravity reference is not used.
    void update(const Eigen::Vector3f& gyro, const Eigen::Vector3f& accel, float dt, bool aided);

    // Aiding: predicted and reference specific force in NED (m/s^2), both low-passed alike; dt is
    // the time since the previous call. The correction it computes holds until the next call.
    void correct(const Eigen::Vector3f& predicted_ned, const Eigen::Vector3f& reference_ned, float dt);

    const Eigen::Quaternionf& attitude() const { return q_; }
    const Eigen::Vector3f& gyro_bias() const { return bias_; }
    const Eigen::Vector3f& rates() const { return rates_; }  // gyro minus bias
    float last_heading_error() const { return heading_error_; }
    bool heading_observable() const { return heading_observable_; }

private:
    Config config_;
    Eigen::Quaternionf q_ = Eigen::Quaternionf::Identity();
    Eigen::Vector3f bias_ = Eigen::Vector3f::Zero();
    Eigen::Vector3f rates_ = Eigen::Vector3f::Zero();
    Eigen::Vector3f aiding_rate_ned_ = Eigen::Vector3f::Zero();
    float heading_error_ = 0.f;
    bool heading_observable_ = false;
};

}  // namespace estimator
