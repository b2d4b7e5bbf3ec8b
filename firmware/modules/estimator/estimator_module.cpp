#include "firmware/modules/estimator/estimator_module.hpp"

#include <cmath>

namespace estimator {
namespace {

constexpr float kGravity = 9.80665f;

Eigen::Vector3f vec(const float* v) { return Eigen::Vector3f(v[0], v[1], v[2]); }

}  // namespace

EstimatorModule::EstimatorModule(core::ParamRegistry& params, const core::Topic<msg::SensorImu>& imu,
                                 const core::Topic<msg::SensorPositionFix>& fix,
                                 core::Topic<msg::VehicleAttitude>& attitude,
                                 core::Topic<msg::VehicleLocalPosition>& local_position)
    : params_(params), imu_sub_(imu), fix_sub_(fix), attitude_out_(attitude), position_out_(local_position) {
    params_ok_ = params.find("ATT_KP").valid() || params.add(kEstimatorParams, kEstimatorParamCount);
    read_params();
}

void EstimatorModule::read_params() {
    params_generation_ = params_.generation();
    auto f = [&](const char* name) { return params_.get_float(params_.find(name)); };
    AttitudeFilter::Config a;
    a.kp = f("ATT_KP");
    a.ki = f("ATT_KI");
    a.heading_kp = f("ATT_HDG_KP");
    a.heading_ki = f("ATT_HDG_KI");
    a.heading_min_accel_m_s2 = f("ATT_HDG_MIN_ACC");
    attitude_.configure(a);
    aiding_tau_s_ = f("ATT_HDG_TAU");
    PositionFilter::Config p;
    p.accel_noise_m_s2 = f("EKF_ACC_NOISE");
    p.bias_walk_m_s3 = f("EKF_BIAS_WALK");
    p.gate_sigma = f("EKF_GATE");
    position_.configure(p);
}

void EstimatorModule::update() {
    if (params_.generation() != params_generation_) read_params();
    msg::SensorImu imu;
    if (imu_sub_.update(imu)) on_imu(imu);
    msg::SensorPositionFix fix;
    if (fix_sub_.update(fix)) on_fix(fix);
}

void EstimatorModule::on_imu(const msg::SensorImu& s) {
    Eigen::Vector3f gyro = vec(s.gyro_rad_s);
    Eigen::Vector3f accel = vec(s.accel_m_s2);
    if (!gyro.allFinite() || !accel.allFinite()) return;
    if (!aligned_) {
        attitude_.align(accel);
        aligned_ = true;
        last_imu_us_ = s.timestamp_us;
        return;
    }
    float dt = static_cast<float>(s.timestamp_us - last_imu_us_) * 1e-6f;
    last_imu_us_ = s.timestamp_us;
    if (!(dt > 0.f) || dt > 0.1f) return;  // a gap: skip the step rather than integrate garbage

    // Aiding lapses when fixes stop (0.5 s): the attitude falls back on gravity.
    aided_ = have_fix_ && s.timestamp_us < last_fix_us_ + 500000;
    attitude_.update(gyro, accel, dt, aided_);
    Eigen::Vector3f force_ned = attitude_.attitude() * accel;
    Eigen::Vector3f accel_ned = force_ned + Eigen::Vector3f(0.f, 0.f, kGravity);
    position_.predict(accel_ned, dt);
    // The mean predicted force between two fixes is what the fix's velocity difference measures:
    // the same interval, so the same timing.
    predicted_force_sum_ += force_ned * dt;
    predicted_time_sum_ += dt;

    msg::VehicleAttitude att;
    att.timestamp_us = s.timestamp_us;
    const Eigen::Quaternionf& q = attitude_.attitude();
    att.q[0] = q.w();
    att.q[1] = q.x();
    att.q[2] = q.y();
    att.q[3] = q.z();
    for (int i = 0; i < 3; ++i) {
        att.rates_rad_s[i] = attitude_.rates()[i];
        att.gyro_bias_rad_s[i] = attitude_.gyro_bias()[i];
    }
    attitude_out_.publish(att);

    if (position_.initialised()) {
        msg::VehicleLocalPosition lp;
        lp.timestamp_us = s.timestamp_us;
        Eigen::Vector3f p = position_.position(), v = position_.velocity(), a = position_.acceleration();
        for (int i = 0; i < 3; ++i) {
            lp.position_m[i] = p[i];
            lp.velocity_m_s[i] = v[i];
            lp.acceleration_m_s2[i] = a[i];
        }
        lp.valid = true;
        position_out_.publish(lp);
    }
}

void EstimatorModule::on_fix(const msg::SensorPositionFix& f) {
    if (!f.valid) return;
    Eigen::Vector3f pos = vec(f.position_m), vel = vec(f.velocity_m_s);
    position_.correct(pos, vel, f.position_std_m, f.velocity_std_m_s);
    if (have_fix_ && f.timestamp_us > last_fix_us_ && vel.allFinite()) {
        float dt = static_cast<float>(f.timestamp_us - last_fix_us_) * 1e-6f;
        if (dt < 1.f) {
            Eigen::Vector3f measured_force = (vel - last_fix_velocity_) / dt - Eigen::Vector3f(0.f, 0.f, kGravity);
            if (predicted_time_sum_ > 0.f) {
                Eigen::Vector3f predicted_force = predicted_force_sum_ / predicted_time_sum_;
                // One low-pass for both, run at the fix rate: fix noise differentiated is loud.
                float alpha = dt / (aiding_tau_s_ + dt);
                measured_force_lp_ += alpha * (measured_force - measured_force_lp_);
                predicted_force_lp_ += alpha * (predicted_force - predicted_force_lp_);
                attitude_.correct(predicted_force_lp_, measured_force_lp_, dt);
            }
        }
    } else if (!have_fix_) {
        // Start both low-passes where they will agree: at rest, the force is -g.
        predicted_force_lp_ = attitude_.attitude() * Eigen::Vector3f(0.f, 0.f, -kGravity);
        measured_force_lp_ = predicted_force_lp_;
    }
    predicted_force_sum_.setZero();
    predicted_time_sum_ = 0.f;
    have_fix_ = true;
    last_fix_velocity_ = vel;
    last_fix_us_ = f.timestamp_us;
}

}  // namespace estimator
