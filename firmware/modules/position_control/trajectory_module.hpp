#pragma once
#include <cstdint>

#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/modules/param_cache.hpp"
#include "firmware/modules/position_control/waypoint_list.hpp"
#include "firmware/msg/mission_status.hpp"
#include "firmware/msg/phase_report.hpp"
#include "firmware/msg/position_setpoint.hpp"
#include "firmware/msg/vehicle_local_position.hpp"
#include "hal/clock.hpp"

namespace position_control {

// The course's trajectory controller: while the mission is in its Waypoints phase, publishes the
// current waypoint (TRJ_WP1_X..TRJ_WP4_Z parameters, TRJ_WP_COUNT of them) as position_setpoint and moves on when
// the vehicle is within POS_ACCEPT_RAD of it; reports done after the last one.
class TrajectoryModule {
public:
    static constexpr uint16_t kRateHz = 20;

    TrajectoryModule(const core::Topic<msg::MissionStatus>& mission, const core::Topic<msg::VehicleLocalPosition>& position,
                     core::Topic<msg::PositionSetpoint>& setpoint, core::Topic<msg::PhaseReport>& report,
                     core::ParamRegistry& params, const hal::Clock& clock);
    bool init();
    void update();
    const WaypointList& route() const { return route_; }

private:
    void load_route();

    core::Subscription<msg::MissionStatus> mission_;
    core::Subscription<msg::VehicleLocalPosition> position_;
    core::Topic<msg::PositionSetpoint>& setpoint_;
    core::Topic<msg::PhaseReport>& report_;
    core::ParamRegistry& registry_;
    const hal::Clock& clock_;
    modules::ParamTable table_;
    core::ParamHandle handles_[13];
    core::ParamHandle accept_radius_;
    WaypointList route_;
    uint32_t active_seq_ = 0;
    bool active_ = false;
};

}  // namespace position_control
