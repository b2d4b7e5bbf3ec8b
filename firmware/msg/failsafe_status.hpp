#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"

namespace msg {

// What can go wrong in flight, one bit each in FailsafeStatus's masks.
enum class FailsafeCondition : uint8_t {
    Navigation = 0,   // position fix lost, or the estimator unhealthy
    Sonar,            // no range reading, or one stuck, while the sonar landing runs
    Target,           // the truck's track not corrected for too long while following it
    Gimbal,           // the gimbal offline while following
    CanNode,          // a CAN peripheral's heartbeat lost
    Geofence,         // farther from home or higher than the fence
    Attitude,         // attitude far from its setpoint for too long (loss of control)
    BatteryLow,       // the battery's energy left below the low threshold
    BatteryCritical,  // ... below the critical one
    Mission,          // the mission gave up on its own (e.g. no platform found) with the vehicle in the air
};
constexpr int kFailsafeConditionCount = 10;

// What the vehicle does about it, least severe first: the most severe pending one wins.
//   Warn: log only. Hold: stop where it is. Return: climb to the return height, fly home, land.
//   Land: land where it is. Descend: level, at a set speed, no position used. Disarm: on the
//   ground, motors off (in the air it lands first).
enum class FailsafeAction : uint8_t { None = 0,
                                      Warn,
                                      Hold,
                                      Return,
                                      Land,
                                      Descend,
                                      Disarm };
constexpr int kFailsafeActionMax = 6;

inline const char* failsafe_condition_name(FailsafeCondition c) {
    switch (c) {
        case FailsafeCondition::Navigation: return "navigation";
        case FailsafeCondition::Sonar: return "sonar";
        case FailsafeCondition::Target: return "target";
        case FailsafeCondition::Gimbal: return "gimbal";
        case FailsafeCondition::CanNode: return "can_node";
        case FailsafeCondition::Geofence: return "geofence";
        case FailsafeCondition::Attitude: return "attitude";
        case FailsafeCondition::BatteryLow: return "battery_low";
        case FailsafeCondition::BatteryCritical: return "battery_critical";
        case FailsafeCondition::Mission: return "mission";
    }
    return "?";
}

inline const char* failsafe_action_name(FailsafeAction a) {
    switch (a) {
        case FailsafeAction::None: return "none";
        case FailsafeAction::Warn: return "warn";
        case FailsafeAction::Hold: return "hold";
        case FailsafeAction::Return: return "return";
        case FailsafeAction::Land: return "land";
        case FailsafeAction::Descend: return "descend";
        case FailsafeAction::Disarm: return "disarm";
    }
    return "?";
}

// The failsafe module's state, published at its rate.
struct FailsafeStatus {
    uint64_t timestamp_us = 0;
    uint16_t raised_mask = 0;                      // conditions present now (hold-off running or elapsed)
    uint16_t triggered_mask = 0;                   // conditions whose hold-off has elapsed and not yet cleared
    FailsafeAction action = FailsafeAction::None;  // the most severe triggered condition's
    // The mission obeys these: paused while a Hold it may come back from is in force (it resumes
    // when the condition clears); ended once an action it does not come back from is taken.
    bool mission_paused = false;
    bool mission_ended = false;
    uint32_t triggers = 0;  // conditions triggered since start
};

inline void print_fields(const FailsafeStatus& m, core::Printer& out) {
    print_uint(out, "raised", m.raised_mask);
    print_uint(out, "triggered", m.triggered_mask);
    out.printf("  %-14s %s\n", "action", failsafe_action_name(m.action));
    print_bool(out, "paused", m.mission_paused);
    print_bool(out, "ended", m.mission_ended);
    print_uint(out, "triggers", m.triggers);
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const FailsafeStatus& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("raised_mask", m.raised_mask);
    v("triggered_mask", m.triggered_mask);
    v("action", m.action);
    v("mission_paused", m.mission_paused);
    v("mission_ended", m.mission_ended);
    v("triggers", m.triggers);
}

}  // namespace msg
