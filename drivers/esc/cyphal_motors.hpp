#pragma once
#include <cstdint>

#include "drivers/cyphal/node.hpp"
#include "drivers/cyphal_types/actuator_setpoint.hpp"
#include "hal/board.hpp"
#include "hal/motors.hpp"

namespace esc {

struct CyphalMotorsConfig {
    uint16_t setpoint_subject_id = 1400;    // CAN_ESC_SP_SUBJ: reg.udral.service.actuator.common.sp.Vector4.0.1
    uint16_t readiness_subject_id = 1401;   // CAN_ESC_RDY_SUBJ: reg.udral.service.common.Readiness.0.1
    uint64_t readiness_period_us = 100000;  // 10 Hz: the ESCs disengage when it stops
};

// hal::Motors over Cyphal the UDRAL way: every write() publishes the four setpoints at once
// (high priority, the control loop's rate), and service() publishes readiness at a slow fixed
// rate: ENGAGED while armed, STANDBY otherwise. Disarmed setpoints go out as zero whatever the
// mixer asked.
class CyphalMotors : public hal::Motors, public hal::IoService {
public:
    CyphalMotors(cyphal::Node& node, const CyphalMotorsConfig& config);
    bool ready() const { return setpoint_pub_ >= 0 && readiness_pub_ >= 0; }

    void write(const hal::MotorCommand& command) override;
    void service(uint64_t now_us) override;

    uint32_t setpoints_sent() const { return setpoints_sent_; }

private:
    cyphal::Node& node_;
    CyphalMotorsConfig config_;
    int setpoint_pub_ = -1;
    int readiness_pub_ = -1;
    bool armed_ = false;
    uint64_t now_us_ = 0;
    uint64_t next_readiness_us_ = 0;
    bool started_ = false;
    uint32_t setpoints_sent_ = 0;
};

}  // namespace esc
