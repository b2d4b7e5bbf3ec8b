#pragma once
// A simulated flight for the navigation filter's tests: a closed-form truth (attitude, position,
// velocity, acceleration as functions of time) turned into IMU, position-fix and magnetometer
// samples with biases, noise and a fix delay, fed to a NavEstimator the way the estimator task
// feeds it. Independent of the filter: the IMU samples come from differencing the truth.
#include <cmath>
#include <functional>
#include <random>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "firmware/modules/estimator/nav_estimator.hpp"

namespace navtest {

constexpr double kG = 9.80665;

struct Truth {
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
};

using Trajectory = std::function<Truth(double)>;

struct SceneConfig {
    double imu_rate_hz = 250.0;
    double fix_rate_hz = 10.0;
    double mag_rate_hz = 50.0;
    double fix_delay_s = 0.0;   // true delay of the fix
    double gyro_noise = 0.003;  // per sample
    double accel_noise = 0.05;
    Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();
    Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();
    double pos_noise = 0.05;
    double vel_noise = 0.05;
    double mag_noise = 0.003;
    bool with_mag = true;
    // Added to the Earth's field (NED, gauss) before this time: a disturbance that then goes.
    Eigen::Vector3d mag_disturbance = Eigen::Vector3d::Zero();
    double mag_disturbance_until_s = 0.0;
    double declination_rad = 0.05;
    double inclination_rad = 1.05;
    double field_gauss = 0.5;
    unsigned seed = 1;
    // Adds to the fix's position from this time on (a jump), if finite.
    double jump_time_s = NAN;
    Eigen::Vector3d jump = Eigen::Vector3d::Zero();
};

inline Eigen::Vector3d earth_field(const SceneConfig& c) {
    return c.field_gauss * Eigen::Vector3d(std::cos(c.inclination_rad) * std::cos(c.declination_rad),
                                           std::cos(c.inclination_rad) * std::sin(c.declination_rad),
                                           std::sin(c.inclination_rad));
}

inline Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& q) {
    Eigen::AngleAxisd aa(q.w() < 0 ? Eigen::Quaterniond(-q.coeffs()) : q);
    return aa.angle() * aa.axis();
}

// Error of the estimate against the truth as the filter defines it: q_true = exp(e) * q_est.
inline Eigen::Vector3d attitude_error(const Eigen::Quaterniond& truth, const Eigen::Quaternionf& est) {
    return rotation_vector(truth * est.cast<double>().conjugate());
}

inline double tilt_error(const Eigen::Quaterniond& truth, const Eigen::Quaternionf& est) {
    return attitude_error(truth, est).head<2>().norm();
}

// Steps a scene: each call to step() is one IMU sample, after the due fixes and magnetometer
// samples were handed over (as the estimator task reads them before the IMU).
class Scene {
public:
    Scene(const SceneConfig& c, Trajectory truth) : c_(c), truth_(std::move(truth)), rng_(c.seed) {}

    estimator::NavEstimator& nav() { return nav_; }
    double time() const { return k_ / c_.imu_rate_hz; }
    Truth truth_at(double t) const { return truth_(t); }

    void step() {
        const double dt = 1.0 / c_.imu_rate_hz;
        const double t0 = k_ * dt, t1 = (k_ + 1) * dt;
        ++k_;
        const Truth a = truth_(t0), b = truth_(t1), mid = truth_(0.5 * (t0 + t1));
        const Eigen::Vector3d rate = rotation_vector(a.q.conjugate() * b.q) / dt;
        const Eigen::Vector3d force = mid.q.conjugate() * (mid.a - Eigen::Vector3d(0, 0, kG));
        const Eigen::Vector3d gyro = rate + c_.gyro_bias + noise3(c_.gyro_noise);
        const Eigen::Vector3d accel = force + c_.accel_bias + noise3(c_.accel_noise);
        const uint64_t now_us = static_cast<uint64_t>(std::llround(t1 * 1e6));
        // Fixes measured up to now - delay are delivered now, stamped with their measurement time.
        while (next_fix_s_ + c_.fix_delay_s <= t1 + 1e-9) {
            const Truth m = truth_(next_fix_s_);
            estimator::FixMeasurement f;
            f.time_us = static_cast<uint64_t>(std::llround(next_fix_s_ * 1e6));
            Eigen::Vector3d p = m.p + noise3(c_.pos_noise);
            if (std::isfinite(c_.jump_time_s) && next_fix_s_ >= c_.jump_time_s) p += c_.jump;
            f.position = p.cast<float>();
            f.velocity = (m.v + noise3(c_.vel_noise)).cast<float>();
            f.position_sd = static_cast<float>(c_.pos_noise);
            f.velocity_sd = static_cast<float>(c_.vel_noise);
            f.has_velocity = true;
            nav_.add_fix(f);
            next_fix_s_ += 1.0 / c_.fix_rate_hz;
        }
        if (c_.with_mag && next_mag_s_ <= t1 + 1e-9) {
            const Eigen::Vector3d field =
                earth_field(c_) + (t1 < c_.mag_disturbance_until_s ? c_.mag_disturbance : Eigen::Vector3d::Zero());
            const Eigen::Vector3d m = b.q.conjugate() * field + noise3(c_.mag_noise);
            nav_.add_mag(estimator::MagMeasurement{now_us, m.cast<float>()});
            next_mag_s_ += 1.0 / c_.mag_rate_hz;
        }
        nav_.add_imu(now_us, gyro.cast<float>(), accel.cast<float>(), static_cast<float>(dt));
    }

    void run_until(double t_end, const std::function<void()>& each = {}) {
        while (time() < t_end - 1e-9) {
            step();
            if (each) each();
        }
    }

private:
    Eigen::Vector3d noise3(double sd) {
        if (sd <= 0) return Eigen::Vector3d::Zero();
        std::normal_distribution<double> n(0.0, sd);
        return Eigen::Vector3d(n(rng_), n(rng_), n(rng_));
    }

    SceneConfig c_;
    Trajectory truth_;
    std::mt19937 rng_;
    estimator::NavEstimator nav_;
    long k_ = 0;
    double next_fix_s_ = 0.0;
    double next_mag_s_ = 0.0;
};

// At rest at a fixed pose.
inline Trajectory at_rest(const Eigen::Quaterniond& q) {
    return [q](double) {
        Truth t;
        t.q = q;
        return t;
    };
}

// Euler angles (yaw, pitch, roll; ZYX as the flight stack uses them) to a quaternion.
inline Eigen::Quaterniond from_euler(double roll, double pitch, double yaw) {
    return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
}

// Hover for t_start, then a coordinated turn at speed v with lateral acceleration a_lat: the
// vehicle banks by atan(a/g) and its heading follows its velocity. The entry into the turn is
// blended over one second so the truth stays smooth.
inline Trajectory coordinated_turn(double v, double a_lat, double t_start) {
    return [=](double t) {
        Truth s;
        const double w = a_lat / v;  // turn rate
        if (t < t_start) {
            // A straight run-up to speed v along a smooth acceleration, ending where the turn starts.
            const double ramp = 8.0, ts = t_start - ramp;
            s.p = Eigen::Vector3d(-v * ramp * 0.5, 0, -10);
            if (t > ts) {
                const double x = (t - ts) / ramp;                                // 0..1
                const double acc = v / ramp * 30.0 * x * x * (1 - x) * (1 - x);  // integral: v * smoothstep
                const double vel = v * (10 * x * x * x - 15 * x * x * x * x + 6 * x * x * x * x * x);
                const double pos = v * ramp * (2.5 * std::pow(x, 4) - 3 * std::pow(x, 5) + std::pow(x, 6));
                s.p = Eigen::Vector3d(pos - v * ramp * 0.5, 0, -10);
                s.v = Eigen::Vector3d(vel, 0, 0);
                s.a = Eigen::Vector3d(acc, 0, 0);
                const double pitch = -std::atan2(acc, kG);
                s.q = from_euler(0, pitch, 0);
            }
            return s;
        }
        const double tau = t - t_start;
        const double psi = w * tau;
        const double r = v / w;
        s.p = Eigen::Vector3d(r * std::sin(psi), r * (1 - std::cos(psi)), -10);
        s.v = Eigen::Vector3d(v * std::cos(psi), v * std::sin(psi), 0);
        s.a = Eigen::Vector3d(-a_lat * std::sin(psi), a_lat * std::cos(psi), 0);
        s.q = from_euler(std::atan2(a_lat, kG), 0, psi);
        return s;
    };
}

}  // namespace navtest
