#pragma once
#include <cstdint>

#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/modules/param_cache.hpp"
#include "firmware/modules/sonar_landing/sonar_landing_controller.hpp"
#include "firmware/msg/distance_sensor.hpp"
#include "firmware/msg/mission_status.hpp"
#include "firmware/msg/phase_report.hpp"
#include "firmware/msg/position_setpoint.hpp"
#include "firmware/msg/vehicle_attitude.hpp"
#include "firmware/msg/vehicle_command.hpp"
#include "firmware/msg/vehicle_land_detected.hpp"
#include "firmware/msg/vehicle_local_position.hpp"
#include "firmware/msg/vehicle_status.hpp"
#include "hal/clock.hpp"

namespace sonar_landing {

// The sonar landing task: active while the mission is in its SonarLanding phase. Feeds the
// SonarLandingController with distance_sensor and the vehicle's position, publishes its setpoints
// (position_setpoint, with the vehicle in Offboard), asks the control module to Land over the
// centre, to disarm once landed, and reports on sonar_landing_status.
class SonarLandingModule {
public:
    static constexpr uint16_t kRateHz = 20;
    // sonar_landing_status.progress: the centre's estimate (NED) and its standard deviation (m,
    // the larger axis); at the descend state, what the descent was decided on.
    static constexpr int kProgressNorth = 0;
    static constexpr int kProgressEast = 1;
    static constexpr int kProgressSigma = 2;

    struct Topics {
        const core::Topic<msg::MissionStatus>& mission;
        const core::Topic<msg::DistanceSensor>& sonar;
        const core::Topic<msg::VehicleLocalPosition>& position;
        const core::Topic<msg::VehicleAttitude>& attitude;
        const core::Topic<msg::VehicleLandDetected>& land_detected;
        const core::Topic<msg::VehicleStatus>& status;
        core::Topic<msg::PositionSetpoint>& setpoint;
        core::Topic<msg::VehicleCommand, 8>& command;
        core::Topic<msg::PhaseReport>& report;
    };

    SonarLandingModule(const Topics& topics, core::ParamRegistry& params, const hal::Clock& clock);
    bool init();
    void update();
    const SonarLandingController& controller() const { return controller_; }

private:
    SonarLandingController::Config read_config() const;
    void send(msg::VehicleCommand::Command c, uint64_t now);

    core::Subscription<msg::MissionStatus> mission_;
    core::Subscription<msg::DistanceSensor> sonar_;
    core::Subscription<msg::VehicleLocalPosition> position_;
    core::Subscription<msg::VehicleAttitude> attitude_;
    core::Subscription<msg::VehicleLandDetected> land_;
    core::Subscription<msg::VehicleStatus> status_;
    core::Topic<msg::PositionSetpoint>& setpoint_;
    core::Topic<msg::VehicleCommand, 8>& command_;
    core::Topic<msg::PhaseReport>& report_;
    core::ParamRegistry& registry_;
    const hal::Clock& clock_;
    modules::ParamTable table_;
    core::ParamHandle handles_[18];
    SonarLandingController controller_;
    uint32_t active_seq_ = 0;
    bool active_ = false;
};

}  // namespace sonar_landing
