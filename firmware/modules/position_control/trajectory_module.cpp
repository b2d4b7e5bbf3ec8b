#include "firmware/modules/position_control/trajectory_module.hpp"

#include "firmware/core/log.hpp"

namespace position_control {

namespace {
// The course's waypoints (local NED), a fourth slot spare.
const core::ParamDef kParams[] = {
    {"TRJ_WP_COUNT", core::ParamType::Int32, 3.f, 0.f, 4.f, "", "number of waypoints used (TRJ_WP1..TRJ_WP4)"},
    {"TRJ_WP1_X", core::ParamType::Float, 35.f, -1e4f, 1e4f, "m", "waypoint 1 north"},
    {"TRJ_WP1_Y", core::ParamType::Float, 60.f, -1e4f, 1e4f, "m", "waypoint 1 east"},
    {"TRJ_WP1_Z", core::ParamType::Float, -8.f, -500.f, 0.f, "m", "waypoint 1 down"},
    {"TRJ_WP2_X", core::ParamType::Float, 0.f, -1e4f, 1e4f, "m", "waypoint 2 north"},
    {"TRJ_WP2_Y", core::ParamType::Float, 80.f, -1e4f, 1e4f, "m", "waypoint 2 east"},
    {"TRJ_WP2_Z", core::ParamType::Float, -15.f, -500.f, 0.f, "m", "waypoint 2 down"},
    {"TRJ_WP3_X", core::ParamType::Float, -35.f, -1e4f, 1e4f, "m", "waypoint 3 north"},
    {"TRJ_WP3_Y", core::ParamType::Float, 55.f, -1e4f, 1e4f, "m", "waypoint 3 east"},
    {"TRJ_WP3_Z", core::ParamType::Float, -13.f, -500.f, 0.f, "m", "waypoint 3 down"},
    {"TRJ_WP4_X", core::ParamType::Float, 0.f, -1e4f, 1e4f, "m", "waypoint 4 north"},
    {"TRJ_WP4_Y", core::ParamType::Float, 0.f, -1e4f, 1e4f, "m", "waypoint 4 east"},
    {"TRJ_WP4_Z", core::ParamType::Float, -10.f, -500.f, 0.f, "m", "waypoint 4 down"},
};
}  // namespace

TrajectoryModule::TrajectoryModule(const core::Topic<msg::MissionStatus>& mission,
                                   const core::Topic<msg::VehicleLocalPosition>& position,
                                   core::Topic<msg::PositionSetpoint>& setpoint, core::Topic<msg::PhaseReport>& report,
                                   core::ParamRegistry& params, const hal::Clock& clock)
    : mission_(mission), position_(position), setpoint_(setpoint), report_(report), registry_(params), clock_(clock) {}

bool TrajectoryModule::init() {
    if (!table_.add(registry_, kParams, handles_)) return false;
    accept_radius_ = registry_.find("POS_ACCEPT_RAD");  // the position controller's radius
    load_route();
    return true;
}

void TrajectoryModule::load_route() {
    route_.clear();
    const int32_t n = table_.i(handles_[0]);
    for (int32_t k = 0; k < n; ++k) {
        route_.add(Eigen::Vector3f(table_.f(handles_[1 + 3 * k]), table_.f(handles_[2 + 3 * k]),
                                   table_.f(handles_[3 + 3 * k])));
    }
}

void TrajectoryModule::update() {
    const msg::MissionStatus& ms = mission_.peek();
    const bool mine = mission_.published() && ms.phase == msg::MissionPhase::Waypoints;
    if (mine && (!active_ || ms.phase_seq != active_seq_)) {
        load_route();  // waypoints as the parameters say at the start of the phase
        active_ = true;
        active_seq_ = ms.phase_seq;
        DC_LOG_INFO("trajectory", "%u waypoints", static_cast<unsigned>(route_.count()));
    }
    if (!mine) {
        active_ = false;
        return;
    }
    const uint64_t now = clock_.now_us();
    const msg::VehicleLocalPosition& lp = position_.peek();
    if (position_.published() && lp.valid) {
        const Eigen::Vector3f here(lp.position_m[0], lp.position_m[1], lp.position_m[2]);
        const float radius = accept_radius_.valid() ? registry_.get_float(accept_radius_) : 2.f;
        if (route_.update(here, radius)) {
            DC_LOG_INFO("trajectory", "waypoint %u reached", static_cast<unsigned>(route_.current_index()));
        }
    }
    msg::PositionSetpoint sp;
    sp.timestamp_us = now;
    const Eigen::Vector3f& wp = route_.current();
    for (int i = 0; i < 3; ++i) sp.position_m[i] = wp(i);
    setpoint_.publish(sp);

    msg::PhaseReport r;
    r.timestamp_us = now;
    r.phase = msg::MissionPhase::Waypoints;
    r.phase_seq = active_seq_;
    r.state = static_cast<uint8_t>(route_.current_index());
    r.state_name = route_.finished() ? "finished" : "flying";
    r.progress[0] = static_cast<float>(route_.current_index());
    r.progress[1] = static_cast<float>(route_.count());
    r.done = route_.finished();
    report_.publish(r);
}

}  // namespace position_control
