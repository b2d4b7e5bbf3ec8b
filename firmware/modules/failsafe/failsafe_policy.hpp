#pragma once
#include <cstdint>

#include "firmware/msg/failsafe_status.hpp"

namespace failsafe {

// Conditions in, one action out, as PX4's commander failsafe does it: each condition raised for
// its hold-off time triggers its rule's action, and the most severe triggered action wins.
//   - Warn and a Hold taken for a condition that allows it end when the condition clears, and
//     the mission resumes (the vehicle is where the mission left it).
//   - Return, Land, Descend, Disarm, and a Hold for a condition that does not allow resuming,
//     stay in force once triggered (latched) until the vehicle is on the ground and disarmed:
//     the mission is over, and a fix coming back half-way down does not send the vehicle back.
// Conditions are only judged while armed: on the ground before arming nothing is a failure.
class FailsafePolicy {
public:
    static constexpr int kCount = msg::kFailsafeConditionCount;
    using Action = msg::FailsafeAction;
    using Condition = msg::FailsafeCondition;

    struct Rule {
        float holdoff_s = 1.f;
        Action action = Action::None;  // None: the condition is not watched
    };
    struct Config {
        Rule rules[kCount];
    };
    struct Inputs {
        uint64_t now_us = 0;
        bool raised[kCount] = {};
        bool armed = false;
        bool landed = true;
    };
    struct Outputs {
        Action action = Action::None;
        uint16_t raised_mask = 0;
        uint16_t triggered_mask = 0;
        uint16_t newly_triggered_mask = 0;  // this update
        uint16_t cleared_mask = 0;          // triggered before, cleared this update
        bool mission_paused = false;        // a resumable Hold is in force
        bool mission_ended = false;         // a latched action is in force
    };

    // Whether control may go back to the mission when the condition clears after a Hold: only
    // where the mission itself can carry on from where it stopped (the sonar or the truck seen
    // again, the gimbal back). Navigation, a lost node, the fence and loss of control: never.
    static bool resumable(Condition c);

    void configure(const Config& config) { config_ = config; }
    Outputs update(const Inputs& in);

    uint32_t triggers() const { return triggers_; }
    Action latched() const { return latched_; }

private:
    Config config_;
    uint64_t since_us_[kCount] = {};
    bool triggered_[kCount] = {};
    Action latched_ = Action::None;
    uint32_t triggers_ = 0;
};

}  // namespace failsafe
