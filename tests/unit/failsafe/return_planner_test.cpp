#include <gtest/gtest.h>

#include "firmware/modules/failsafe/return_planner.hpp"

using failsafe::ReturnPlanner;

namespace {
ReturnPlanner::Config config() {
    ReturnPlanner::Config c;
    c.height_m = 15.f;
    c.speed_m_s = 4.f;
    c.arrive_radius_m = 1.f;
    return c;
}
}  // namespace

TEST(ReturnPlanner, ClimbsStraightUpThenFliesHomeThenLands) {
    ReturnPlanner r;
    const Eigen::Vector3f home(0.f, 0.f, 0.f);
    Eigen::Vector3f here(60.f, -30.f, -5.f);  // 5 m up
    r.start(here, home, config());
    ReturnPlanner::Output o = r.update(here);
    EXPECT_EQ(o.stage, ReturnPlanner::Stage::Climb);
    EXPECT_FLOAT_EQ(o.position_m.x(), 60.f);
    EXPECT_FLOAT_EQ(o.position_m.y(), -30.f);
    EXPECT_FLOAT_EQ(o.position_m.z(), -15.f);
    EXPECT_FLOAT_EQ(o.max_speed_m_s, 4.f);
    here.z() = -14.6f;  // within 0.5 m of the return height
    o = r.update(here);
    EXPECT_EQ(o.stage, ReturnPlanner::Stage::Transit);
    EXPECT_FLOAT_EQ(o.position_m.x(), 0.f);
    EXPECT_FLOAT_EQ(o.position_m.y(), 0.f);
    EXPECT_FLOAT_EQ(o.position_m.z(), -15.f);
    here = Eigen::Vector3f(0.8f, 0.5f, -15.f);  // 0.94 m from home horizontally
    EXPECT_EQ(r.update(here).stage, ReturnPlanner::Stage::Land);
}

TEST(ReturnPlanner, AVehicleHigherThanTheReturnHeightStaysAtItsHeight) {
    ReturnPlanner r;
    const Eigen::Vector3f here(10.f, 10.f, -40.f);
    r.start(here, Eigen::Vector3f(0.f, 0.f, 0.f), config());
    const ReturnPlanner::Output o = r.update(here);
    EXPECT_EQ(o.stage, ReturnPlanner::Stage::Transit);
    EXPECT_FLOAT_EQ(o.position_m.z(), -40.f);
}

TEST(ReturnPlanner, TheReturnHeightIsAboveHomeNotAboveTheOrigin) {
    ReturnPlanner r;
    const Eigen::Vector3f home(5.f, 5.f, -2.f);  // home on a 2 m rise
    r.start(Eigen::Vector3f(30.f, 0.f, -3.f), home, config());
    EXPECT_FLOAT_EQ(r.update(Eigen::Vector3f(30.f, 0.f, -3.f)).position_m.z(), -17.f);
}
