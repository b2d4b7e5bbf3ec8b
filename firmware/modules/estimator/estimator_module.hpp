#pragma once
#include <Eigen/Core>

#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/modules/estimator/attitude_filter.hpp"
#include "firmware/modules/estimator/position_filter.hpp"
#include "firmware/msg/sensor_imu.hpp"
#include "firmware/msg/sensor_position_fix.hpp"
#include "firmware/msg/vehicle_attitude.hpp"
#include "firmware/msg/vehicle_local_position.hpp"

namespace estimator {

// The estimator task: every new IMU sample advances the attitude and the position filter and
// publishes vehicle_attitude; every position fix corrects position/velocity and the heading;
// vehicle_local_position goes out at IMU rate once the first fix has been fused.
class EstimatorModule {
public:
    EstimatorModule(core::ParamRegistry& params, const core::Topic<msg::SensorImu>& imu,
                    const core::Topic<msg::SensorPositionFix>& fix, core::Topic<msg::VehicleAttitude>& attitude,
                    core::Topic<msg::VehicleLocalPosition>& local_position);
    bool params_ok() const { return params_ok_; }

    void update();

    const AttitudeFilter& attitude_filter() const { return attitude_; }
    const PositionFilter& position_filter() const { return position_; }

private:
    void read_params();
    void on_imu(const msg::SensorImu& s);
    void on_fix(const msg::SensorPositionFix& f);

    core::ParamRegistry& params_;
    bool params_ok_ = false;
    uint32_t params_generation_ = 0;
    core::Subscription<msg::SensorImu> imu_sub_;
    core::Subscription<msg::SensorPositionFix> fix_sub_;
    core::Topic<msg::VehicleAttitude>& attitude_out_;
    core::Topic<msg::VehicleLocalPosition>& position_out_;

    AttitudeFilter attitude_;
    PositionFilter position_;
    bool aligned_ = false;
    uint64_t last_imu_us_ = 0;
    // Heading aiding: NED specific force predicted by the attitude, and the fix's own
    // acceleration, both averaged over the fix interval and low-passed alike so their timing matches.
    Eigen::Vector3f predicted_force_sum_ = Eigen::Vector3f::Zero();
    float predicted_time_sum_ = 0.f;
    Eigen::Vector3f predicted_force_lp_ = Eigen::Vector3f::Zero();
    Eigen::Vector3f measured_force_lp_ = Eigen::Vector3f::Zero();
    Eigen::Vector3f last_fix_velocity_ = Eigen::Vector3f::Zero();
    uint64_t last_fix_us_ = 0;
    bool have_fix_ = false;
    float aiding_tau_s_ = 0.5f;
    bool aided_ = false;  // a fix arrived recently: its acceleration is the attitude reference
};

extern const core::ParamDef kEstimatorParams[];
extern const size_t kEstimatorParamCount;

}  // namespace estimator
