// The timed magnetic disturbance: its field adds to the reading in its window only.
#include <cmath>

#include <gtest/gtest.h>

#include "sim_host/world/magnetometer_model.hpp"

namespace {

TEST(SimMagnetometerEvent, AddsItsFieldInTheWindowOnly) {
    sim::MagnetometerConfig c;
    c.event = {2.0, 3.0};
    c.event_gauss = 0.3;
    c.event_azimuth_deg = 90.0;  // towards the east
    sim::Rng rng(1);
    const sim::MagnetometerModel mag(c, rng);
    const sim::Mat3 level = sim::Mat3::Identity();
    const sim::Vec3 calm = mag.ideal(level, 10.0);
    EXPECT_LT((mag.ideal(level, 10.0, 1.999) - calm).norm(), 1e-15);
    const sim::Vec3 during = mag.ideal(level, 10.0, 2.5) - calm;
    EXPECT_NEAR(during.x(), 0.0, 1e-12);
    EXPECT_NEAR(during.y(), 0.3, 1e-12);  // body y is east when level, heading north
    EXPECT_NEAR(during.z(), 0.0, 1e-12);
    EXPECT_LT((mag.ideal(level, 10.0, 5.0) - calm).norm(), 1e-15);
    // Heading east, the east field is straight ahead (body +x).
    const sim::Mat3 east = sim::rotation_from_euler(0, 0, M_PI / 2);
    EXPECT_NEAR((mag.ideal(east, 10.0, 2.5) - mag.ideal(east, 10.0)).x(), 0.3, 1e-12);
}

}  // namespace
