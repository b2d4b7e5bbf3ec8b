#include <gtest/gtest.h>

#include "firmware/modules/position_control/position_controller.hpp"
#include "firmware/modules/position_control/waypoint_list.hpp"

using position_control::PositionController;
using position_control::WaypointList;

// The course's own case: gain 8, error (2, -2, 0) -> (16, -16, 0) before limiting.
TEST(PositionController, CourseCaseGain8) {
    PositionController pc;
    pc.set_gain(8.f);
    pc.set_setpoint(Eigen::Vector3f(2.f, -2.f, 0.f));
    const Eigen::Vector3f v = pc.unlimited_command(Eigen::Vector3f::Zero());
    EXPECT_FLOAT_EQ(v.x(), 16.f);
    EXPECT_FLOAT_EQ(v.y(), -16.f);
    EXPECT_FLOAT_EQ(v.z(), 0.f);
}

TEST(PositionController, SpeedLimitKeepsDirection) {
    PositionController pc;
    pc.set_gain(8.f);
    pc.set_max_speed(4.f);
    pc.set_setpoint(Eigen::Vector3f(12.f, 4.f, -3.f));
    const Eigen::Vector3f p(10.f, 6.f, -3.f);
    bool limited = false;
    const Eigen::Vector3f v = pc.command(p, Eigen::Vector3f::Zero(), 0.f, &limited);
    EXPECT_TRUE(limited);
    EXPECT_NEAR(v.norm(), 4.f, 1e-5f);
    EXPECT_NEAR(v.x(), 4.f / std::sqrt(2.f), 1e-5f);
    EXPECT_NEAR(v.y(), -4.f / std::sqrt(2.f), 1e-5f);
    // A smaller per-setpoint limit wins; a small error is not limited at all.
    EXPECT_NEAR(pc.command(p, Eigen::Vector3f::Zero(), 1.f).norm(), 1.f, 1e-5f);
    pc.set_gain(0.3f);
    const Eigen::Vector3f small = pc.command(p, Eigen::Vector3f(0.5f, 0.f, 0.f), 0.f, &limited);
    EXPECT_FALSE(limited);
    EXPECT_NEAR(small.x(), 0.3f * 2.f + 0.5f, 1e-6f);
}

TEST(PositionController, GoalReachedInsideAcceptanceRadius) {
    PositionController pc;
    pc.set_acceptance_radius(2.f);
    pc.set_setpoint(Eigen::Vector3f(35.f, 60.f, -8.f));
    EXPECT_TRUE(pc.is_goal_reached(Eigen::Vector3f(36.f, 61.f, -8.5f)));   // 1.5 m
    EXPECT_FALSE(pc.is_goal_reached(Eigen::Vector3f(37.f, 61.5f, -8.f)));  // 2.5 m
}

// The trajectory on a point mass that follows the commanded velocity: the brief's three waypoints
// are visited in order, each within 2 m, then the route is finished.
TEST(WaypointList, PointMassVisitsDefaultWaypointsInOrder) {
    WaypointList route;
    ASSERT_TRUE(route.add(Eigen::Vector3f(35.f, 60.f, -8.f)));
    ASSERT_TRUE(route.add(Eigen::Vector3f(0.f, 80.f, -15.f)));
    ASSERT_TRUE(route.add(Eigen::Vector3f(-35.f, 55.f, -13.f)));
    PositionController pc;
    pc.set_gain(0.8f);
    pc.set_max_speed(5.f);
    Eigen::Vector3f p(0.f, 0.f, -5.f);
    const float dt = 0.02f;
    size_t visited = 0;
    float closest[3] = {1e9f, 1e9f, 1e9f};
    for (int k = 0; k < 200 * 50 && !route.finished(); ++k) {
        pc.set_setpoint(route.current());
        const size_t i = route.current_index();
        closest[i] = std::fmin(closest[i], (route.current() - p).norm());
        if (route.update(p, 2.f)) ++visited;
        p += pc.command(p, Eigen::Vector3f::Zero(), 0.f) * dt;
    }
    EXPECT_TRUE(route.finished());
    EXPECT_EQ(visited, 3u);
    for (float c : closest) EXPECT_LE(c, 2.f);
    EXPECT_EQ(route.current(), route.at(2));  // holds at the last one
}

TEST(WaypointList, CapacityAndBadInput) {
    WaypointList route;
    EXPECT_FALSE(route.add(Eigen::Vector3f(NAN, 0.f, 0.f)));
    for (size_t i = 0; i < WaypointList::kCapacity; ++i) EXPECT_TRUE(route.add(Eigen::Vector3f::Zero()));
    EXPECT_FALSE(route.add(Eigen::Vector3f::Zero()));
    route.clear();
    EXPECT_TRUE(route.finished());
    EXPECT_EQ(route.current(), Eigen::Vector3f::Zero());
}
