#include "firmware/modules/gimbal/gimbal_controller.hpp"

#include <cmath>

#include "firmware/modules/gimbal/pointing.hpp"

namespace gimbal {

namespace {
const core::ParamDef kParams[] = {
    {"GMB_PITCH_MIN", core::ParamType::Float, -1.5708f, -3.1416f, 0.f, "rad", "lowest gimbal pitch (-pi/2: down)"},
    {"GMB_PITCH_MAX", core::ParamType::Float, 0.5f, 0.f, 3.1416f, "rad", "highest gimbal pitch"},
};
}  // namespace

GimbalController::GimbalController(const core::Topic<msg::GimbalRequest>& request,
                                   const core::Topic<msg::TargetPositionNedFiltered>& target,
                                   const core::Topic<msg::VehicleAttitude>& attitude,
                                   const core::Topic<msg::VehicleLocalPosition>& position,
                                   core::Topic<msg::GimbalCommand>& out, core::ParamRegistry& params,
                                   const hal::Clock& clock)
    : request_(request), target_(target), attitude_(attitude), position_(position), out_(out), registry_(params),
      clock_(clock) {}

bool GimbalController::init() { return table_.add(registry_, kParams, handles_); }

void GimbalController::set_command(float pitch_rad, float yaw_rad) {
    if (!std::isfinite(pitch_rad) || !std::isfinite(yaw_rad)) return;
    automatic_ = false;
    pitch_ = pitch_rad;
    yaw_ = yaw_rad;
}

void GimbalController::set_automatic() { automatic_ = true; }

void GimbalController::update() {
    msg::GimbalRequest req;
    if (request_.update(req)) {
        if (req.automatic) set_automatic();
        else set_command(req.pitch_rad, req.yaw_rad);
    }
    if (automatic_ && target_.published() && attitude_.published() && position_.published()) {
        const msg::TargetPositionNedFiltered& t = target_.peek();
        const msg::VehicleAttitude& a = attitude_.peek();
        const msg::VehicleLocalPosition& p = position_.peek();
        if (t.initialised) {
            const Eigen::Vector3f dir = Eigen::Vector3f(t.position_m[0], t.position_m[1], t.position_m[2]) -
                                        Eigen::Vector3f(p.position_m[0], p.position_m[1], p.position_m[2]);
            // Near nadir the yaw is held, so a target passing under the vehicle does not send
            // the yaw servo half a turn round.
            const Eigen::Quaternionf q(a.q[0], a.q[1], a.q[2], a.q[3]);
            const GimbalAngles g = hold_.choose(dir, q, point_at(dir, q, yaw_), yaw_);
            if (std::isfinite(g.pitch_rad) && std::isfinite(g.yaw_rad)) {
                pitch_ = g.pitch_rad;
                yaw_ = g.yaw_rad;
            }
        }
    }
    msg::GimbalCommand out;
    out.timestamp_us = clock_.now_us();
    out.pitch_rad = std::fmax(table_.f(handles_[0]), std::fmin(table_.f(handles_[1]), pitch_));
    out.yaw_rad = yaw_;
    out.automatic = automatic_;
    out_.publish(out);
}

}  // namespace gimbal
