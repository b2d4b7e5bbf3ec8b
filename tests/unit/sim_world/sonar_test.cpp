#include <cmath>

#include <gtest/gtest.h>

#include "sim_host/world/simulation.hpp"

namespace {

using sim::Vec3;

// A noise-free world with the platform at a known place: centre (0, 100), 1 m high, 2 m top.
sim::SimConfig quiet_config() {
    sim::SimConfig c;
    c.sonar.noise_m = 0;
    c.platform.region_size_m = 0;
    c.platform.height_min_m = c.platform.height_max_m = 1.0;
    c.truck.speed_m_s = 0;  // parked at (0, -50), far from everything here
    return c;
}

// A vehicle state whose sonar apex (mount point) is at the given NED point.
sim::VehicleState apex_at(const sim::SimConfig& c, const Vec3& apex_ned, double roll = 0) {
    sim::VehicleState s;
    s.attitude = sim::rotation_from_euler(roll, 0, 0);
    s.position_ned = apex_ned - s.attitude * c.sonar.mount_frd_m;
    return s;
}

TEST(SimSonar, ReadsHeightOverFlatGround) {
    const auto c = quiet_config();
    sim::Simulation sim(c, 1);
    for (double h : {0.5, 1.0, 2.5, 4.9}) {
        EXPECT_NEAR(sim.sonar_model().cast(apex_at(c, Vec3(10, 10, -h))), h, 1e-9) << h;
    }
}

TEST(SimSonar, TiltedByTheHalfAngleReadsHeightTimesCosine) {
    // Rolled by exactly the cone's half-angle, the outer ray on the low side points straight
    // down: its echo, at the height h, projects on the tilted axis as h cos(angle).
    const auto c = quiet_config();
    sim::Simulation sim(c, 1);
    const double half = sim.sonar_model().half_angle_rad();
    EXPECT_NEAR(half, std::atan(1.34 / 5.0), 1e-12);
    EXPECT_NEAR(sim.sonar_model().cast(apex_at(c, Vec3(10, 10, -3.0), half)), 3.0 * std::cos(half),
                1e-9);
}

TEST(SimSonar, StepOverThePlatformEdge) {
    const auto c = quiet_config();
    sim::Simulation sim(c, 1);
    const double H = 3.0;        // apex above the ground
    const double top = H - 1.0;  // apex above the platform top
    const double tan_half = 1.34 / 5.0;
    const double edge_north = -1.0;   // the platform spans north -1 .. 1 at east 100
    auto read_at = [&](double gap) {  // gap: horizontal distance south of the edge
        return sim.sonar_model().cast(apex_at(c, Vec3(edge_north - gap, 100, -H)));
    };
    EXPECT_NEAR(read_at(-1.0), top, 1e-9);                  // over the top
    EXPECT_NEAR(read_at(0.9 * top * tan_half), top, 1e-9);  // the outer ray reaches the top face
    // Between: the outer ray meets the platform's side at depth gap / tan(half).
    const double gap = 0.5 * (top + H) * tan_half;
    EXPECT_NEAR(read_at(gap), gap / tan_half, 1e-9);
    EXPECT_NEAR(read_at(1.1 * H * tan_half), H, 1e-9);  // the cone misses the platform
}

TEST(SimSonar, SeesTheTruckBedAndItsCab) {
    const auto c = quiet_config();  // truck parked at (0, -50), heading about north
    sim::Simulation sim(c, 1);
    const Vec3 bed = sim.truck().bed_top_centre_ned;
    EXPECT_NEAR(sim.sonar_model().cast(apex_at(c, bed + Vec3(0, 0, -3.0))), 3.0, 1e-6);
    // Over the cab (1.5 m ahead of the bed's front edge, its top 2.2 m above the road) the
    // echo comes from the cab roof: 1.2 m closer than the bed.
    const double yaw = sim.truck().yaw_rad;
    const Vec3 ahead(std::cos(yaw), std::sin(yaw), 0);
    const Vec3 over_cab = bed + 2.25 * ahead + Vec3(0, 0, -3.0);
    EXPECT_NEAR(sim.sonar_model().cast(apex_at(c, over_cab)), 3.0 - 1.2, 1e-6);
}

TEST(SimSonar, DeadZonesAreInvalid) {
    auto c = quiet_config();
    c.sonar.rate_hz = 500;  // one reading every step
    sim::Simulation sim(c, 1);
    auto reading_at_apex_height = [&](double h) {
        sim.reset_vehicle(apex_at(c, Vec3(10, 10, -h)), 0.0);
        sim.step();
        EXPECT_TRUE(sim.sonar().fresh);
        return sim.sonar().sample;
    };
    auto r = reading_at_apex_height(6.0);  // above the maximum
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(r.distance_m, 0.0f);
    EXPECT_FLOAT_EQ(r.max_range_m, 5.0f);
    r = reading_at_apex_height(4.5);
    EXPECT_TRUE(r.valid);
    EXPECT_NEAR(r.distance_m, 4.5, 0.01);  // one step of fall
    r = reading_at_apex_height(0.01);      // below the minimum
    EXPECT_FALSE(r.valid);
    EXPECT_FLOAT_EQ(r.min_range_m, 0.02f);
    // Standing on the ground the apex (the airframe's underside) is in the lower dead zone.
    sim::SimConfig landed = quiet_config();
    landed.sonar.rate_hz = 500;
    sim::Simulation on_ground(landed, 1);
    for (int i = 0; i < 50; ++i) on_ground.step();
    EXPECT_FALSE(on_ground.sonar().sample.valid);
}

TEST(SimSonar, RateAndNoise) {
    sim::SimConfig c = quiet_config();
    c.sonar.noise_m = 0.02;
    c.start.altitude_m = 2.0;
    c.start.throttle = 0.0;
    sim::Simulation sim(c, 3);
    // Hold the vehicle still at 2 m (apex height) and collect 1 s of readings.
    const auto hold = apex_at(c, Vec3(0, 0, -2.0));
    double sum = 0, sum2 = 0;
    int n = 0;
    for (int i = 0; i < 500 * 20; ++i) {
        sim.reset_vehicle(hold, 0.0);
        sim.step();
        if (sim.sonar().fresh) {
            const double e = sim.sonar().sample.distance_m - 2.0;
            sum += e;
            sum2 += e * e;
            ++n;
        }
    }
    EXPECT_EQ(n, 1 + 20 * 20);  // the first step, then 20 Hz for 20 s
    EXPECT_NEAR(sum / n, 0.0, 0.004);
    EXPECT_NEAR(std::sqrt(sum2 / n), 0.02, 0.003);
}

}  // namespace
