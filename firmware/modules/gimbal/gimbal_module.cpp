#include "firmware/modules/gimbal/gimbal_module.hpp"

#include <cmath>

#include "firmware/modules/tracking/track_prediction.hpp"

namespace gimbal {

namespace {
constexpr core::ParamField<GimbalModule::Params> kParams[] = {
    // The gimbal tilts 30 degrees over nadir (SIM_GMB_PMIN): the pitch for the yaw the gimbal has
    // (GimbalPointer) then looks at a bed behind the yaw's plane instead of straight down while
    // the yaw slews round. With the stop at -pi/2, 100 seeds each, the final descent lost the bed
    // in a capture in 7 runs following the truck at 6 m/s and 4 in the full mission at 4.2 m/s;
    // with -2.0944, 2 and 2.
    core::param(&GimbalModule::Params::pitch_min, "GMB_PITCH_MIN", -2.0944f, -3.1416f, 0.f, "rad", "lowest gimbal pitch (-pi/2: down, below: over nadir)"),
    core::param(&GimbalModule::Params::pitch_max, "GMB_PITCH_MAX", 0.5f, 0.f, 3.1416f, "rad", "highest gimbal pitch"),
    core::param(&GimbalModule::Params::yaw_rate, "GMB_YAW_RATE", 2.f, 0.f, 20.f, "rad/s", "servo yaw slew rate the pointing plans on (0: none)"),
    core::param(&GimbalModule::Params::watch, "GMB_WATCH", 1.f, 0.f, 1.f, "", "until first commanded, point at a valid track (0: hold rest)"),
    core::param(&GimbalModule::Params::rest_pitch, "GMB_REST_PITCH", -0.5f, -1.5708f, 0.5f, "rad", "pitch held with nothing to look at (yaw 0)"),
    core::param(&GimbalModule::Params::lead, "GMB_LEAD", 0.5f, 0.f, 3.f, "s", "near nadir, yaw to the bed's bearing this far ahead (0: hold the yaw)"),
};
}  // namespace

GimbalModule::GimbalModule(const modules::ModuleContext& c)
    : request_(c.topics.gimbal_request), target_(c.topics.target_position_ned_filtered),
      attitude_(c.topics.vehicle_attitude), position_(c.topics.vehicle_local_position),
      out_(c.topics.gimbal_command), registry_(c.params), clock_(c.clock) {}

bool GimbalModule::init() { return params_.add(registry_, kParams, p_); }

void GimbalModule::set_command(float pitch_rad, float yaw_rad) {
    if (!std::isfinite(pitch_rad) || !std::isfinite(yaw_rad)) return;
    commanded_ = true;
    automatic_ = false;
    pitch_ = pitch_rad;
    yaw_ = yaw_rad;
}

void GimbalModule::set_automatic() {
    commanded_ = true;
    automatic_ = true;
}

void GimbalModule::update() {
    msg::GimbalRequest req;
    if (request_.update(req)) {
        if (req.automatic) set_automatic();
        else set_command(req.pitch_rad, req.yaw_rad);
    }
    const uint64_t now = clock_.now_us();
    const float dt = last_update_us_ != 0 && now > last_update_us_ ? static_cast<float>(now - last_update_us_) * 1e-6f
                                                                   : 1.f / static_cast<float>(kRateHz);
    last_update_us_ = now;
    bool pointing = false;
    if ((automatic_ || watching()) && target_.published() && attitude_.published() && position_.published()) {
        const msg::TargetPositionNedFiltered& t = target_.peek();
        // Commanded, the pointer follows even a coasting track (the follower decides when it is
        // lost); watching, only one corrected lately, else the camera would stare after a
        // prediction that has long left the truck instead of looking ahead where it may reappear.
        if (automatic_ ? t.initialised : t.valid) {
            pointing = true;
            point_at(t, now, dt);
        }
    }
    if (watching() && !pointing) {
        pitch_ = params_.get(p_.rest_pitch);
        yaw_ = 0.f;
    }
    pointing_ = pointing;
    msg::GimbalCommand out;
    out.timestamp_us = now;
    out.pitch_rad = std::fmax(params_.get(p_.pitch_min), std::fmin(params_.get(p_.pitch_max), pitch_));
    out.yaw_rad = yaw_;
    out.automatic = automatic_ || watching();
    out_.publish(out);
}

bool GimbalModule::watching() const { return !commanded_ && params_.get(p_.watch) != 0; }

void GimbalModule::point_at(const msg::TargetPositionNedFiltered& t, uint64_t now, float dt) {
    const msg::VehicleAttitude& a = attitude_.peek();
    const msg::VehicleLocalPosition& p = position_.peek();
    if (!pointing_) pointer_.reset(pitch_, yaw_);
    GimbalPointer::Config c;
    c.yaw_rate_rad_s = params_.get(p_.yaw_rate);
    pointer_.configure(c);
    // Where the bed is now, not at the instant the track's state is for.
    tracking::TrackState track;
    track.position = Eigen::Vector3f(t.position_m[0], t.position_m[1], t.position_m[2]);
    track.velocity = Eigen::Vector3f(t.velocity_m_s[0], t.velocity_m_s[1], t.velocity_m_s[2]);
    track.turn_rate = t.turn_rate_rad_s;
    const float age_s =
        t.timestamp_us != 0 ? static_cast<float>(static_cast<int64_t>(now - t.timestamp_us)) * 1e-6f : 0.f;
    const Eigen::Vector3f bed = tracking::predict_track(track, age_s).position;
    const Eigen::Vector3f vehicle(p.position_m[0], p.position_m[1], p.position_m[2]);
    const Eigen::Vector3f dir = bed - vehicle;
    const Eigen::Quaternionf q(a.q[0], a.q[1], a.q[2], a.q[3]);
    // Where the bed will be seen from a little later, the vehicle carried on at its velocity: near
    // nadir the yaw turns there before the bed gets there (arriving, it passes under and out the
    // other side; descending, a small offset becomes a large angle).
    Eigen::Vector3f lead = Eigen::Vector3f::Constant(NAN);
    const float lead_s = params_.get(p_.lead);
    if (lead_s > 0.f) {
        const Eigen::Vector3f v(p.velocity_m_s[0], p.velocity_m_s[1], p.velocity_m_s[2]);
        lead = tracking::predict_track(track, age_s + lead_s).position - (vehicle + v * lead_s);
    }
    const GimbalAngles g = pointer_.update(dir, q, dt, lead);
    if (std::isfinite(g.pitch_rad) && std::isfinite(g.yaw_rad)) {
        pitch_ = g.pitch_rad;
        yaw_ = g.yaw_rad;
    }
}

}  // namespace gimbal
