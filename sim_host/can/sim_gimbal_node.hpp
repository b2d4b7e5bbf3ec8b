#pragma once
#include <cstdint>

#include "drivers/cyphal/node.hpp"
#include "drivers/gimbal/gimbal_types.hpp"
#include "hal/can_bus.hpp"
#include "sim_host/world/profiled.hpp"

namespace simcan {

struct SimGimbalNodeConfig {
    uint8_t node_id = 21;                // CAN_GMBL_NODE
    uint16_t command_subject_id = 1200;  // CAN_GMB_CMD_SUBJ
    uint16_t status_subject_id = 1201;   // CAN_GMB_ST_SUBJ
    uint64_t status_period_us = 20000;   // 50 Hz
};

// The CAN gimbal of the SITL: receives dronecourse.gimbal.AngularCommand.1.0, exposes the last
// one to the servo model, and publishes the status angles the simulator gives it, plus its
// heartbeat. Silent (set_silent) it neither sends nor listens.
class SimGimbalNode {
public:
    SimGimbalNode(hal::CanBus& bus, const SimGimbalNodeConfig& config);
    SIM_PROFILED void service(uint64_t now_us);

    bool has_command() const { return commands_ > 0; }
    gimbal::AngularCommand last_command() const { return last_command_; }
    uint64_t last_command_us() const { return last_command_us_; }
    uint32_t commands_received() const { return commands_; }

    void set_status(float pitch_rad, float yaw_rad) {
        status_.pitch_rad = pitch_rad;
        status_.yaw_rad = yaw_rad;
    }
    void set_silent(bool silent) { silent_ = silent; }
    uint32_t published() const { return published_; }
    cyphal::Node& node() { return node_; }

private:
    static void on_command(void* context, const cyphal::Transfer& transfer);

    SimGimbalNodeConfig config_;
    cyphal::Node node_;
    int publication_ = -1;
    gimbal::AngularCommand last_command_;
    uint64_t last_command_us_ = 0;
    uint32_t commands_ = 0;
    gimbal::Status status_;
    bool silent_ = false;
    bool started_ = false;
    uint64_t next_us_ = 0;
    uint32_t published_ = 0;
};

}  // namespace simcan
