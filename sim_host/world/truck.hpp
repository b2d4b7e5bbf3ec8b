#pragma once
#include <array>

#include <ode/ode.h>

#include "sim_host/world/anchored_sine.hpp"
#include "sim_host/world/figure_eight.hpp"
#include "sim_host/world/frames.hpp"
#include "sim_host/world/rng.hpp"
#include "sim_host/world/world.hpp"
#include "sim_host/world/profiled.hpp"

namespace sim {

struct TruckConfig {
    double start_north_m = 0.0;  // start point of the road (its loop A's west point)
    double start_east_m = -50.0;
    double start_s_m = 0.0;  // where on the road the truck starts, arc length
    double road_radius_m = 50.0;
    double speed_m_s = 2.0;           // nominal speed; 0 parks the truck at its start
    double speed_variation = 0.25;    // speed stays within nominal * (1 +- this)
    double speed_period_s = 40.0;     // typical period of the speed variation
    double lateral_max_m = 1.0;       // lateral bias from the road centre line stays within this
    double lateral_period_m = 120.0;  // typical distance over which the lateral bias swings
    Vec3 bed_size_m{3.0, 2.0, 0.7};   // length, width, thickness of the cargo bed
    double bed_top_m = 1.0;           // height of the bed's top face above the road
    Vec3 cab_size_m{1.5, 2.0, 1.9};   // in front of the bed, standing on the bed's underside
};

// A sum of three sinusoids with random weights, frequencies and phases, scaled so that it never
// leaves [-1, 1]. Smooth (so the truck has no jerk spikes) and exactly integrable.
class SmoothVariation {
public:
    SmoothVariation(Rng& rng, double typical_period);
    double value(double x) const;
    double integral(double x) const;  // from 0 to x
    double derivative(double x) const;
    // value(x) and derivative(x), and integral(x), from each term's AnchoredSine (to within a
    // few units in the last place): the truck asks for them every step, at a time or distance
    // a step on from the last.
    void anchored_value_and_derivative(double x, double& value, double& derivative) const;
    double anchored_integral(double x) const;
    double max_omega() const;  // of its three terms: |derivative| never exceeds it

private:
    std::array<double, 3> weight_{};
    std::array<double, 3> omega_{};
    std::array<double, 3> phase_{};
    std::array<double, 3> cos_phase_{};  // the integral's constant terms, once
    std::array<AnchoredSine, 3> term_{};
    std::array<double, 3> weight_omega_{};      // weight times omega: the derivative's
    std::array<double, 3> weight_per_omega_{};  // weight over omega: the integral's
};

struct TruckState {
    Vec3 position_ned = Vec3::Zero();        // road-level point under the bed's centre
    Vec3 bed_top_centre_ned = Vec3::Zero();  // where the drone lands
    Vec3 velocity_ned = Vec3::Zero();
    double yaw_rad = 0;  // NED heading of the truck's nose
    double yaw_rate_rad_s = 0;
    double road_s_m = 0;   // arc length along the road
    double lateral_m = 0;  // offset to the right of the centre line
};

// The truck is kinematic: its motion is a function of time, imposed on an ODE kinematic body.
// Each step the body is put at the pose of time t with the velocity that carries it to the pose
// of t + dt, so contact friction sees the real bed velocity and carries a landed drone along.
class Truck {
public:
    Truck(World& world, const TruckConfig& config, Rng& rng);
    ~Truck();
    Truck(const Truck&) = delete;
    Truck& operator=(const Truck&) = delete;

    // Pose of time t (velocity fields left zero).
    TruckState pose_at(double t) const;
    // Before World::step at time t: advance(t, dt), then place_body().
    void before_step(double t, double dt);
    // The state of time t, with the velocity that carries it to the pose of t + dt: worked out
    // when first asked for (state(), place_body()), since most steps nobody asks.
    void advance(double t, double dt);
    // The ODE body at the state's pose and velocity, its geometries enabled.
    SIM_PROFILED void place_body();
    // The geometries disabled, so nothing collides with or echoes off them, and the body left
    // where it is: for while nothing can reach the truck (place_body() brings it back exactly
    // as if it had been placed all along, since every step sets its whole state).
    void withdraw_body();
    bool body_placed() const { return placed_; }
    // The largest distance from the road point under the bed's centre to a point of the bed or
    // the cab.
    double bounding_radius_m() const;
    const TruckState& state() const {
        if (stale_) settle();
        return state_;
    }
    // The last state worked out and its time, without working out the current one.
    const TruckState& settled_state() const { return state_; }
    double settled_time_s() const { return state_t_; }
    double time_s() const { return t_; }
    // No point of the truck moves faster (road speed, the lateral bias's swing, its turn).
    double max_speed_m_s() const;
    const FigureEightRoad& road() const { return road_; }
    const TruckConfig& config() const { return config_; }
    dGeomID bed_geom() const { return bed_; }
    dGeomID cab_geom() const { return cab_; }

private:
    TruckConfig config_;
    FigureEightRoad road_;
    SmoothVariation speed_;
    SmoothVariation lateral_;
    double lateral_at_start_;  // lateral_.value(0), which pose_at takes off every pose
    // The pose settle() computed for t + dt last time: most steps start exactly there (the
    // step time is whole microseconds, so t + dt is the next step's time two times in three), and
    // the same time gives the same pose, so it is taken instead of computed again.
    SIM_PROFILED void settle() const;
    double t_ = 0;   // of the last advance()
    double dt_ = 0;  // of the last advance()
    mutable bool stale_ = false;
    mutable double state_t_ = 0;
    mutable double next_t_ = -1;
    mutable TruckState next_{};
    dBodyID body_ = nullptr;
    dGeomID bed_ = nullptr;
    dGeomID cab_ = nullptr;
    bool placed_ = true;
    mutable TruckState state_;
};

}  // namespace sim
