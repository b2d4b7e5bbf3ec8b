#include "firmware/modules/position_control/trajectory_module.hpp"

#include "firmware/core/log.hpp"

namespace position_control {

namespace {
// The course's waypoints (local NED), a fourth slot spare.
constexpr core::ParamField<TrajectoryModule::Params> kTrajectoryParams[] = {
    core::param(&TrajectoryModule::Params::wp_count, "TRJ_WP_COUNT", 3.f, 0.f, 4.f, "", "number of waypoints used (TRJ_WP1..TRJ_WP4)"),
    core::param(&TrajectoryModule::Params::wp1_x, "TRJ_WP1_X", 35.f, -1e4f, 1e4f, "m", "waypoint 1 north"),
    core::param(&TrajectoryModule::Params::wp1_y, "TRJ_WP1_Y", 60.f, -1e4f, 1e4f, "m", "waypoint 1 east"),
    core::param(&TrajectoryModule::Params::wp1_z, "TRJ_WP1_Z", -8.f, -500.f, 0.f, "m", "waypoint 1 down"),
    core::param(&TrajectoryModule::Params::wp2_x, "TRJ_WP2_X", 0.f, -1e4f, 1e4f, "m", "waypoint 2 north"),
    core::param(&TrajectoryModule::Params::wp2_y, "TRJ_WP2_Y", 80.f, -1e4f, 1e4f, "m", "waypoint 2 east"),
    core::param(&TrajectoryModule::Params::wp2_z, "TRJ_WP2_Z", -15.f, -500.f, 0.f, "m", "waypoint 2 down"),
    core::param(&TrajectoryModule::Params::wp3_x, "TRJ_WP3_X", -35.f, -1e4f, 1e4f, "m", "waypoint 3 north"),
    core::param(&TrajectoryModule::Params::wp3_y, "TRJ_WP3_Y", 55.f, -1e4f, 1e4f, "m", "waypoint 3 east"),
    core::param(&TrajectoryModule::Params::wp3_z, "TRJ_WP3_Z", -13.f, -500.f, 0.f, "m", "waypoint 3 down"),
    core::param(&TrajectoryModule::Params::wp4_x, "TRJ_WP4_X", 0.f, -1e4f, 1e4f, "m", "waypoint 4 north"),
    core::param(&TrajectoryModule::Params::wp4_y, "TRJ_WP4_Y", 0.f, -1e4f, 1e4f, "m", "waypoint 4 east"),
    core::param(&TrajectoryModule::Params::wp4_z, "TRJ_WP4_Z", -10.f, -500.f, 0.f, "m", "waypoint 4 down"),
};
// Used from other tables (the position controller's radius: a waypoint is reached where it says).
constexpr core::ParamUse<TrajectoryModule::Params> kUses[] = {core::uses(&TrajectoryModule::Params::pos_accept_rad, "POS_ACCEPT_RAD")};
}  // namespace

TrajectoryModule::TrajectoryModule(const modules::ModuleContext& c)
    : mission_(c.topics.mission_status), position_(c.topics.vehicle_local_position),
      setpoint_(c.topics.position_setpoint), report_(c.topics.trajectory_status), registry_(c.params),
      clock_(c.clock) {}

bool TrajectoryModule::init() {
    if (!params_.add(registry_, kTrajectoryParams, p_) || !params_.use(registry_, kUses, p_)) return false;
    load_route();
    return true;
}

void TrajectoryModule::load_route() {
    route_.clear();
    const int32_t n = params_.get(p_.wp_count);
    const core::FloatParam* slots[][3] = {{&p_.wp1_x, &p_.wp1_y, &p_.wp1_z},
                                          {&p_.wp2_x, &p_.wp2_y, &p_.wp2_z},
                                          {&p_.wp3_x, &p_.wp3_y, &p_.wp3_z},
                                          {&p_.wp4_x, &p_.wp4_y, &p_.wp4_z}};
    for (int32_t k = 0; k < n; ++k) {
        route_.add(Eigen::Vector3f(params_.get(*slots[k][0]), params_.get(*slots[k][1]), params_.get(*slots[k][2])));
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
        const float radius = params_.get(p_.pos_accept_rad);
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
