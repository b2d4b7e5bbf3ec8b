#pragma once
#include <cmath>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim_host/sitl/run_result.hpp"
#include "sim_host/sitl/truth_history.hpp"

namespace sitl {

// The firmware's navigation estimate as it published it (known to the SITL, not to the HIL host,
// which then leaves both flags false).
struct NavigationEstimate {
    bool attitude_valid = false;
    uint64_t attitude_time_us = 0;
    Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  // body FRD -> NED
    bool position_valid = false;
    uint64_t position_time_us = 0;
    Eigen::Vector3d position_ned = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity_ned = Eigen::Vector3d::Zero();
};

// One estimator_status: the filter's state at its fusion horizon and the covariance it claims for
// the error of each 3-dof group (attitude as the rotation vector of attitude_error_ned()).
struct HorizonEstimate {
    uint64_t time_us = 0;
    Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();
    Eigen::Vector3d velocity_ned = Eigen::Vector3d::Zero();
    Eigen::Vector3d position_ned = Eigen::Vector3d::Zero();
    Eigen::Matrix3d cov_attitude = Eigen::Matrix3d::Identity();
    Eigen::Matrix3d cov_velocity = Eigen::Matrix3d::Identity();
    Eigen::Matrix3d cov_position = Eigen::Matrix3d::Identity();
};

// This tick's errors (truth - estimate), NaN where there was nothing to judge.
struct EstimationErrors {
    double tilt_rad = NAN;
    double yaw_rad = NAN;     // signed, wrapped to [-pi, pi]
    double position_m = NAN;  // norm of the 3-D error
    double velocity_m_s = NAN;
    double nees_attitude = NAN;  // only on a tick with a new estimator_status
    double nees_velocity = NAN;
    double nees_position = NAN;
};

// Scores the navigation estimate against the truth: RMS and worst errors of what the controller
// flies on, and the filter's consistency (NEES) at its horizon, where its covariance applies.
class EstimationScore {
public:
    // horizon: the estimator_status published since the last call, or null.
    void observe(const TruthSample& now, const NavigationEstimate& estimate, const HorizonEstimate* horizon);
    // The est_* and nees_* figures; NaN (null, "n/a") for those never judged.
    void fill(RunResult& r) const;
    const EstimationErrors& last() const { return last_; }

private:
    struct Stat {
        double sq_sum = 0, max = NAN;
        uint64_t n = 0;
        void add(double v);
        double rms() const { return n ? std::sqrt(sq_sum / static_cast<double>(n)) : NAN; }
    };
    struct Mean {
        double sum = 0;
        uint64_t n = 0;
        double mean() const { return n ? sum / static_cast<double>(n) : NAN; }
    };
    // The truth at an estimate's timestamp; now when that instant is not kept (0, or ahead).
    TruthSample truth_at(uint64_t time_us, const TruthSample& now) const;

    TruthHistory history_;
    Stat tilt_, yaw_, position_, velocity_;
    Mean nees_attitude_, nees_velocity_, nees_position_;
    EstimationErrors last_;
};

}  // namespace sitl
