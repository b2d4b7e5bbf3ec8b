#include "drivers/esc/cyphal_motors.hpp"

namespace esc {

CyphalMotors::CyphalMotors(cyphal::Node& node, const CyphalMotorsConfig& config) : node_(node), config_(config) {
    setpoint_pub_ = node.advertise(config.setpoint_subject_id, "reg.udral.service.actuator.common.sp.Vector4.0.1",
                                   cyphal::Priority::High);
    readiness_pub_ = node.advertise(config.readiness_subject_id, "reg.udral.service.common.Readiness.0.1");
}

void CyphalMotors::write(const hal::MotorCommand& command) {
    if (setpoint_pub_ < 0) return;
    bool was_armed = armed_;
    armed_ = command.armed;
    cyphal::ActuatorSetpoint4 sp;
    for (int i = 0; i < 4; ++i) {
        float v = command.armed ? command.throttle[i] : 0.f;
        sp.value[i] = v != v ? 0.f : v < 0.f ? 0.f
                               : v > 1.f     ? 1.f
                                             : v;  // NaN and overshoot clamp to safe
    }
    uint8_t buf[cyphal::ActuatorSetpoint4::kSize];
    size_t n = cyphal::serialize(sp, buf, sizeof buf);
    uint64_t t = command.timestamp_us > now_us_ ? command.timestamp_us : now_us_;
    if (node_.publish(setpoint_pub_, buf, n, t)) ++setpoints_sent_;
    if (armed_ != was_armed) next_readiness_us_ = t;  // say it at once when it changes
}

void CyphalMotors::service(uint64_t now_us) {
    now_us_ = now_us;
    if (!started_) {
        next_readiness_us_ = now_us;
        started_ = true;
    }
    if (readiness_pub_ < 0 || now_us < next_readiness_us_) return;
    next_readiness_us_ = now_us + config_.readiness_period_us;
    uint8_t buf[1];
    size_t n = cyphal::serialize(armed_ ? cyphal::Readiness::Engaged : cyphal::Readiness::Standby, buf, sizeof buf);
    node_.publish(readiness_pub_, buf, n, now_us);
}

}  // namespace esc
