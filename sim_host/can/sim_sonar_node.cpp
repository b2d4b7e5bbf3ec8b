#include "sim_host/can/sim_sonar_node.hpp"

#include "drivers/cyphal/length_scalar.hpp"

namespace simcan {

SimSonarNode::SimSonarNode(hal::CanBus& bus, const SimSonarNodeConfig& config)
    : config_(config), node_(bus, cyphal::NodeConfig::with_id(config.node_id)) {
    publication_ = node_.advertise(config.subject_id, "uavcan.si.sample.length.Scalar.1.0");
}

void SimSonarNode::service(uint64_t now_us) {
    if (silent_) {
        return;  // a dead sensor sends nothing, not even its heartbeat
    }
    node_.service(now_us);
    if (!started_) {
        started_ = true;
        next_us_ = now_us;
    }
    if (now_us < next_us_) {
        return;
    }
    cyphal::LengthScalar msg;
    msg.timestamp_us = now_us;
    msg.meter = distance_m_;
    uint8_t buffer[cyphal::LengthScalar::kSize];
    const size_t n = cyphal::serialize(msg, buffer, sizeof buffer);
    if (node_.publish(publication_, buffer, n, now_us)) {
        ++published_;
    }
    next_us_ += config_.period_us;
    if (next_us_ <= now_us) {
        next_us_ = now_us + config_.period_us;
    }
}

}  // namespace simcan
