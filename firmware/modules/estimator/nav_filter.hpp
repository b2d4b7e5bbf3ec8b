#pragma once
#include <cstdint>

#include <Eigen/Core>

#include "firmware/modules/estimator/nav_state.hpp"

namespace estimator {

// Noise, initial uncertainty and covariance-prediction interval of the navigation filter.
// IMU noises are per sample at the IMU's rate (variance of a delta angle is (noise * dt)^2, as
// PX4's EKF2 defines them); bias noises are random walks per second of flight.
struct NavFilterConfig {
    // Defaults are the simulated IMU's (sim_host/world/imu_model, SIM_GYR_*, SIM_ACC_*): white
    // noise per sample and biases constant over a flight, so the bias random walks are only a
    // floor that keeps the bias variances from collapsing. A real IMU drifts with temperature and
    // needs PX4-like walks (1e-3 rad/s^2, 3e-3 m/s^3); larger values than the sensor's make the
    // filter pessimistic (its NEES low), which is what the earlier 5-7 times inflated noises did.
    float gyro_noise = 0.003f;       // rad/s
    float accel_noise = 0.05f;       // m/s^2
    float gyro_bias_noise = 1e-6f;   // rad/s^2
    float accel_bias_noise = 3e-5f;  // m/s^3
    float clip_velocity_sd = 0.5f;   // m/s, velocity uncertainty added by one clipped sample
    // m/s, velocity uncertainty added by one sample lost near a surface. In free flight the lost
    // specific force is its neighbours' (a smooth flight); widening there too, as often as 5 %
    // CAN loss loses samples, leaves the tilt unobservable (measured: tilt RMS 0.004 -> 0.23 rad).
    float gap_velocity_sd = 0.3f;
    float cov_interval_s = 0.02f;      // covariance prediction period (decimated)
    float init_tilt_sd = 0.002f;       // rad, of the levelling at rest beyond the accel bias (noise)
    float init_yaw_sd = 0.5f;          // rad, when no heading reference aligned it
    float init_velocity_sd = 0.5f;     // m/s
    float init_position_sd = 0.5f;     // m
    float init_gyro_bias_sd = 0.002f;  // rad/s (SIM_GYR_BIAS)
    float init_accel_bias_sd = 0.05f;  // m/s^2 (SIM_ACC_BIAS)
};

// Result of one scalar fusion: the innovation, its variance and whether it was applied.
struct FusionResult {
    float innovation = 0.f;
    float variance = 0.f;
    float test_ratio = 0.f;  // innovation^2 / (gate^2 * variance)
    bool fused = false;
};

// Error-state (multiplicative) extended Kalman filter on the nominal NavState. The 15 error
// states are, in order: attitude (a rotation vector in NED, q_true = exp(dtheta) * q), velocity,
// position, gyro bias, accelerometer bias. The nominal state advances with every IMU delta; the
// covariance is predicted on the deltas accumulated over cov_interval_s (it changes slowly, and
// smaller float steps only add rounding) and always brought up to date before a fusion.
// Measurements are scalar updates: a position or velocity axis, and a heading.
class NavFilter {
public:
    static constexpr int kStates = 15;
    using Matrix = Eigen::Matrix<float, kStates, kStates>;
    using Vector = Eigen::Matrix<float, kStates, 1>;
    enum Index : int { kAtt = 0,
                       kVel = 3,
                       kPos = 6,
                       kGyroBias = 9,
                       kAccelBias = 12 };

    void configure(const NavFilterConfig& c) { config_ = c; }
    const NavFilterConfig& config() const { return config_; }

    // Starts the filter at a state; yaw_known says whether the heading came from a reference
    // (its variance is then yaw_sd^2, else init_yaw_sd^2).
    void reset(const NavState& state, float yaw_sd, bool yaw_known);

    void predict(const ImuDelta& d);
    // Brings the covariance up to the nominal state's time (done before every fusion).
    void flush_covariance();

    // Scalar update of one axis (0..2) of the position or velocity with measurement noise
    // variance r. Gated: applied only when the test ratio is at most 1 (gate in standard
    // deviations); a gate <= 0 fuses without a test.
    FusionResult fuse_position(int axis, float measured, float r, float gate);
    FusionResult fuse_velocity(int axis, float measured, float r, float gate);
    // Heading from a magnetometer: the body field rotated to NED with the current attitude must
    // point at the declination. r in rad^2.
    FusionResult fuse_heading(const Eigen::Vector3f& field_body, float declination, float r, float gate);
    // Innovation of that heading measurement without fusing (for alignment checks).
    float heading_innovation(const Eigen::Vector3f& field_body, float declination) const;

    // Defined resets after a measurement stayed rejected: the state group is set to the
    // measurement and its covariance to the measurement's, its correlations cleared.
    void reset_position(const Eigen::Vector3f& p, float variance);
    void reset_velocity(const Eigen::Vector3f& v, float variance);
    void reset_yaw(float yaw_change, float variance);

    const NavState& state() const { return state_; }
    const Matrix& covariance() const { return P_; }
    bool initialised() const { return initialised_; }

private:
    FusionResult fuse(const Eigen::Matrix<float, kStates, 1>& ph, float hph, float innovation, float r, float gate);
    // phi P phi^T for phi = I + a, a with the error dynamics' sparsity.
    Matrix propagate_covariance(const Matrix& a) const;
    void inject(const Vector& dx);
    void clear_correlations(int index);
    void condition();

    NavFilterConfig config_;
    NavState state_;
    Matrix P_ = Matrix::Zero();
    bool initialised_ = false;
    // Accumulated since the last covariance prediction.
    float acc_dt_ = 0.f;
    Eigen::Vector3f acc_dvel_ned_ = Eigen::Vector3f::Zero();  // specific force * dt, NED
    float acc_dangle_var_ = 0.f;
    float acc_dvel_var_ = 0.f;
};

}  // namespace estimator
