#pragma once
#include <cstdint>

#include "drivers/cyphal/node.hpp"
#include "hal/board.hpp"
#include "hal/gimbal.hpp"

namespace gimbal {

struct CyphalGimbalConfig {
    uint16_t command_subject_id = 1200;  // CAN_GMB_CMD_SUBJ
    uint16_t status_subject_id = 1201;   // CAN_GMB_ST_SUBJ
    uint8_t source_node_id = 21;         // CAN_GMBL_NODE; kAnySource accepts every publisher
    uint64_t command_period_us = 20000;  // 1e6 / CAN_GMB_RATE_HZ
    uint64_t timeout_us = 500000;        // CAN_GMB_TMO_MS
    static constexpr uint8_t kAnySource = 0xFF;
};

// hal::Gimbal over Cyphal. command() only stores the set-point; service(now) publishes it at the
// fixed rate (so a lost frame is repaired by the next one and the gimbal can detect a silent
// controller), and ages the status: silent longer than the timeout means offline.
// Nothing is sent before the first command().
class CyphalGimbal : public hal::Gimbal, public hal::IoService {
public:
    CyphalGimbal(cyphal::Node& node, const CyphalGimbalConfig& config);
    bool ready() const { return subscribed_ && publication_ >= 0; }

    void command(float pitch_rad, float yaw_rad) override;
    hal::GimbalStatus status() const override;
    void service(uint64_t now_us) override;

    uint32_t commands_sent() const { return commands_sent_; }

private:
    static void on_status(void* context, const cyphal::Transfer& transfer);

    cyphal::Node& node_;
    CyphalGimbalConfig config_;
    int publication_ = -1;
    bool subscribed_ = false;
    bool have_command_ = false;
    float pitch_cmd_ = 0.f;
    float yaw_cmd_ = 0.f;
    bool started_ = false;
    uint64_t next_command_us_ = 0;
    uint32_t commands_sent_ = 0;
    bool have_status_ = false;
    hal::GimbalStatus status_;
    uint64_t now_us_ = 0;
};

}  // namespace gimbal
