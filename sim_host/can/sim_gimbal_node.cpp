#include "sim_host/can/sim_gimbal_node.hpp"

namespace simcan {

SimGimbalNode::SimGimbalNode(hal::CanBus& bus, const SimGimbalNodeConfig& config)
    : config_(config), node_(bus, cyphal::NodeConfig::with_id(config.node_id)) {
    publication_ = node_.advertise(config.status_subject_id, "dronecourse.gimbal.Status.1.0");
    node_.subscribe(config.command_subject_id, gimbal::Angles::kSize, "dronecourse.gimbal.AngularCommand.1.0",
                    &SimGimbalNode::on_command, this);
}

void SimGimbalNode::on_command(void* context, const cyphal::Transfer& transfer) {
    auto* self = static_cast<SimGimbalNode*>(context);
    self->last_command_ = gimbal::deserialize_angles(transfer.payload, transfer.size);
    self->last_command_us_ = transfer.timestamp_us;
    ++self->commands_;
}

void SimGimbalNode::service(uint64_t now_us) {
    if (silent_) {
        // Drain nothing and send nothing: a powered-off gimbal. Frames pile up in the endpoint
        // and overrun there, as in a controller nobody reads.
        return;
    }
    node_.service(now_us);
    if (!started_) {
        started_ = true;
        next_us_ = now_us;
    }
    if (now_us < next_us_) {
        return;
    }
    uint8_t buffer[gimbal::Angles::kSize];
    const size_t n = gimbal::serialize(status_, buffer, sizeof buffer);
    if (node_.publish(publication_, buffer, n, now_us)) {
        ++published_;
    }
    next_us_ += config_.status_period_us;
    if (next_us_ <= now_us) {
        next_us_ = now_us + config_.status_period_us;
    }
}

}  // namespace simcan
