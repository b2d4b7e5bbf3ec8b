#include "firmware/modules/sonar_landing/sonar_landing_module.hpp"

#include "firmware/core/log.hpp"

namespace sonar_landing {

namespace {
constexpr core::ParamField<SonarLandingModule::Params> kParams[] = {
    core::param(&SonarLandingModule::Params::area_n, "SL_AREA_N", 0.f, -1e4f, 1e4f, "m", "search region centre, north"),
    core::param(&SonarLandingModule::Params::area_e, "SL_AREA_E", 100.f, -1e4f, 1e4f, "m", "search region centre, east"),
    core::param(&SonarLandingModule::Params::area_size, "SL_AREA_SIZE", 3.f, 0.f, 200.f, "m", "side of the square search region"),
    core::param(&SonarLandingModule::Params::pattern, "SL_PATTERN", 0.f, 0.f, 1.f, "", "search pattern: 0 lawn-mower, 1 spiral"),
    core::param(&SonarLandingModule::Params::height, "SL_HEIGHT", 3.5f, 1.5f, 4.8f, "m", "search height above the take-off level"),
    core::param(&SonarLandingModule::Params::pad_size, "SL_PAD_SIZE", 2.f, 0.2f, 10.f, "m", "side of the platform's top"),
    core::param(&SonarLandingModule::Params::plat_hmax, "SL_PLAT_HMAX", 1.3f, 0.f, 4.f, "m", "tallest platform expected (raises SL_HEIGHT)"),
    core::param(&SonarLandingModule::Params::on_step, "SL_ON_STEP", 0.5f, 0.05f, 3.f, "m", "distance step that means platform"),
    core::param(&SonarLandingModule::Params::off_step, "SL_OFF_STEP", 0.3f, 0.f, 3.f, "m", "step below which it is ground again"),
    core::param(&SonarLandingModule::Params::speed, "SL_SPEED", 3.f, 0.2f, 8.f, "m/s", "search pattern speed"),
    core::param(&SonarLandingModule::Params::fine_speed, "SL_FINE_SPEED", 1.5f, 0.05f, 3.f, "m/s", "speed of the planned centring passes"),
    core::param(&SonarLandingModule::Params::cone_rad, "SL_CONE_RAD", 1.34f, 0.01f, 5.f, "m", "sonar cone radius at its maximum range"),
    core::param(&SonarLandingModule::Params::cruise_spd, "SL_CRUISE_SPD", 8.f, 0.5f, 12.f, "m/s", "transit speed to the search region"),
    core::param(&SonarLandingModule::Params::ctr_sigma, "SL_CTR_SIGMA", 0.03f, 0.005f, 1.f, "m", "descend once the centre's sigma is below"),
    core::param(&SonarLandingModule::Params::edge_sigma, "SL_EDGE_SIGMA", 0.03f, 0.001f, 1.f, "m", "sigma of one edge crossing"),
    core::param(&SonarLandingModule::Params::plat_hmin, "SL_PLAT_HMIN", 0.8f, 0.05f, 3.f, "m", "lowest platform expected (step thresholds)"),
};
// Used from other tables (the position controller's gain: the passes are planned with it).
constexpr core::ParamUse<SonarLandingModule::Params> kUses[] = {core::uses(&SonarLandingModule::Params::pos_gain, "POS_GAIN")};
}  // namespace

SonarLandingModule::SonarLandingModule(const modules::ModuleContext& c)
    : mission_(c.topics.mission_status), sonar_(c.topics.distance_sensor),
      position_(c.topics.vehicle_local_position), attitude_(c.topics.vehicle_attitude),
      land_(c.topics.vehicle_land_detected), status_(c.topics.vehicle_status), setpoint_(c.topics.position_setpoint),
      command_(c.topics.vehicle_command), report_(c.topics.sonar_landing_status), registry_(c.params),
      clock_(c.clock) {}

bool SonarLandingModule::init() { return params_.add(registry_, kParams, p_) && params_.use(registry_, kUses, p_); }

SonarLandingController::Config SonarLandingModule::read_config() const {
    SonarLandingController::Config c;
    c.area.centre = Eigen::Vector2f(params_.get(p_.area_n), params_.get(p_.area_e));
    c.area.size_m = params_.get(p_.area_size);
    c.pattern = params_.get(p_.pattern) == 1 ? PatternType::Spiral : PatternType::LawnMower;
    c.search_height_m = params_.get(p_.height);
    c.pad_size_m = params_.get(p_.pad_size);
    c.platform_max_height_m = params_.get(p_.plat_hmax);
    c.detector.on_step_m = params_.get(p_.on_step);
    c.detector.off_step_m = params_.get(p_.off_step);
    c.search_speed_m_s = params_.get(p_.speed);
    c.fine_speed_m_s = params_.get(p_.fine_speed);
    c.sonar.cone_radius_at_max_m = params_.get(p_.cone_rad);
    // The usable range is the sensor's own (its driver's CAN_SONAR_MIN_M / _MAX_M), carried by
    // every sample: one setting, not a copy here to keep in step.
    const msg::DistanceSensor& ds = sonar_.peek();
    if (sonar_.published() && ds.min_range_m < ds.max_range_m) {
        c.sonar.min_range_m = ds.min_range_m;
        c.sonar.max_range_m = ds.max_range_m;
    }
    c.cruise_speed_m_s = params_.get(p_.cruise_spd);
    c.centre_sigma_m = params_.get(p_.ctr_sigma);
    c.edge_sigma_m = params_.get(p_.edge_sigma);
    c.platform_min_height_m = params_.get(p_.plat_hmin);
    // The passes are sized by how far before a goal the position controller starts to slow.
    c.position_gain = params_.get(p_.pos_gain);
    return c;
}

void SonarLandingModule::send(msg::VehicleCommand::Command c, uint64_t now) {
    msg::VehicleCommand cmd;
    cmd.timestamp_us = now;
    cmd.command = c;
    command_.publish(cmd);
}

void SonarLandingModule::update() {
    const msg::MissionStatus& ms = mission_.peek();
    const bool mine = mission_.published() && ms.phase == msg::MissionPhase::SonarLanding;
    const uint64_t now = clock_.now_us();
    const msg::VehicleLocalPosition& lp = position_.peek();
    const Eigen::Vector3f here(lp.position_m[0], lp.position_m[1], lp.position_m[2]);
    if (!mine) {
        active_ = false;
        return;
    }
    if (!active_ || ms.phase_seq != active_seq_) {
        controller_.configure(read_config());
        controller_.start(here);
        active_ = true;
        active_seq_ = ms.phase_seq;
        DC_LOG_INFO("sonar_landing", "search %.0f m square around (%.1f, %.1f), %u pattern points",
                    static_cast<double>(params_.get(p_.area_size)), static_cast<double>(params_.get(p_.area_n)),
                    static_cast<double>(params_.get(p_.area_e)), static_cast<unsigned>(controller_.pattern_size()));
    }
    SonarLandingController::Inputs in;
    in.now_us = now;
    in.position = here;
    in.velocity = Eigen::Vector3f(lp.velocity_m_s[0], lp.velocity_m_s[1], lp.velocity_m_s[2]);
    if (attitude_.published()) {
        // The body's z axis in NED: the third column of R(q), body FRD to NED.
        const float* q = attitude_.peek().q;  // w, x, y, z
        in.body_down = Eigen::Vector3f(2.f * (q[1] * q[3] + q[0] * q[2]), 2.f * (q[2] * q[3] - q[0] * q[1]),
                                       1.f - 2.f * (q[1] * q[1] + q[2] * q[2]));
    }
    msg::DistanceSensor ds;
    in.sonar_updated = sonar_.update(ds);
    in.sonar_age_s = ds.timestamp_us <= now ? static_cast<float>(now - ds.timestamp_us) * 1e-6f : 0.f;
    in.sonar_distance_m = ds.distance_m;
    in.sonar_valid = ds.valid;
    in.landed = land_.published() && land_.peek().landed;
    in.armed = status_.published() && status_.peek().armed;
    const SonarLandingController::State before = controller_.state();
    const SonarLandingController::Outputs out = controller_.update(in);
    if (controller_.state() != before) {
        DC_LOG_INFO("sonar_landing", "%s -> %s", SonarLandingController::state_name(before),
                    SonarLandingController::state_name(controller_.state()));
    }

    using C = msg::VehicleCommand::Command;
    const msg::VehicleStatus::Mode mode = status_.peek().mode;
    if (out.request_disarm) {
        if (in.armed) send(C::Disarm, now);
    } else if (out.request_land) {
        if (mode != msg::VehicleStatus::Mode::Land && in.armed) send(C::Land, now);
    } else if (controller_.state() != SonarLandingController::State::Done &&
               controller_.state() != SonarLandingController::State::Failed) {
        if (mode != msg::VehicleStatus::Mode::Offboard && in.armed) send(C::Offboard, now);
        msg::PositionSetpoint sp;
        sp.timestamp_us = now;
        for (int i = 0; i < 3; ++i) sp.position_m[i] = out.setpoint(i);
        sp.max_speed_m_s = out.speed_limit_m_s;
        setpoint_.publish(sp);
    }

    msg::PhaseReport r;
    r.timestamp_us = now;
    r.phase = msg::MissionPhase::SonarLanding;
    r.phase_seq = active_seq_;
    r.state = static_cast<uint8_t>(controller_.state());
    r.state_name = SonarLandingController::state_name(controller_.state());
    r.progress[kProgressNorth] = controller_.centre_estimate().x();
    r.progress[kProgressEast] = controller_.centre_estimate().y();
    r.progress[kProgressSigma] = controller_.centre_sigma();
    r.done = controller_.state() == SonarLandingController::State::Done;
    r.failed = controller_.state() == SonarLandingController::State::Failed;
    report_.publish(r);
}

}  // namespace sonar_landing
