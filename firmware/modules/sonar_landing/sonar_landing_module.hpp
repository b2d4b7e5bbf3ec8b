#pragma once
#include <cstdint>

#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/core/param_set.hpp"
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
#include "firmware/modules/module_context.hpp"

namespace sonar_landing {

// The sonar landing task: active while the mission is in its SonarLanding phase. Feeds the
// SonarLandingController with distance_sensor and the vehicle's position, publishes its setpoints
// (position_setpoint, with the vehicle in Offboard), asks the control module to Land over the
// centre, to disarm once landed, and reports on sonar_landing_status.
class SonarLandingModule {
public:
    // Every parameter of the module, named as the table in the .cpp names it.
    struct Params {
        core::FloatParam area_n;      // SL_AREA_N
        core::FloatParam area_e;      // SL_AREA_E
        core::FloatParam area_size;   // SL_AREA_SIZE
        core::IntParam pattern;       // SL_PATTERN
        core::FloatParam height;      // SL_HEIGHT
        core::FloatParam pad_size;    // SL_PAD_SIZE
        core::FloatParam plat_hmax;   // SL_PLAT_HMAX
        core::FloatParam on_step;     // SL_ON_STEP
        core::FloatParam off_step;    // SL_OFF_STEP
        core::FloatParam speed;       // SL_SPEED
        core::FloatParam fine_speed;  // SL_FINE_SPEED
        core::FloatParam cone_rad;    // SL_CONE_RAD
        core::FloatParam cruise_spd;  // SL_CRUISE_SPD
        core::FloatParam ctr_sigma;   // SL_CTR_SIGMA
        core::FloatParam edge_sigma;  // SL_EDGE_SIGMA
        core::FloatParam plat_hmin;   // SL_PLAT_HMIN
        core::FloatParam pos_gain;    // POS_GAIN, another module's (kUses)
    };

    static constexpr uint16_t kRateHz = 20;
    // sonar_landing_status.progress: the centre's estimate (NED) and its standard deviation (m,
    // the larger axis); at the descend state, what the descent was decided on.
    static constexpr int kProgressNorth = 0;
    static constexpr int kProgressEast = 1;
    static constexpr int kProgressSigma = 2;

    explicit SonarLandingModule(const modules::ModuleContext& context);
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
    core::ParamBinding params_;
    Params p_;
    SonarLandingController controller_;
    uint32_t active_seq_ = 0;
    bool active_ = false;
};

}  // namespace sonar_landing
