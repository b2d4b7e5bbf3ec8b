#include "sim_host/world/simulation.hpp"

#include <stdexcept>

namespace sim {

const SimConfig& Simulation::checked(const SimConfig& config) {
    const std::string why = validate(config);
    if (!why.empty()) throw std::invalid_argument("simulator configuration: " + why);
    return config;
}

// Members are built in declaration order, and with them the random draws: platform (height,
// north, east), truck (speed and lateral variations), IMU biases (the magnetometer draws
// nothing at start: its hard iron is a parameter; the turbulence draws its first state at its first
// step, and only when it is on). Changing that order changes every seed's world.
Simulation::Simulation(const SimConfig& config, uint64_t seed)
    : config_(checked(config)),
      rng_(seed),
      world_(config_.world),
      quad_(world_, config_.vehicle),
      platform_(world_, config_.platform, rng_),
      truck_(world_, config_.truck, rng_),
      imu_(config_.imu, rng_),
      fix_(config_.position_fix, rng_),
      sonar_(config_.sonar, rng_),
      camera_(config_.camera, rng_),
      gimbal_(config_.gimbal),
      mag_(config_.magnetometer, rng_),
      turbulence_(config_.wind.turbulence_w20_m_s, rng_),
      battery_(config_.battery),
      baro_(config_.baro, seed) {
    sonar_.add_target(world_.ground());
    sonar_.add_target(platform_.geom());
    sonar_.add_target(truck_.bed_geom());
    sonar_.add_target(truck_.cab_geom());
    // 5 m to spare: what the vehicle can cover in one step at any speed it reaches.
    truck_reach_m_ = truck_.bounding_radius_m() + 0.5 * config_.vehicle.box_size_m.norm() + sonar_.reach_m() + 5.0;
    VehicleState start;
    start.position_ned = Vec3(config_.start.north_m, config_.start.east_m,
                              -(config_.start.altitude_m + 0.5 * config_.vehicle.box_size_m.z()));
    start.attitude = rotation_from_euler(0, 0, config_.start.yaw_rad);
    quad_.reset(start, config_.start.throttle);
    quad_.set_wind(config_.wind.velocity_ned());
}

Vec3 Simulation::vehicle_specific_force_frd() const {
    const Vec3 gravity(0, 0, world_.gravity());
    return quad_.state().attitude.transpose() * (quad_.acceleration_ned() - gravity);
}

VehicleContact Simulation::vehicle_contact() const {
    VehicleContact c;
    c.ground = world_.touching(BodyKind::Vehicle, BodyKind::Ground);
    c.platform = world_.touching(BodyKind::Vehicle, BodyKind::Platform);
    c.truck_bed = world_.touching(BodyKind::Vehicle, BodyKind::TruckBed);
    c.truck_cab = world_.touching(BodyKind::Vehicle, BodyKind::TruckCab);
    return c;
}

// Faults that act on the vehicle: nothing happens (and nothing is drawn) unless one is set.
void Simulation::apply_faults(double dt) {
    if (config_.wind.turbulence_w20_m_s > 0.0) {
        const VehicleState v = quad_.state();
        const Vec3 mean = config_.wind.velocity_ned();
        const double height_m = -v.position_ned.z() - 0.5 * config_.vehicle.box_size_m.z();
        const double airspeed = (v.velocity_ned - mean).norm();
        gust_ned_ = DrydenTurbulence::to_ned(turbulence_.step(dt, height_m, airspeed), mean);
        quad_.set_wind(mean + gust_ned_);
    }
    const RotorFault& rotor = config_.vehicle.rotor_fault;
    if (rotor.window.planned())
        quad_.set_thrust_fraction(rotor.rotor - 1, rotor.window.active(time_s()) ? rotor.fraction : 1.0);
    // A flat battery: the ESCs' low-voltage cut-off has stopped every motor.
    if (battery_.cut_off())
        for (int i = 0; i < Quadrotor::kRotors; ++i) quad_.set_thrust_fraction(i, 0.0);
}

void Simulation::place_truck_if_near(const Vec3& vehicle_ned) {
    // Far from where the truck last was by more than it can have driven since, it is out of
    // reach without working out where it is now (most steps nobody asks: see Truck::advance).
    const double since_s = truck_.time_s() - truck_.settled_time_s();
    if ((truck_.settled_state().position_ned - vehicle_ned).norm() - truck_.max_speed_m_s() * since_s >= truck_reach_m_) {
        truck_.withdraw_body();
        return;
    }
    if ((truck_.state().position_ned - vehicle_ned).norm() < truck_reach_m_)
        truck_.place_body();
    else
        truck_.withdraw_body();
}

void Simulation::step() {
    const double dt = world_.dt();
    imu_out_.fresh = fix_out_.fresh = sonar_out_.fresh = camera_out_.fresh = mag_out_.fresh = battery_out_.fresh = baro_out_.fresh =
        false;

    gimbal_.step(dt, time_s());
    apply_faults(dt);
    quad_.apply_forces(dt);
    world_.step();
    quad_.after_step(dt);
    // The truck is moved to the pose of the new time, with the velocity for the next step. Its
    // ODE body only when the vehicle could touch it or hear it before the next step: placing it
    // (the rotation's re-orthonormalisation, both boxes' bounds) was a third of the truck's cost.
    const VehicleState v = quad_.state();
    truck_.advance(time_s(), dt);
    place_truck_if_near(v.position_ned);

    const uint64_t now = time_us();
    if (!v.position_ned.allFinite() || !v.velocity_ned.allFinite() ||
        !v.angular_velocity_frd.allFinite() || v.position_ned.norm() > 1e5)
        diverged_ = true;
    if (imu_.step(now, vehicle_specific_force_frd(), v.angular_velocity_frd, imu_out_.sample)) {
        imu_out_.fresh = true;
        ++imu_out_.count;
    }
    if (fix_.step(now, v.position_ned, v.velocity_ned, fix_out_.sample)) {
        fix_out_.fresh = true;
        ++fix_out_.count;
    }
    if (sonar_.step(now, v, sonar_out_.sample)) {
        sonar_out_.fresh = true;
        ++sonar_out_.count;
    }
    // The truck's state is worked out only for a capture (the model ignores it otherwise).
    const Vec3 target_ned = camera_.capture_due(now) ? truck_.state().bed_top_centre_ned : Vec3::Zero();
    if (camera_.step(now, v.position_ned, v.attitude, gimbal_.pitch(), gimbal_.yaw(), target_ned,
                     camera_out_.sample)) {
        camera_out_.fresh = true;
        ++camera_out_.count;
    }
    // Height of the airframe's underside above the ground plane, as SIM_HOME_ALT counts it.
    const double height_m = -v.position_ned.z() - 0.5 * config_.vehicle.box_size_m.z();
    if (mag_.step(now, v.attitude, height_m, mag_out_.sample)) {
        mag_out_.fresh = true;
        ++mag_out_.count;
    }
    double thrust[Quadrotor::kRotors];
    for (int i = 0; i < Quadrotor::kRotors; ++i) thrust[i] = quad_.rotor_thrust(i);
    if (battery_.step(now, dt, thrust, battery_out_.sample)) {
        battery_out_.fresh = true;
        ++battery_out_.count;
    }
    // The barometer's port at the airframe's underside, the height SIM_BARO_ALT0 is added to.
    if (baro_.step(now, height_m, baro_out_.sample)) {
        baro_out_.fresh = true;
        ++baro_out_.count;
    }
}

}  // namespace sim
