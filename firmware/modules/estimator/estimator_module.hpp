#pragma once
#include <cstdint>

#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/modules/estimator/attitude_filter.hpp"
#include "firmware/modules/estimator/position_filter.hpp"
#include "firmware/modules/param_cache.hpp"
#include "firmware/msg/sensor_imu.hpp"
#include "firmware/msg/sensor_position_fix.hpp"
#include "firmware/msg/vehicle_attitude.hpp"
#include "firmware/msg/vehicle_local_position.hpp"
#include "hal/clock.hpp"

namespace estimator {

// The estimator task: every IMU sample advances the attitude filter and predicts position and
// velocity; every valid position fix corrects them. Publishes vehicle_attitude and
// vehicle_local_position after each IMU sample. Samples with non-finite values, or a time step
// outside (0, 50 ms], are counted and skipped.
class EstimatorModule {
public:
    static constexpr uint16_t kRateHz = 250;

    EstimatorModule(const core::Topic<msg::SensorImu>& imu, const core::Topic<msg::SensorPositionFix>& fix,
                    core::Topic<msg::VehicleAttitude>& attitude, core::Topic<msg::VehicleLocalPosition>& position,
                    core::ParamRegistry& params, const hal::Clock& clock);
    bool init();
    void update();
    uint32_t rejected() const { return rejected_; }
    const AttitudeFilter& attitude_filter() const { return attitude_filter_; }
    const PositionFilter& position_filter() const { return position_filter_; }

private:
    core::Subscription<msg::SensorImu> imu_;
    core::Subscription<msg::SensorPositionFix> fix_;
    core::Topic<msg::VehicleAttitude>& attitude_;
    core::Topic<msg::VehicleLocalPosition>& position_;
    core::ParamRegistry& registry_;
    const hal::Clock& clock_;
    modules::ParamTable table_;
    core::ParamHandle handles_[6];
    AttitudeFilter attitude_filter_;
    PositionFilter position_filter_;
    uint64_t last_imu_us_ = 0;
    uint64_t last_fix_us_ = 0;
    Eigen::Vector3f last_fix_v_ = Eigen::Vector3f::Zero();
    Eigen::Vector3f fix_accel_ = Eigen::Vector3f::Zero();  // NED, from the fix velocity
    uint32_t rejected_ = 0;
    bool have_fix_ = false;
};

}  // namespace estimator
