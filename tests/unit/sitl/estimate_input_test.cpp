// What the SITL hands the referee from the firmware's topics: nothing before a topic is
// published, each estimator_status once, and the packed covariance unpacked symmetric.
#include "sim_host/sitl/estimate_input.hpp"

#include <gtest/gtest.h>

TEST(EstimateInput, NothingBeforePublicationAndPositionOnlyOnceValid) {
    modules::FlightTopics topics;
    sitl::NavigationEstimate e = sitl::navigation_estimate(topics);
    EXPECT_FALSE(e.attitude_valid);
    EXPECT_FALSE(e.position_valid);

    msg::VehicleAttitude att;
    att.timestamp_us = 8000;
    att.q[0] = 0.f;  // w x y z: a half turn about D
    att.q[3] = 1.f;
    topics.vehicle_attitude.publish(att);
    msg::VehicleLocalPosition lp;
    lp.timestamp_us = 8000;
    lp.position_m[1] = 2.f;
    topics.vehicle_local_position.publish(lp);  // not valid yet
    e = sitl::navigation_estimate(topics);
    EXPECT_TRUE(e.attitude_valid);
    EXPECT_EQ(e.attitude_time_us, 8000u);
    EXPECT_DOUBLE_EQ(e.attitude.z(), 1.0);
    EXPECT_DOUBLE_EQ(e.attitude.w(), 0.0);
    EXPECT_FALSE(e.position_valid);

    lp.valid = true;
    lp.velocity_m_s[2] = -1.5f;
    topics.vehicle_local_position.publish(lp);
    e = sitl::navigation_estimate(topics);
    EXPECT_TRUE(e.position_valid);
    EXPECT_DOUBLE_EQ(e.position_ned.y(), 2.0);
    EXPECT_DOUBLE_EQ(e.velocity_ned.z(), -1.5);
}

TEST(EstimateInput, EachEstimatorStatusIsFreshOnce) {
    modules::FlightTopics topics;
    sitl::HorizonWatch watch;
    EXPECT_FALSE(watch.fresh(topics));  // generation 0: the estimator publishes none
    msg::EstimatorStatus s;
    s.horizon_time_us = 120000;
    const float cov[6] = {1, 2, 3, 4, 5, 6};
    for (int i = 0; i < 6; ++i) s.cov_position[i] = cov[i];
    s.horizon_velocity_m_s[0] = 0.25f;
    topics.estimator_status.publish(s);
    EXPECT_TRUE(watch.fresh(topics));
    EXPECT_FALSE(watch.fresh(topics));

    const sitl::HorizonEstimate h = sitl::horizon_estimate(topics.estimator_status.latest());
    EXPECT_EQ(h.time_us, 120000u);
    EXPECT_DOUBLE_EQ(h.velocity_ned.x(), 0.25);
    // xx, xy, xz, yy, yz, zz
    EXPECT_DOUBLE_EQ(h.cov_position(0, 1), 2.0);
    EXPECT_DOUBLE_EQ(h.cov_position(1, 0), 2.0);
    EXPECT_DOUBLE_EQ(h.cov_position(2, 0), 3.0);
    EXPECT_DOUBLE_EQ(h.cov_position(1, 1), 4.0);
    EXPECT_DOUBLE_EQ(h.cov_position(2, 1), 5.0);
    EXPECT_DOUBLE_EQ(h.cov_position(2, 2), 6.0);
}
