#include "firmware/modules/land_detector/land_detector_module.hpp"

namespace land_detector {

namespace {
const core::ParamDef kParams[] = {
    {"LND_LOW_THR", core::ParamType::Float, 0.3f, 0.f, 1.f, "", "collective thrust below which landing is possible"},
    {"LND_VZ_MAX", core::ParamType::Float, 0.25f, 0.01f, 5.f, "m/s", "largest vertical speed when landed"},
    {"LND_AZ_MAX", core::ParamType::Float, 1.0f, 0.01f, 20.f, "m/s^2", "largest vertical acceleration when landed"},
    {"LND_TRIG_TIME", core::ParamType::Float, 1.0f, 0.05f, 10.f, "s", "time the conditions must hold"},
};
}  // namespace

LandDetectorModule::LandDetectorModule(const core::Topic<msg::VehicleStatus>& status,
                                       const core::Topic<msg::ActuatorControls>& controls,
                                       const core::Topic<msg::VehicleLocalPosition>& position,
                                       core::Topic<msg::VehicleLandDetected>& out, core::ParamRegistry& params,
                                       const hal::Clock& clock)
    : status_(status), controls_(controls), position_(position), out_(out), registry_(params), clock_(clock) {}

bool LandDetectorModule::init() { return table_.add(registry_, kParams, handles_); }

void LandDetectorModule::update() {
    if (table_.changed()) {
        LandLogic::Config c;
        c.low_thrust = table_.f(handles_[0]);
        c.max_vertical_speed = table_.f(handles_[1]);
        c.max_vertical_accel = table_.f(handles_[2]);
        c.trigger_time_s = table_.f(handles_[3]);
        c.maybe_time_s = 0.3f * c.trigger_time_s;
        logic_.configure(c);
    }
    LandLogic::Inputs in;
    in.now_us = clock_.now_us();
    in.armed = status_.published() && status_.peek().armed;
    in.thrust = controls_.published() ? controls_.peek().thrust : 0.f;
    if (position_.published()) {
        in.vertical_speed = position_.peek().velocity_m_s[2];
        in.vertical_accel = position_.peek().acceleration_m_s2[2];
    }
    logic_.update(in);
    msg::VehicleLandDetected out;
    out.timestamp_us = in.now_us;
    out.landed = logic_.landed();
    out.maybe_landed = logic_.maybe_landed();
    out_.publish(out);
}

}  // namespace land_detector
