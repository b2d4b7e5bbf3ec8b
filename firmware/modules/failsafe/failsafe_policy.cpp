#include "firmware/modules/failsafe/failsafe_policy.hpp"

namespace failsafe {
namespace {

using Action = msg::FailsafeAction;

Action worst(Action a, Action b) { return static_cast<uint8_t>(a) >= static_cast<uint8_t>(b) ? a : b; }

}  // namespace

bool FailsafePolicy::resumable(Condition c) {
    return c == Condition::Sonar || c == Condition::Target || c == Condition::Gimbal;
}

FailsafePolicy::Outputs FailsafePolicy::update(const Inputs& in) {
    Outputs out;
    if (!in.armed && in.landed) {
        // Down and disarmed: whatever happened is over; the next flight starts clean.
        for (int i = 0; i < kCount; ++i) {
            if (triggered_[i]) out.cleared_mask |= static_cast<uint16_t>(1u << i);
            since_us_[i] = 0;
            triggered_[i] = false;
        }
        latched_ = Action::None;
        return out;
    }
    Action transient = Action::None;
    for (int i = 0; i < kCount; ++i) {
        const Rule& rule = config_.rules[i];
        const uint16_t bit = static_cast<uint16_t>(1u << i);
        const bool raised = in.raised[i] && rule.action != Action::None;
        if (!raised) {
            if (triggered_[i]) out.cleared_mask |= bit;
            since_us_[i] = 0;
            triggered_[i] = false;
            continue;
        }
        out.raised_mask |= bit;
        // 0 means "not raised", so a condition raised at t = 0 starts its hold-off at 1 us.
        if (since_us_[i] == 0) since_us_[i] = in.now_us > 0 ? in.now_us : 1;
        const float held_s = static_cast<float>(in.now_us - since_us_[i]) * 1e-6f;
        if (!triggered_[i] && held_s >= rule.holdoff_s) {
            triggered_[i] = true;
            out.newly_triggered_mask |= bit;
            ++triggers_;
            const bool stays = rule.action >= Action::Return ||
                               (rule.action == Action::Hold && !resumable(static_cast<Condition>(i)));
            if (stays) latched_ = worst(latched_, rule.action);
        }
        if (triggered_[i]) {
            out.triggered_mask |= bit;
            transient = worst(transient, rule.action);
        }
    }
    out.action = worst(latched_, transient);
    out.mission_ended = latched_ >= Action::Hold;
    out.mission_paused = !out.mission_ended && out.action >= Action::Hold;
    return out;
}

}  // namespace failsafe
