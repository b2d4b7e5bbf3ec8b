#include <gtest/gtest.h>

#include "firmware/modules/failsafe/failsafe_policy.hpp"

using failsafe::FailsafePolicy;
using msg::FailsafeAction;
using msg::FailsafeCondition;

namespace {

constexpr uint64_t kSecond = 1000000;

int idx(FailsafeCondition c) { return static_cast<int>(c); }

// Every condition watched with the given action and hold-off.
FailsafePolicy::Config all(FailsafeAction a, float holdoff_s) {
    FailsafePolicy::Config c;
    for (auto& r : c.rules) r = FailsafePolicy::Rule{holdoff_s, a};
    return c;
}

struct Scene {
    FailsafePolicy policy;
    FailsafePolicy::Inputs in;
    Scene() {
        in.armed = true;
        in.landed = false;
        in.now_us = 10 * kSecond;
    }
    FailsafePolicy::Outputs at(double t_s) {
        in.now_us = static_cast<uint64_t>(t_s * 1e6);
        return policy.update(in);
    }
};

}  // namespace

TEST(FailsafePolicy, TriggersOnlyOnceTheHoldOffHasElapsed) {
    Scene s;
    s.policy.configure(all(FailsafeAction::Hold, 2.f));
    s.in.raised[idx(FailsafeCondition::Sonar)] = true;
    FailsafePolicy::Outputs o = s.at(10.0);
    EXPECT_EQ(o.raised_mask, 1u << idx(FailsafeCondition::Sonar));
    EXPECT_EQ(o.triggered_mask, 0u);
    EXPECT_EQ(o.action, FailsafeAction::None);
    EXPECT_EQ(s.at(11.99).action, FailsafeAction::None);
    o = s.at(12.0);
    EXPECT_EQ(o.action, FailsafeAction::Hold);
    EXPECT_EQ(o.newly_triggered_mask, 1u << idx(FailsafeCondition::Sonar));
    EXPECT_EQ(s.at(12.1).newly_triggered_mask, 0u);  // once
    EXPECT_EQ(s.policy.triggers(), 1u);
}

TEST(FailsafePolicy, AConditionThatClearsWithinItsHoldOffNeverTriggersAndStartsOver) {
    Scene s;
    s.policy.configure(all(FailsafeAction::Land, 1.f));
    s.in.raised[idx(FailsafeCondition::Navigation)] = true;
    s.at(10.0);
    s.at(10.9);
    s.in.raised[idx(FailsafeCondition::Navigation)] = false;
    s.at(10.95);
    s.in.raised[idx(FailsafeCondition::Navigation)] = true;
    EXPECT_EQ(s.at(11.0).action, FailsafeAction::None);  // 1.0 s after the first raise, 0.05 s after this one
    EXPECT_EQ(s.at(11.9).action, FailsafeAction::None);
    EXPECT_EQ(s.at(12.0).action, FailsafeAction::Land);
}

TEST(FailsafePolicy, TheMostSevereTriggeredActionWins) {
    Scene s;
    FailsafePolicy::Config c = all(FailsafeAction::None, 0.f);
    c.rules[idx(FailsafeCondition::Gimbal)] = {0.f, FailsafeAction::Hold};
    c.rules[idx(FailsafeCondition::Attitude)] = {0.5f, FailsafeAction::Land};
    c.rules[idx(FailsafeCondition::CanNode)] = {0.f, FailsafeAction::Warn};
    s.policy.configure(c);
    s.in.raised[idx(FailsafeCondition::Gimbal)] = true;
    s.in.raised[idx(FailsafeCondition::CanNode)] = true;
    s.in.raised[idx(FailsafeCondition::Attitude)] = true;
    EXPECT_EQ(s.at(10.0).action, FailsafeAction::Hold);  // the land waits for its hold-off
    EXPECT_EQ(s.at(10.5).action, FailsafeAction::Land);
}

TEST(FailsafePolicy, ResumableHoldPausesTheMissionAndEndsWhenTheConditionClears) {
    Scene s;
    s.policy.configure(all(FailsafeAction::Hold, 0.f));
    s.in.raised[idx(FailsafeCondition::Target)] = true;
    FailsafePolicy::Outputs o = s.at(10.0);
    EXPECT_EQ(o.action, FailsafeAction::Hold);
    EXPECT_TRUE(o.mission_paused);
    EXPECT_FALSE(o.mission_ended);
    s.in.raised[idx(FailsafeCondition::Target)] = false;
    o = s.at(11.0);
    EXPECT_EQ(o.action, FailsafeAction::None);
    EXPECT_FALSE(o.mission_paused);
    EXPECT_EQ(o.cleared_mask, 1u << idx(FailsafeCondition::Target));
}

TEST(FailsafePolicy, HoldForAConditionThatCannotResumeStaysInForce) {
    Scene s;
    s.policy.configure(all(FailsafeAction::Hold, 0.f));
    s.in.raised[idx(FailsafeCondition::Navigation)] = true;
    s.at(10.0);
    s.in.raised[idx(FailsafeCondition::Navigation)] = false;
    const FailsafePolicy::Outputs o = s.at(11.0);
    EXPECT_EQ(o.action, FailsafeAction::Hold);
    EXPECT_TRUE(o.mission_ended);
    EXPECT_FALSE(o.mission_paused);
}

TEST(FailsafePolicy, ReturnAndWorseAreLatchedUntilDisarmedOnTheGround) {
    Scene s;
    s.policy.configure(all(FailsafeAction::Return, 0.f));
    s.in.raised[idx(FailsafeCondition::Geofence)] = true;
    EXPECT_EQ(s.at(10.0).action, FailsafeAction::Return);
    s.in.raised[idx(FailsafeCondition::Geofence)] = false;  // back inside the fence
    FailsafePolicy::Outputs o = s.at(12.0);
    EXPECT_EQ(o.action, FailsafeAction::Return);
    EXPECT_TRUE(o.mission_ended);
    s.in.landed = true;  // landed, still armed: still in force
    EXPECT_EQ(s.at(30.0).action, FailsafeAction::Return);
    s.in.armed = false;
    o = s.at(31.0);
    EXPECT_EQ(o.action, FailsafeAction::None);
    EXPECT_FALSE(o.mission_ended);
    EXPECT_EQ(s.policy.latched(), FailsafeAction::None);
}

TEST(FailsafePolicy, NothingIsJudgedOnTheGroundDisarmed) {
    Scene s;
    s.policy.configure(all(FailsafeAction::Land, 0.f));
    s.in.armed = false;
    s.in.landed = true;
    for (bool& r : s.in.raised) r = true;
    const FailsafePolicy::Outputs o = s.at(10.0);
    EXPECT_EQ(o.raised_mask, 0u);
    EXPECT_EQ(o.action, FailsafeAction::None);
    EXPECT_EQ(s.policy.triggers(), 0u);
}

TEST(FailsafePolicy, ARuleOfNoneIsNotWatched) {
    Scene s;
    FailsafePolicy::Config c = all(FailsafeAction::Land, 0.f);
    c.rules[idx(FailsafeCondition::CanNode)].action = FailsafeAction::None;
    s.policy.configure(c);
    s.in.raised[idx(FailsafeCondition::CanNode)] = true;
    const FailsafePolicy::Outputs o = s.at(10.0);
    EXPECT_EQ(o.raised_mask, 0u);
    EXPECT_EQ(o.action, FailsafeAction::None);
}

TEST(FailsafePolicy, ResumableConditionsAreTheMissionsOwn) {
    EXPECT_TRUE(FailsafePolicy::resumable(FailsafeCondition::Sonar));
    EXPECT_TRUE(FailsafePolicy::resumable(FailsafeCondition::Target));
    EXPECT_TRUE(FailsafePolicy::resumable(FailsafeCondition::Gimbal));
    EXPECT_FALSE(FailsafePolicy::resumable(FailsafeCondition::Navigation));
    EXPECT_FALSE(FailsafePolicy::resumable(FailsafeCondition::CanNode));
    EXPECT_FALSE(FailsafePolicy::resumable(FailsafeCondition::Geofence));
    EXPECT_FALSE(FailsafePolicy::resumable(FailsafeCondition::Attitude));
}
