#include "firmware/modules/sonar_landing/sonar_landing_module.hpp"

#include "firmware/core/log.hpp"

namespace sonar_landing {

namespace {
const core::ParamDef kParams[] = {
    {"SL_AREA_N", core::ParamType::Float, 0.f, -1e4f, 1e4f, "m", "search region centre, north"},
    {"SL_AREA_E", core::ParamType::Float, 100.f, -1e4f, 1e4f, "m", "search region centre, east"},
    {"SL_AREA_SIZE", core::ParamType::Float, 3.f, 0.f, 200.f, "m", "side of the square search region"},
    {"SL_PATTERN", core::ParamType::Int32, 0.f, 0.f, 1.f, "", "search pattern: 0 lawn-mower, 1 spiral"},
    {"SL_HEIGHT", core::ParamType::Float, 3.5f, 1.5f, 4.8f, "m", "search height above the take-off level"},
    {"SL_PAD_SIZE", core::ParamType::Float, 2.f, 0.2f, 10.f, "m", "side of the platform's top"},
    {"SL_PLAT_HMAX", core::ParamType::Float, 1.3f, 0.f, 4.f, "m", "tallest platform expected (raises SL_HEIGHT)"},
    {"SL_ON_STEP", core::ParamType::Float, 0.5f, 0.05f, 3.f, "m", "distance step that means platform"},
    {"SL_OFF_STEP", core::ParamType::Float, 0.3f, 0.f, 3.f, "m", "step below which it is ground again"},
    {"SL_SPEED", core::ParamType::Float, 3.f, 0.2f, 8.f, "m/s", "search pattern speed"},
    {"SL_FINE_SPEED", core::ParamType::Float, 1.5f, 0.05f, 3.f, "m/s", "speed of the planned centring passes"},
    {"SL_CONE_RAD", core::ParamType::Float, 1.34f, 0.01f, 5.f, "m", "sonar cone radius at its maximum range"},
    {"SL_RANGE_MIN", core::ParamType::Float, 0.02f, 0.f, 2.f, "m", "sonar minimum usable range"},
    {"SL_RANGE_MAX", core::ParamType::Float, 5.f, 0.5f, 20.f, "m", "sonar maximum usable range"},
    {"SL_CRUISE_SPD", core::ParamType::Float, 8.f, 0.5f, 12.f, "m/s", "transit speed to the search region"},
    {"SL_CTR_SIGMA", core::ParamType::Float, 0.03f, 0.005f, 1.f, "m", "descend once the centre's sigma is below"},
    {"SL_EDGE_SIGMA", core::ParamType::Float, 0.03f, 0.001f, 1.f, "m", "sigma of one edge crossing"},
    {"SL_PLAT_HMIN", core::ParamType::Float, 0.8f, 0.3f, 3.f, "m", "lowest platform expected (step thresholds)"},
};
}  // namespace

SonarLandingModule::SonarLandingModule(const Topics& t, core::ParamRegistry& params, const hal::Clock& clock)
    : mission_(t.mission), sonar_(t.sonar), position_(t.position), attitude_(t.attitude), land_(t.land_detected), status_(t.status),
      setpoint_(t.setpoint), command_(t.command), report_(t.report), registry_(params), clock_(clock) {}

bool SonarLandingModule::init() { return table_.add(registry_, kParams, handles_); }

SonarLandingController::Config SonarLandingModule::read_config() const {
    SonarLandingController::Config c;
    c.area.centre = Eigen::Vector2f(table_.f(handles_[0]), table_.f(handles_[1]));
    c.area.size_m = table_.f(handles_[2]);
    c.pattern = table_.i(handles_[3]) == 1 ? PatternType::Spiral : PatternType::LawnMower;
    c.search_height_m = table_.f(handles_[4]);
    c.pad_size_m = table_.f(handles_[5]);
    c.platform_max_height_m = table_.f(handles_[6]);
    c.detector.on_step_m = table_.f(handles_[7]);
    c.detector.off_step_m = table_.f(handles_[8]);
    c.search_speed_m_s = table_.f(handles_[9]);
    c.fine_speed_m_s = table_.f(handles_[10]);
    c.sonar.cone_radius_at_max_m = table_.f(handles_[11]);
    c.sonar.min_range_m = table_.f(handles_[12]);
    c.sonar.max_range_m = table_.f(handles_[13]);
    c.cruise_speed_m_s = table_.f(handles_[14]);
    c.centre_sigma_m = table_.f(handles_[15]);
    c.edge_sigma_m = table_.f(handles_[16]);
    c.platform_min_height_m = table_.f(handles_[17]);
    // The passes are sized by how far before a goal the position controller starts to slow.
    const core::ParamHandle gain = registry_.find("POS_GAIN");
    if (gain.valid()) c.position_gain = registry_.get_float(gain);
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
                    static_cast<double>(table_.f(handles_[2])), static_cast<double>(table_.f(handles_[0])),
                    static_cast<double>(table_.f(handles_[1])), static_cast<unsigned>(controller_.pattern_size()));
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
    in.sonar_distance_m = ds.current_distance_m;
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
