#include "firmware/modules/estimator/estimator_module.hpp"

#include <cmath>

namespace estimator {

namespace {
constexpr float kGravity = 9.80665f;
const core::ParamDef kParams[] = {
    {"EST_ATT_KP", core::ParamType::Float, 1.0f, 0.f, 20.f, "1/s", "attitude correction gain (accelerometer)"},
    {"EST_ATT_KI", core::ParamType::Float, 0.05f, 0.f, 5.f, "1/s^2", "gyro bias learning gain"},
    {"EST_POS_GAIN", core::ParamType::Float, 0.1f, 0.f, 1.f, "", "position correction per fix"},
    {"EST_VEL_GAIN", core::ParamType::Float, 0.3f, 0.f, 1.f, "", "velocity correction per fix"},
    {"EST_POS_VEL", core::ParamType::Float, 0.1f, 0.f, 5.f, "1/s", "velocity correction from position error"},
    {"EST_BIAS_GAIN", core::ParamType::Float, 0.05f, 0.f, 1.f, "", "accelerometer bias learning per fix"},
};
}  // namespace

EstimatorModule::EstimatorModule(const core::Topic<msg::SensorImu>& imu, const core::Topic<msg::SensorPositionFix>& fix,
                                 core::Topic<msg::VehicleAttitude>& attitude,
                                 core::Topic<msg::VehicleLocalPosition>& position, core::ParamRegistry& params,
                                 const hal::Clock& clock)
    : imu_(imu), fix_(fix), attitude_(attitude), position_(position), registry_(params), clock_(clock) {}

bool EstimatorModule::init() { return table_.add(registry_, kParams, handles_); }

void EstimatorModule::update() {
    if (table_.changed()) {
        AttitudeFilter::Config ac;
        ac.kp = table_.f(handles_[0]);
        ac.ki = table_.f(handles_[1]);
        attitude_filter_.configure(ac);
        PositionFilter::Config pc;
        pc.pos_gain = table_.f(handles_[2]);
        pc.vel_gain = table_.f(handles_[3]);
        pc.pos_to_vel = table_.f(handles_[4]);
        pc.bias_gain = table_.f(handles_[5]);
        position_filter_.configure(pc);
    }
    msg::SensorPositionFix fix;
    if (fix_.update(fix)) {
        const Eigen::Vector3f p(fix.position_m[0], fix.position_m[1], fix.position_m[2]);
        const Eigen::Vector3f v(fix.velocity_m_s[0], fix.velocity_m_s[1], fix.velocity_m_s[2]);
        if (fix.valid && p.allFinite()) {
            position_filter_.correct(p, v, v.allFinite());
            // The attitude filter's acceleration reference must not come from the accelerometer it
            // corrects: differentiate the fix's own velocity, low-passed (0.5 s).
            if (v.allFinite() && last_fix_us_ != 0 && fix.timestamp_us > last_fix_us_) {
                const float dtf = static_cast<float>(fix.timestamp_us - last_fix_us_) * 1e-6f;
                if (dtf < 1.f) {
                    const float alpha = dtf / (0.5f + dtf);
                    fix_accel_ += alpha * ((v - last_fix_v_) / dtf - fix_accel_);
                }
            }
            if (v.allFinite()) {
                last_fix_v_ = v;
                last_fix_us_ = fix.timestamp_us;
            }
            have_fix_ = true;
        } else if (fix.valid) {
            ++rejected_;
        }
    }

    msg::SensorImu imu;
    if (!imu_.update(imu)) return;
    const Eigen::Vector3f gyro(imu.gyro_rad_s[0], imu.gyro_rad_s[1], imu.gyro_rad_s[2]);
    const Eigen::Vector3f accel(imu.accel_m_s2[0], imu.accel_m_s2[1], imu.accel_m_s2[2]);
    const float dt = last_imu_us_ == 0 ? 0.f : static_cast<float>(imu.timestamp_us - last_imu_us_) * 1e-6f;
    const bool first = last_imu_us_ == 0;
    if (!gyro.allFinite() || !accel.allFinite() || (!first && (imu.timestamp_us <= last_imu_us_ || dt > 0.05f))) {
        ++rejected_;
        if (gyro.allFinite() && accel.allFinite()) last_imu_us_ = imu.timestamp_us;  // resync after a gap
        return;
    }
    last_imu_us_ = imu.timestamp_us;
    if (first) {
        attitude_filter_.reset(accel, 0.f);  // no magnetometer: yaw starts at 0 (facing north)
        return;
    }
    attitude_filter_.update(gyro, accel, fix_accel_, dt);
    const Eigen::Quaternionf& q = attitude_filter_.attitude();
    const Eigen::Vector3f a_ned = q * accel + Eigen::Vector3f(0.f, 0.f, kGravity);
    position_filter_.predict(a_ned, dt);

    const uint64_t now = clock_.now_us();
    msg::VehicleAttitude att;
    att.timestamp_us = now;
    att.q[0] = q.w();
    att.q[1] = q.x();
    att.q[2] = q.y();
    att.q[3] = q.z();
    for (int i = 0; i < 3; ++i) {
        att.rates_rad_s[i] = attitude_filter_.rates()(i);
        att.gyro_bias_rad_s[i] = attitude_filter_.gyro_bias()(i);
    }
    attitude_.publish(att);

    msg::VehicleLocalPosition lp;
    lp.timestamp_us = now;
    for (int i = 0; i < 3; ++i) {
        lp.position_m[i] = position_filter_.position()(i);
        lp.velocity_m_s[i] = position_filter_.velocity()(i);
        lp.acceleration_m_s2[i] = position_filter_.acceleration()(i);
    }
    lp.valid = have_fix_ && position_filter_.initialised();
    position_.publish(lp);
}

}  // namespace estimator
