#pragma once
#include <cstdint>

#include "hal/imu.hpp"
#include "sim_host/world/frames.hpp"
#include "sim_host/world/rng.hpp"
#include "sim_host/world/schedule.hpp"
#include "sim_host/world/profiled.hpp"

namespace sim {

struct ImuConfig {
    double rate_hz = 250.0;
    double gyro_noise_rad_s = 0.003;  // white noise per sample, standard deviation
    double gyro_bias_rad_s = 0.002;   // standard deviation of the constant bias drawn at start
    double accel_noise_m_s2 = 0.05;
    double accel_bias_m_s2 = 0.05;
    double gyro_range_rad_s = 34.9;   // +-2000 deg/s: readings saturate there
    double accel_range_m_s2 = 156.9;  // +-16 g
};

// Gyro and accelerometer in body FRD. Each sample is the mean of the physics steps since the
// previous one (as a real IMU's decimation filter averages), plus bias and white noise, then
// saturated at the range.
class ImuModel {
public:
    ImuModel(const ImuConfig& config, Rng& rng);

    // Called once per physics step with that step's truth; true when a sample was produced.
    SIM_PROFILED bool step(uint64_t now_us, const Vec3& specific_force_frd, const Vec3& rate_frd,
                           hal::ImuSample& out);

    const Vec3& gyro_bias() const { return gyro_bias_; }
    const Vec3& accel_bias() const { return accel_bias_; }

private:
    ImuConfig config_;
    Rng& rng_;
    Schedule schedule_;
    Vec3 gyro_bias_;
    Vec3 accel_bias_;
    Vec3 force_sum_ = Vec3::Zero();
    Vec3 rate_sum_ = Vec3::Zero();
    int count_ = 0;
};

}  // namespace sim
