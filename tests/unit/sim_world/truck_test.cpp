#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "sim_host/world/figure_eight.hpp"
#include "sim_host/world/simulation.hpp"

namespace {

using sim::Vec3;

TEST(SimRoad, FigureEightByHand) {
    const sim::FigureEightRoad road(0, -50, 50);
    const double r = 50;
    struct Expect {
        double s, n, e, heading;
    };
    // Loop A is centred on (0, 0), loop B on (0, 100); they touch at (0, 50).
    const Expect expect[] = {
        {0, 0, -50, 0},                        // start, heading north
        {M_PI * r / 2, 50, 0, M_PI / 2},       // north point of A, heading east
        {M_PI * r, 0, 50, M_PI},               // touching point, heading south
        {1.5 * M_PI * r, -50, 100, M_PI / 2},  // south point of B, heading east
        {2 * M_PI * r, 0, 150, 0},             // east point of B, heading north
        {2.5 * M_PI * r, 50, 100, -M_PI / 2},  // north point of B, heading west
        {3 * M_PI * r, 0, 50, M_PI},           // touching point again, heading south
        {3.5 * M_PI * r, -50, 0, -M_PI / 2},   // south point of A, heading west
        {4 * M_PI * r, 0, -50, 0},             // back at the start
    };
    for (const auto& x : expect) {
        const auto p = road.at(x.s);
        EXPECT_NEAR(p.north_m, x.n, 1e-9) << x.s;
        EXPECT_NEAR(p.east_m, x.e, 1e-9) << x.s;
        EXPECT_NEAR(std::remainder(p.heading_rad - x.heading, 2 * M_PI), 0.0, 1e-9) << x.s;
        // right of north is east: the heading turned a quarter clockwise
        EXPECT_NEAR(p.right_north, -std::sin(x.heading), 1e-9) << x.s;
        EXPECT_NEAR(p.right_east, std::cos(x.heading), 1e-9) << x.s;
    }
    EXPECT_NEAR(road.length(), 4 * M_PI * r, 1e-12);
}

TEST(SimRoad, ContinuousHeadingMatchesDirectionOfTravel) {
    const sim::FigureEightRoad road(0, -50, 50);
    const double ds = 0.01;
    for (double s = 0; s < road.length(); s += 0.5) {
        const auto a = road.at(s), b = road.at(s + ds);
        const double travel = std::atan2(b.east_m - a.east_m, b.north_m - a.north_m);
        EXPECT_NEAR(std::remainder(travel - a.heading_rad, 2 * M_PI), 0.0, 2e-4) << s;
        EXPECT_NEAR(std::hypot(b.north_m - a.north_m, b.east_m - a.east_m), ds, 1e-6);
        EXPECT_NEAR(road.distance_to(a.north_m, a.east_m), 0.0, 1e-9);
    }
}

TEST(SimTruck, FollowsTheRoadWithinTheLateralBias) {
    sim::SimConfig c;
    sim::Simulation sim(c, 11);
    const auto& t = c.truck;
    double max_off = 0, min_v = 1e9, max_v = 0, max_lat = 0;
    for (int i = 0; i < 60000; ++i) {  // 120 s
        sim.step();
        const auto& s = sim.truck();
        max_off = std::fmax(max_off, sim.truck_model().road().distance_to(s.position_ned.x(), s.position_ned.y()));
        const double v = s.velocity_ned.norm();
        min_v = std::fmin(min_v, v);
        max_v = std::fmax(max_v, v);
        max_lat = std::fmax(max_lat, std::fabs(s.lateral_m));
        ASSERT_EQ(s.position_ned.z(), 0.0);
    }
    EXPECT_LE(max_off, t.lateral_max_m + 1e-6);
    EXPECT_GT(max_lat, 0.05);  // the bias does move it off the centre line
    // Speed within nominal (1 +- variation); the lateral swing adds a little.
    EXPECT_GT(min_v, t.speed_m_s * (1 - t.speed_variation) - 0.05);
    EXPECT_LT(max_v, t.speed_m_s * (1 + t.speed_variation) + 0.05);
    EXPECT_GT(max_v - min_v, 0.1);  // and it does vary
    // 120 s at 2 m/s nominal: about 240 m along the road.
    EXPECT_NEAR(sim.truck().road_s_m, 240.0, 240.0 * t.speed_variation);
}

// The vehicle put 3 m over the bed, hovering, so the truck's ODE body is in the world.
void hover_over_truck(sim::Simulation& sim) {
    sim::VehicleState over;
    over.position_ned = sim.truck().bed_top_centre_ned + Vec3(0, 0, -3.0);
    sim.reset_vehicle(over, 0.5);
}

TEST(SimTruck, OdeBodyMovesWithTheReportedVelocity) {
    sim::SimConfig c;
    c.truck.speed_m_s = 5;
    sim::Simulation sim(c, 4);
    for (int i = 0; i < 1000; ++i) {
        hover_over_truck(sim);
        sim.step();
    }
    const Vec3 before = sim.truck().position_ned;
    const Vec3 v = sim.truck().velocity_ned;
    const dReal* ode = dGeomGetPosition(sim.truck_model().bed_geom());
    // Bed geometry centre sits bed_top - thickness/2 above the road point.
    EXPECT_NEAR(sim::enu_to_ned(sim::from_ode(ode)).x(), before.x(), 1e-9);
    sim.step();
    EXPECT_NEAR((sim.truck().position_ned - before - v * sim.dt()).norm(), 0.0, 1e-9);
    // Nothing touches it, so ODE does not integrate it (its pose is set every step instead).
    EXPECT_FALSE(dBodyIsEnabled(dGeomGetBody(sim.truck_model().bed_geom())));
}

// Out of the vehicle's and its sonar's reach the truck's body is withdrawn (not placed each
// step); back within reach it is where the truck's state says, and the sonar hears its bed.
TEST(SimTruck, BodyWithdrawnOutOfReachAndPlacedWithin) {
    sim::SimConfig c;
    c.truck.speed_m_s = 5;
    sim::Simulation sim(c, 4);
    for (int i = 0; i < 1000; ++i) sim.step();  // the vehicle at its start, the truck 50 m away
    const dGeomID bed = sim.truck_model().bed_geom();
    EXPECT_FALSE(sim.truck_model().body_placed());
    EXPECT_FALSE(dGeomIsEnabled(bed));
    EXPECT_FALSE(dGeomIsEnabled(sim.truck_model().cab_geom()));
    const Vec3 stale = sim::enu_to_ned(sim::from_ode(dGeomGetPosition(bed)));
    EXPECT_GT((stale - sim.truck().position_ned).norm(), 1.0) << "moved 2 s at 5 m/s since";

    hover_over_truck(sim);
    EXPECT_TRUE(sim.truck_model().body_placed());
    EXPECT_TRUE(dGeomIsEnabled(bed));
    EXPECT_NEAR(sim::enu_to_ned(sim::from_ode(dGeomGetPosition(bed))).x(), sim.truck().position_ned.x(), 1e-9);
    EXPECT_NEAR(sim::enu_to_ned(sim::from_ode(dGeomGetPosition(bed))).y(), sim.truck().position_ned.y(), 1e-9);
    for (int i = 0; i < 100; ++i) {
        hover_over_truck(sim);
        sim.step();
        if (sim.sonar().fresh) break;
    }
    ASSERT_TRUE(sim.sonar().fresh);
    ASSERT_TRUE(sim.sonar().sample.valid);
    // 3 m from the vehicle's centre to the bed's top, less the sonar's mount below the centre;
    // the ground is a metre further.
    EXPECT_NEAR(sim.sonar().sample.distance_m, 3.0 - c.sonar.mount_frd_m.z(), 0.1);
}

// The point the referee scores a landing against, bed_top_centre_ned, is the middle of the bed
// box's top face as ODE has it: the geometry's centre raised by half its thickness, at every
// instant of a drive through a bend (a bed centre off by a fraction of a metre would move every
// cargo-bed offset the campaigns report).
TEST(SimTruck, BedTopCentreIsTheMiddleOfTheBedGeometrysTopFace) {
    sim::SimConfig c;
    c.truck.speed_m_s = 6;
    sim::Simulation sim(c, 5);
    dVector3 lengths;
    dGeomBoxGetLengths(sim.truck_model().bed_geom(), lengths);
    for (int i = 0; i < 5000; ++i) {
        hover_over_truck(sim);
        sim.step();
        if (i % 500 != 0) continue;
        const Vec3 centre = sim::enu_to_ned(sim::from_ode(dGeomGetPosition(sim.truck_model().bed_geom())));
        const Vec3 top = centre + Vec3(0, 0, -0.5 * lengths[2]);  // the truck stays level
        EXPECT_NEAR((sim.truck().bed_top_centre_ned - top).norm(), 0.0, 1e-9) << "step " << i;
    }
}

TEST(SimTruck, SpeedZeroParksAtTheStart) {
    sim::SimConfig c;
    c.truck.speed_m_s = 0;
    c.truck.start_north_m = 7;
    c.truck.start_east_m = -20;
    sim::Simulation sim(c, 9);
    const double yaw = sim.truck().yaw_rad;
    const Vec3 at_start = sim.truck().position_ned;
    // It stands along the road (north), turned at most by the lateral bias's slope.
    EXPECT_LT(std::fabs(yaw), 0.1);
    for (int i = 0; i < 5000; ++i) sim.step();
    const Vec3 parked = sim.truck().position_ned;
    EXPECT_NEAR((parked - Vec3(7, -20, 0)).norm(), 0.0, 1e-12);
    EXPECT_EQ(parked, at_start);
    EXPECT_EQ(sim.truck().velocity_ned, Vec3::Zero());
    EXPECT_EQ(sim.truck().yaw_rad, yaw);
    EXPECT_EQ(sim.truck().yaw_rate_rad_s, 0.0);
}

TEST(SimTruck, CarriesALandedDrone) {
    sim::SimConfig c;
    c.truck.speed_m_s = 3;
    sim::Simulation sim(c, 21);
    const auto& bed = sim.truck().bed_top_centre_ned;
    sim::VehicleState on_bed;
    on_bed.position_ned = bed + Vec3(0, 0, -0.5 * c.vehicle.box_size_m.z() - 0.01);
    on_bed.attitude = sim::rotation_from_euler(0, 0, sim.truck().yaw_rad);
    on_bed.velocity_ned = sim.truck().velocity_ned;
    sim.reset_vehicle(on_bed, 0.0);
    const double start_yaw = sim.truck().yaw_rad;
    auto offset_in_truck = [&] {
        const auto& t = sim.truck();
        const Vec3 d = sim.vehicle().position_ned - t.bed_top_centre_ned;
        return sim::Vec3(sim::rotation_from_euler(0, 0, t.yaw_rad).transpose() * d);
    };
    for (int i = 0; i < 500; ++i) sim.step();  // settle
    const Vec3 settled = offset_in_truck();
    const Vec3 start = sim.vehicle().position_ned;
    for (int i = 0; i < 15000; ++i) {  // 30 s, through a part of the loop
        sim.step();
        ASSERT_TRUE(sim.vehicle_contact().truck_bed) << i;
        ASSERT_FALSE(sim.vehicle_contact().ground);
        // In contact, the truck's body is part of the step, so the contact sees its motion.
        ASSERT_TRUE(dBodyIsEnabled(dGeomGetBody(sim.truck_model().bed_geom()))) << i;
    }
    EXPECT_LT((offset_in_truck() - settled).norm(), 0.05);
    EXPECT_GT((sim.vehicle().position_ned - start).norm(), 50.0);
    // The drone turned with the truck.
    const double drone_yaw = std::atan2(sim.vehicle().attitude(1, 0), sim.vehicle().attitude(0, 0));
    EXPECT_GT(std::fabs(sim.truck().yaw_rad - start_yaw), 0.5);
    EXPECT_NEAR(std::remainder(drone_yaw - sim.truck().yaw_rad, 2 * M_PI), 0.0, 0.02);
}

// The bound the simulation uses to leave the truck's state unasked: no step of a fast, swerving
// truck (short lateral period, wide bias, large speed variation) moves it faster.
TEST(SimTruck, NeverFasterThanItsSpeedBound) {
    sim::World world(sim::WorldConfig{});
    sim::TruckConfig c;
    c.speed_m_s = 12;
    c.speed_variation = 0.5;
    c.lateral_max_m = 3;
    c.lateral_period_m = 20;
    sim::Rng rng(7);
    sim::Truck truck(world, c, rng);
    const double bound = truck.max_speed_m_s();
    EXPECT_GE(bound, 12 * 1.5);
    double fastest = 0;
    sim::Vec3 last = truck.pose_at(0).position_ned;
    for (int k = 1; k <= 60000; ++k) {  // 120 s: round the figure eight
        const sim::Vec3 p = truck.pose_at(k * 0.002).position_ned;
        fastest = std::max(fastest, (p - last).norm() / 0.002);
        last = p;
    }
    EXPECT_LE(fastest, bound);
    EXPECT_GT(fastest, 0.8 * 12 * 1.5) << "the case drives near its top speed";
}

}  // namespace
