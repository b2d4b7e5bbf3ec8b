#include "drivers/gimbal/cyphal_gimbal.hpp"

#include "drivers/gimbal/gimbal_types.hpp"

namespace gimbal {

CyphalGimbal::CyphalGimbal(cyphal::Node& node, const CyphalGimbalConfig& config) : node_(node), config_(config) {
    publication_ = node.advertise(config.command_subject_id, "dronecourse.gimbal.AngularCommand.1.0");
    subscribed_ = node.subscribe(config.status_subject_id, Angles::kSize, "dronecourse.gimbal.Status.1.0",
                                 &CyphalGimbal::on_status, this);
}

void CyphalGimbal::command(float pitch_rad, float yaw_rad) {
    pitch_cmd_ = pitch_rad;
    yaw_cmd_ = yaw_rad;
    have_command_ = true;
}

void CyphalGimbal::on_status(void* context, const cyphal::Transfer& transfer) {
    auto* self = static_cast<CyphalGimbal*>(context);
    if (self->config_.source_node_id != CyphalGimbalConfig::kAnySource &&
        transfer.source_node_id != self->config_.source_node_id) {
        return;
    }
    const Angles a = deserialize_angles(transfer.payload, transfer.size);
    self->status_.pitch_rad = a.pitch_rad;
    self->status_.yaw_rad = a.yaw_rad;
    self->status_.timestamp_us = transfer.timestamp_us;
    self->have_status_ = true;
}

hal::GimbalStatus CyphalGimbal::status() const {
    hal::GimbalStatus s = status_;
    s.online = have_status_ && now_us_ <= status_.timestamp_us + config_.timeout_us;
    return s;
}

void CyphalGimbal::service(uint64_t now_us) {
    now_us_ = now_us;
    if (!have_command_ || publication_ < 0) {
        return;
    }
    if (!started_) {
        started_ = true;
        next_command_us_ = now_us;
    }
    if (now_us < next_command_us_) {
        return;
    }
    Angles cmd;
    cmd.pitch_rad = pitch_cmd_;
    cmd.yaw_rad = yaw_cmd_;
    uint8_t buffer[Angles::kSize];
    const size_t n = serialize(cmd, buffer, sizeof buffer);
    if (node_.publish(publication_, buffer, n, now_us)) {
        ++commands_sent_;
    }
    next_command_us_ += config_.command_period_us;
    if (next_command_us_ <= now_us) {
        next_command_us_ = now_us + config_.command_period_us;
    }
}

}  // namespace gimbal
