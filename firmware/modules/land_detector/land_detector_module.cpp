#include "firmware/modules/land_detector/land_detector_module.hpp"

namespace land_detector {

namespace {
constexpr core::ParamField<LandDetectorModule::Params> kParams[] = {
    core::param(&LandDetectorModule::Params::low_thr, "LND_LOW_THR", 0.3f, 0.f, 1.f, "", "collective thrust below which landing is possible"),
    core::param(&LandDetectorModule::Params::vz_max, "LND_VZ_MAX", 0.25f, 0.01f, 5.f, "m/s", "largest vertical speed when landed"),
    core::param(&LandDetectorModule::Params::az_max, "LND_AZ_MAX", 1.0f, 0.01f, 20.f, "m/s^2", "largest vertical acceleration when landed"),
    core::param(&LandDetectorModule::Params::trig_time, "LND_TRIG_TIME", 1.0f, 0.05f, 10.f, "s", "time the conditions must hold"),
    // On the ground the sonar reads its own height above the skids (0.07-0.12 m here, tilted or
    // not); in the air it cannot read that little for a trigger time without touching.
    core::param(&LandDetectorModule::Params::gnd_range, "LND_GND_RNG", 0.25f, 0.f, 2.f, "m", "in Descend: sonar at most this is on the ground (0 off)"),
};
}  // namespace

LandDetectorModule::LandDetectorModule(const modules::ModuleContext& c)
    : status_(c.topics.vehicle_status), controls_(c.topics.actuator_controls),
      position_(c.topics.vehicle_local_position), sonar_(c.topics.distance_sensor), out_(c.topics.vehicle_land_detected), registry_(c.params),
      clock_(c.clock) {}

bool LandDetectorModule::init() { return params_.add(registry_, kParams, p_); }

void LandDetectorModule::update() {
    if (params_.changed()) {
        LandLogic::Config c;
        c.low_thrust = params_.get(p_.low_thr);
        c.max_vertical_speed = params_.get(p_.vz_max);
        c.max_vertical_accel = params_.get(p_.az_max);
        c.trigger_time_s = params_.get(p_.trig_time);
        c.maybe_time_s = 0.3f * c.trigger_time_s;
        logic_.configure(c);
        ground_range_m_ = params_.get(p_.gnd_range);
    }
    LandLogic::Inputs in;
    in.now_us = clock_.now_us();
    in.armed = status_.published() && status_.peek().armed;
    in.thrust = controls_.published() ? controls_.peek().thrust : 0.f;
    if (position_.published()) {
        in.vertical_speed = position_.peek().velocity_m_s[2];
        in.vertical_accel = position_.peek().acceleration_m_s2[2];
    }
    msg::DistanceSensor range;
    if (sonar_.update(range)) echo_.take(range);
    // Below its minimum range the sonar reads nothing, so its last reading stands for half a second.
    const bool descending_blind = status_.published() && status_.peek().mode == msg::VehicleStatus::Mode::Descend;
    in.ground_seen = descending_blind && ground_range_m_ > 0.f && echo_.within(ground_range_m_, in.now_us, 500000u);
    logic_.update(in);
    msg::VehicleLandDetected out;
    out.timestamp_us = in.now_us;
    out.landed = logic_.landed();
    out.maybe_landed = logic_.maybe_landed();
    out_.publish(out);
}

}  // namespace land_detector
