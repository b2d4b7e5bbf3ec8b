#pragma once
#include <cstdint>

#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/modules/following/follower_logic.hpp"
#include "firmware/modules/param_cache.hpp"
#include "firmware/msg/distance_sensor.hpp"
#include "firmware/msg/gimbal_request.hpp"
#include "firmware/msg/mission_status.hpp"
#include "firmware/msg/phase_report.hpp"
#include "firmware/msg/position_setpoint.hpp"
#include "firmware/msg/target_position_ned_filtered.hpp"
#include "firmware/msg/vehicle_command.hpp"
#include "firmware/msg/vehicle_land_detected.hpp"
#include "firmware/msg/vehicle_local_position.hpp"
#include "firmware/msg/vehicle_status.hpp"
#include "hal/clock.hpp"

namespace following {

// The target follower task: active in the mission's TargetFollowing phase. Runs FollowerLogic on
// the filtered target, the vehicle's position and the sonar; publishes position_setpoint (with the
// target's velocity as feed-forward), gimbal_request (sweep while searching, automatic otherwise),
// Offboard/Disarm commands, and follower_status.
class TargetFollower {
public:
    static constexpr uint16_t kRateHz = 50;
    // What follower_status's progress[] carries: the commanded height above the bed, and the
    // number of descents aborted since the phase started (a float that counts exactly).
    static constexpr int kProgressHeight = 0;
    static constexpr int kProgressAborts = 1;

    struct Topics {
        const core::Topic<msg::MissionStatus>& mission;
        const core::Topic<msg::TargetPositionNedFiltered>& target;
        const core::Topic<msg::VehicleLocalPosition>& position;
        const core::Topic<msg::DistanceSensor>& sonar;
        const core::Topic<msg::VehicleLandDetected>& land_detected;
        const core::Topic<msg::VehicleStatus>& status;
        core::Topic<msg::PositionSetpoint>& setpoint;
        core::Topic<msg::GimbalRequest>& gimbal;
        core::Topic<msg::VehicleCommand, 8>& command;
        core::Topic<msg::PhaseReport>& report;
    };

    TargetFollower(const Topics& topics, core::ParamRegistry& params, const hal::Clock& clock);
    bool init();
    void update();
    const FollowerLogic& logic() const { return logic_; }

private:
    core::Subscription<msg::MissionStatus> mission_;
    core::Subscription<msg::TargetPositionNedFiltered> target_;
    core::Subscription<msg::VehicleLocalPosition> position_;
    core::Subscription<msg::DistanceSensor> sonar_;
    core::Subscription<msg::VehicleLandDetected> land_;
    core::Subscription<msg::VehicleStatus> status_;
    core::Topic<msg::PositionSetpoint>& setpoint_;
    core::Topic<msg::GimbalRequest>& gimbal_;
    core::Topic<msg::VehicleCommand, 8>& command_;
    core::Topic<msg::PhaseReport>& report_;
    core::ParamRegistry& registry_;
    const hal::Clock& clock_;
    modules::ParamTable table_;
    core::ParamHandle handles_[19];
    core::ParamHandle position_gain_;
    FollowerLogic logic_;
    uint32_t active_seq_ = 0;
    bool active_ = false;
    bool last_gimbal_auto_ = false;
    bool gimbal_sent_ = false;
};

}  // namespace following
