#include "sim_host/can/sim_esc_node.hpp"

#include "drivers/cyphal_types/actuator_setpoint.hpp"

namespace simcan {

SimEscNode::SimEscNode(hal::CanBus& bus, uint8_t node_id, const esc::CyphalMotorsConfig& subjects,
                       uint64_t readiness_timeout_us)
    : node_(bus, cyphal::NodeConfig::with_id(node_id)), timeout_us_(readiness_timeout_us) {
    node_.subscribe(subjects.setpoint_subject_id, cyphal::ActuatorSetpoint4::kSize,
                    "reg.udral.service.actuator.common.sp.Vector4.0.1", &SimEscNode::on_setpoint, this);
    node_.subscribe(subjects.readiness_subject_id, 1, "reg.udral.service.common.Readiness.0.1", &SimEscNode::on_readiness,
                    this);
}

void SimEscNode::on_setpoint(void* context, const cyphal::Transfer& t) {
    auto* self = static_cast<SimEscNode*>(context);
    cyphal::ActuatorSetpoint4 sp = cyphal::deserialize_actuator_setpoint4(t.payload, t.size);
    for (int i = 0; i < 4; ++i) self->setpoint_[i] = sp.value[i];
    ++self->setpoints_;
}

void SimEscNode::on_readiness(void* context, const cyphal::Transfer& t) {
    auto* self = static_cast<SimEscNode*>(context);
    self->engaged_ = cyphal::deserialize_readiness(t.payload, t.size) == cyphal::Readiness::Engaged;
    self->readiness_us_ = t.timestamp_us;
}

void SimEscNode::service(uint64_t now_us) {
    now_us_ = now_us;
    node_.service(now_us);
}

hal::MotorCommand SimEscNode::command() const {
    hal::MotorCommand c;
    c.timestamp_us = now_us_;
    c.armed = engaged_ && now_us_ <= readiness_us_ + timeout_us_;
    for (int i = 0; i < 4; ++i) c.throttle[i] = c.armed ? setpoint_[i] : 0.f;
    return c;
}

}  // namespace simcan
