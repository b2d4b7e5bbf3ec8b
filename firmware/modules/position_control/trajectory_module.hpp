#pragma once
#include <cstdint>

#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/core/param_set.hpp"
#include "firmware/modules/position_control/waypoint_list.hpp"
#include "firmware/msg/mission_status.hpp"
#include "firmware/msg/phase_report.hpp"
#include "firmware/msg/position_setpoint.hpp"
#include "firmware/msg/vehicle_local_position.hpp"
#include "hal/clock.hpp"
#include "firmware/modules/module_context.hpp"

namespace position_control {

// The course's trajectory controller: while the mission is in its Waypoints phase, publishes the
// current waypoint (TRJ_WP1_X..TRJ_WP4_Z parameters, TRJ_WP_COUNT of them) as position_setpoint and moves on when
// the vehicle is within POS_ACCEPT_RAD of it; reports done after the last one.
class TrajectoryModule {
public:
    // Every parameter of the module, named as the table in the .cpp names it.
    struct Params {
        core::IntParam wp_count;          // TRJ_WP_COUNT
        core::FloatParam wp1_x;           // TRJ_WP1_X
        core::FloatParam wp1_y;           // TRJ_WP1_Y
        core::FloatParam wp1_z;           // TRJ_WP1_Z
        core::FloatParam wp2_x;           // TRJ_WP2_X
        core::FloatParam wp2_y;           // TRJ_WP2_Y
        core::FloatParam wp2_z;           // TRJ_WP2_Z
        core::FloatParam wp3_x;           // TRJ_WP3_X
        core::FloatParam wp3_y;           // TRJ_WP3_Y
        core::FloatParam wp3_z;           // TRJ_WP3_Z
        core::FloatParam wp4_x;           // TRJ_WP4_X
        core::FloatParam wp4_y;           // TRJ_WP4_Y
        core::FloatParam wp4_z;           // TRJ_WP4_Z
        core::FloatParam pos_accept_rad;  // POS_ACCEPT_RAD, another module's (kUses)
    };

    static constexpr uint16_t kRateHz = 20;

    explicit TrajectoryModule(const modules::ModuleContext& context);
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
    core::ParamBinding params_;
    Params p_;
    WaypointList route_;
    uint32_t active_seq_ = 0;
    bool active_ = false;
};

}  // namespace position_control
