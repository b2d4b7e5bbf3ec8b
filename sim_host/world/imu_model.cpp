#include "sim_host/world/imu_model.hpp"

#include <algorithm>

namespace sim {

namespace {
Vec3 draw(Rng& rng, double stddev) {
    const double x = rng.gaussian(0, stddev);
    const double y = rng.gaussian(0, stddev);
    const double z = rng.gaussian(0, stddev);
    return Vec3(x, y, z);
}
float saturate(double v, double range) { return static_cast<float>(std::clamp(v, -range, range)); }
}  // namespace

ImuModel::ImuModel(const ImuConfig& config, Rng& rng)
    : config_(config), rng_(rng), schedule_(config.rate_hz) {
    gyro_bias_ = draw(rng_, config_.gyro_bias_rad_s);
    accel_bias_ = draw(rng_, config_.accel_bias_m_s2);
}

bool ImuModel::step(uint64_t now_us, const Vec3& specific_force_frd, const Vec3& rate_frd,
                    hal::ImuSample& out) {
    force_sum_ += specific_force_frd;
    rate_sum_ += rate_frd;
    ++count_;
    if (!schedule_.due(now_us)) return false;
    const Vec3 gyro = rate_sum_ / count_ + gyro_bias_ + draw(rng_, config_.gyro_noise_rad_s);
    const Vec3 accel = force_sum_ / count_ + accel_bias_ + draw(rng_, config_.accel_noise_m_s2);
    force_sum_.setZero();
    rate_sum_.setZero();
    count_ = 0;
    out.timestamp_us = now_us;
    for (int i = 0; i < 3; ++i) {
        out.gyro_rad_s[i] = saturate(gyro[i], config_.gyro_range_rad_s);
        out.accel_m_s2[i] = saturate(accel[i], config_.accel_range_m_s2);
    }
    return true;
}

}  // namespace sim
