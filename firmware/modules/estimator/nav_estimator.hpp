#pragma once
#include <cstdint>

#include <Eigen/Core>

#include "firmware/core/ring_buffer.hpp"
#include "firmware/modules/estimator/nav_filter.hpp"
#include "firmware/msg/estimator_status.hpp"

namespace estimator {

struct NavEstimatorConfig {
    NavFilterConfig filter;
    float fix_delay_s = 0.1f;   // the fix's age when it arrives: the fusion horizon's delay
    float pos_noise_m = 0.05f;  // floors under the fix's own reported standard deviations
    float vel_noise_m_s = 0.05f;
    float heading_noise_rad = 0.012f;  // 0.003 G of noise across a 0.25 G horizontal field
    float declination_rad = 0.f;       // of the Earth's field at the flying site
    float pos_gate = 5.f;              // standard deviations
    float vel_gate = 5.f;
    float heading_gate = 5.f;
    float reset_timeout_s = 5.f;    // a measurement rejected this long resets its state group
    float align_time_s = 0.2f;      // accelerometer averaged this long at start for roll and pitch
    float yaw_aligned_sd = 0.1f;    // without a magnetometer: yaw counts as aligned below this
    float accel_clip_m_s2 = 150.f;  // an accelerometer axis at or beyond this counts as clipped
    bool use_mag = true;
    // The Earth's field where the vehicle flies (what a flight controller takes from a world
    // magnetic model); a sample whose strength or inclination in NED is further than the
    // tolerances from it is disturbed (steel, currents, the ground) and not used at all. A
    // strength tolerance <= 0 turns the check off.
    float mag_strength_gauss = 0.5f;
    float mag_inclination_rad = 1.0472f;      // 60 deg, field below the horizontal positive
    float mag_strength_tol_gauss = 0.02f;     // noise 0.003 G per axis
    float mag_inclination_tol_rad = 0.0524f;  // 3 deg; noise 0.35 deg
    // Before its first use (yaw alignment), the field must have passed the check this long:
    // a disturbance near the ground fades with height, and its edge still bends the heading
    // (0.1 G across the 0.25 G horizontal field is 0.4 rad) while strength and inclination
    // hardly change.
    float mag_clean_time_s = 1.f;
};

struct FixMeasurement {
    uint64_t time_us = 0;  // when it was measured
    Eigen::Vector3f position = Eigen::Vector3f::Zero();
    Eigen::Vector3f velocity = Eigen::Vector3f::Zero();
    float position_sd = 0.f;
    float velocity_sd = 0.f;
    bool has_velocity = false;
};

struct MagMeasurement {
    uint64_t time_us = 0;
    Eigen::Vector3f field = Eigen::Vector3f::Zero();  // body FRD, calibration offsets removed
};

// The navigation filter behind a delayed fusion horizon, as PX4's EKF2 runs it: IMU deltas wait
// in a buffer as long as the position fix is late (fix_delay_s), the filter advances on the
// oldest ones and fuses each measurement at the instant it was measured, and an output
// predictor brings the horizon state forward to now by integrating the newer deltas again (only
// after a fusion changed the horizon; otherwise it advances by the newest delta alone, which
// gives the same numbers). Before the first fix, and during alignment, it says so.
class NavEstimator {
public:
    static constexpr size_t kImuHistory = 96;  // 384 ms at 250 Hz: covers EST_FIX_DELAY's range

    // Innovation bookkeeping, per group: position, velocity, heading.
    struct Group {
        Eigen::Vector3f innovation = Eigen::Vector3f::Zero();
        float test_ratio = 0.f;
        float nis = 0.f;
        float nis_sum = 0.f;  // over the fused ones: the mean NIS, 3 (or 1 for heading) if consistent
        uint32_t fused = 0;
        uint32_t rejected = 0;
        uint32_t resets = 0;
        uint64_t rejecting_since_us = 0;
        bool rejecting = false;  // the last one was rejected
    };

    void configure(const NavEstimatorConfig& c);
    void add_fix(const FixMeasurement& m);
    void add_mag(const MagMeasurement& m);
    // One IMU sample: mean rate (rad/s) and mean specific force (m/s^2) over dt ending at time_us.
    void add_imu(uint64_t time_us, const Eigen::Vector3f& gyro, const Eigen::Vector3f& accel, float dt);

    const NavState& output() const { return output_; }
    const Eigen::Vector3f& rates() const { return rates_; }
    const Eigen::Vector3f& acceleration_ned() const { return accel_ned_; }
    bool tilt_aligned() const { return tilt_aligned_; }
    bool position_valid() const { return have_fix_; }
    const NavFilter& filter() const { return filter_; }
    const Group& position_group() const { return pos_; }
    const Group& velocity_group() const { return vel_; }
    const Group& heading_group() const { return hdg_; }
    uint32_t clipped_samples() const { return clipped_; }
    // IMU samples missing between those that arrived, judged by the sensor's own period.
    uint32_t lost_imu_samples() const { return imu_lost_; }
    // Whether the vehicle may touch a surface now (EstimatorModule: sonar close, or landing).
    void set_near_surface(bool near) { near_surface_ = near; }
    float imu_period_s() const { return imu_period_s_; }
    uint32_t mag_disturbed_samples() const { return mag_disturbed_; }
    // Strength or inclination of the field, rotated to NED with the horizon's attitude, outside
    // the configured tolerances.
    bool mag_disturbed(const Eigen::Vector3f& field_body) const;
    // Fills everything but timestamp_us and rejected_samples.
    void fill_status(msg::EstimatorStatus& s) const;

private:
    // Samples lost before one that came dt after its predecessor (and learns the period).
    uint8_t count_lost(float dt);
    void align(const Eigen::Vector3f& accel, float dt, uint64_t time_us);
    // Moves the filter up to the horizon, fusing what is due; true when a fusion changed it.
    bool advance_horizon(uint64_t newest_us);
    void fuse_fix(const FixMeasurement& m);
    void fuse_mag(const MagMeasurement& m);
    void fuse_group(Group& g, bool velocity, const Eigen::Vector3f& z, float r, uint64_t time_us);
    void repredict_output();
    // How long before the horizon state a measurement was taken (0 to one IMU interval), and the
    // horizon's acceleration in NED, to bring a measurement forward over that gap.
    float measurement_gap_s(uint64_t time_us) const;
    Eigen::Vector3f horizon_accel_ned() const;
    // Counts a rejection; true when the group has now been rejected for the reset timeout (the
    // caller resets the state to the measurement; the count of resets is kept here).
    bool reject(Group& g, uint64_t time_us) const;

    NavEstimatorConfig config_;
    uint64_t delay_us_ = 100000;  // config_.fix_delay_s, in the IMU's time unit
    NavFilter filter_;
    core::RingBuffer<ImuDelta, kImuHistory> imu_;  // newer than the horizon
    ImuDelta horizon_imu_;                         // the last one the filter advanced on
    core::RingBuffer<FixMeasurement, 8> fixes_;    // not yet fused
    core::RingBuffer<MagMeasurement, 16> mags_;
    NavState output_;
    Eigen::Vector3f rates_ = Eigen::Vector3f::Zero();
    Eigen::Vector3f accel_ned_ = Eigen::Vector3f::Zero();
    // Alignment.
    Eigen::Vector3f accel_sum_ = Eigen::Vector3f::Zero();
    float align_elapsed_ = 0.f;
    int align_samples_ = 0;
    bool tilt_aligned_ = false;
    bool yaw_aligned_ = false;
    bool mag_used_ = false;
    bool have_fix_ = false;
    Group pos_, vel_, hdg_;
    uint32_t clipped_ = 0;
    uint32_t imu_lost_ = 0;
    bool near_surface_ = false;
    float imu_period_s_ = 0.f;  // learnt from the intervals; 0 before the first
    uint32_t mag_disturbed_ = 0;
    bool mag_disturbed_now_ = false;
    uint64_t mag_clean_since_us_ = 0;
    bool mag_clean_started_ = false;
};

}  // namespace estimator
