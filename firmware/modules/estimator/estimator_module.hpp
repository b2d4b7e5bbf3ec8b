#pragma once
#include <cstdint>

#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/modules/estimator/nav_estimator.hpp"
#include "firmware/modules/param_cache.hpp"
#include "firmware/msg/estimator_status.hpp"
#include "firmware/msg/sensor_imu.hpp"
#include "firmware/msg/sensor_mag.hpp"
#include "firmware/msg/sensor_position_fix.hpp"
#include "firmware/msg/vehicle_attitude.hpp"
#include "firmware/msg/vehicle_local_position.hpp"
#include "hal/clock.hpp"

namespace estimator {

// The estimator task: feeds every IMU sample, position fix and magnetometer sample to the
// navigation filter (NavEstimator) and publishes vehicle_attitude, vehicle_local_position and
// estimator_status after each IMU sample. Samples with non-finite values, or an IMU time step
// outside (0, 50 ms], are counted and skipped.
class EstimatorModule {
public:
    static constexpr uint16_t kRateHz = 250;

    struct Topics {
        const core::Topic<msg::SensorImu>& imu;
        const core::Topic<msg::SensorPositionFix>& fix;
        const core::Topic<msg::SensorMag>& mag;
        core::Topic<msg::VehicleAttitude>& attitude;
        core::Topic<msg::VehicleLocalPosition>& position;
        core::Topic<msg::EstimatorStatus>& status;
    };

    EstimatorModule(const Topics& topics, core::ParamRegistry& params, const hal::Clock& clock);
    bool init();
    void update();
    uint32_t rejected() const { return rejected_; }
    const NavEstimator& nav() const { return nav_; }

private:
    void configure();
    void read_fix();
    void read_mag();
    void publish(uint64_t now_us);

    core::Subscription<msg::SensorImu> imu_;
    core::Subscription<msg::SensorPositionFix> fix_;
    core::Subscription<msg::SensorMag> mag_;
    core::Topic<msg::VehicleAttitude>& attitude_;
    core::Topic<msg::VehicleLocalPosition>& position_;
    core::Topic<msg::EstimatorStatus>& status_;
    core::ParamRegistry& registry_;
    const hal::Clock& clock_;
    modules::ParamTable table_;
    core::ParamHandle handles_[28];
    NavEstimator nav_;
    Eigen::Vector3f mag_offset_ = Eigen::Vector3f::Zero();
    uint64_t last_imu_us_ = 0;
    uint32_t rejected_ = 0;
};

}  // namespace estimator
