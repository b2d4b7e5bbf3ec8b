#pragma once
#include <array>
#include <cstdint>

#include <ode/ode.h>

#include "hal/motors.hpp"
#include "sim_host/world/fault_window.hpp"
#include "sim_host/world/frames.hpp"
#include "sim_host/world/world.hpp"
#include "sim_host/world/profiled.hpp"

namespace sim {

// One rotor losing part of its thrust (a chipped propeller, a weak motor): while the window
// lasts, rotor `rotor` (1-4, as hal/motors.hpp numbers them) gives `fraction` of the thrust (and
// of the drag torque) it would at its speed. Off by default; it draws nothing.
struct RotorFault {
    FaultWindow window{-1.0, 100000.0};
    int rotor = 1;
    double fraction = 0.7;
};

// An Iris-class quad-X. Numbering and spin as in hal/motors.hpp (PX4): 1 front-right CCW,
// 2 rear-left CCW, 3 front-left CW, 4 rear-right CW.
//
// Rotor model: each ESC linearises thrust, so the steady rotor speed is sqrt(throttle) of its
// maximum and the steady thrust is thrust_max_n * throttle. The normalised rotor speed n follows
// its command with a first-order lag; thrust = thrust_max_n * n^2 and the reaction (drag) torque
// = torque_per_thrust_m * thrust, both proportional to speed squared. With the defaults hover
// needs mass * g / (4 * thrust_max_n) = 0.500 throttle.
struct QuadrotorConfig {
    double mass_kg = 1.5;
    double arm_m = 0.25;                               // centre to rotor axis, arms at +-45 deg from forward
    Vec3 inertia_kg_m2{0.029125, 0.029125, 0.055225};  // FRD principal moments (Iris)
    double thrust_max_n = 7.355;                       // per rotor at full throttle
    double motor_tau_s = 0.02;                         // rotor speed first-order time constant
    double torque_per_thrust_m = 0.016;                // rotor drag torque / thrust
    double drag_xy_n_s_m = 0.25;                       // linear body drag, horizontal body axes
    double drag_z_n_s_m = 0.35;                        // linear body drag, body z
    double angular_drag_n_m_s = 0.005;                 // rotor and airframe damping of rotation
    Vec3 box_size_m{0.47, 0.47, 0.11};                 // collision box centred on the body origin
    RotorFault rotor_fault;
};

struct VehicleState {
    Vec3 position_ned = Vec3::Zero();
    Vec3 velocity_ned = Vec3::Zero();
    Mat3 attitude = Mat3::Identity();  // R_ned_frd
    Vec3 angular_velocity_frd = Vec3::Zero();
};

class Quadrotor {
public:
    static constexpr int kRotors = hal::MotorCommand::kCount;

    Quadrotor(World& world, const QuadrotorConfig& config);
    ~Quadrotor();
    Quadrotor(const Quadrotor&) = delete;
    Quadrotor& operator=(const Quadrotor&) = delete;

    // Throttles outside 0..1 are clamped, a NaN throttle or a disarmed command gives 0 (each
    // counted in rejected_values()).
    void set_command(const hal::MotorCommand& command);

    // Places the vehicle, with all rotors spinning at the steady speed of the given throttle.
    void reset(const VehicleState& state, double throttle);

    // The air's velocity over the ground (NED) that the drag acts against; zero is still air.
    void set_wind(const Vec3& wind_ned) { wind_ned_ = wind_ned; }
    const Vec3& wind() const { return wind_ned_; }

    // Before World::step: advances the motor lag by one step and adds rotor, drag forces.
    SIM_PROFILED void apply_forces(double dt);
    // The share of its nominal thrust rotor i (0-based) gives: 1 but for a rotor fault.
    void set_thrust_fraction(int i, double fraction) { thrust_fraction_[i] = fraction; }
    double thrust_fraction(int i) const { return thrust_fraction_[i]; }
    // After World::step: updates the acceleration measured over the step.
    SIM_PROFILED void after_step(double dt);

    // The body's state as of the last after_step() or reset(), read from ODE then: the sensors,
    // the forces and the referee ask for it several times a step, and the conversion of ODE's
    // rotation to NED/FRD is a good part of a step's cost.
    const VehicleState& state() const { return state_; }
    // Acceleration over the last step (NED, m/s^2), from the change of velocity: contact forces
    // included, which is what an accelerometer senses.
    const Vec3& acceleration_ned() const { return acceleration_ned_; }
    double rotor_speed(int i) const { return speed_[i]; }  // normalised 0..1
    double rotor_thrust(int i) const;
    const std::array<double, kRotors>& throttle() const { return throttle_; }
    uint32_t rejected_values() const { return rejected_; }

    dBodyID body() const { return body_; }
    dGeomID geom() const { return geom_; }
    const QuadrotorConfig& config() const { return config_; }

    // Rotor positions in body FRD and spin (+1 reaction torque along +z FRD, i.e. CCW rotors).
    Vec3 rotor_position_frd(int i) const;
    static int reaction_sign(int i) { return i < 2 ? +1 : -1; }

private:
    QuadrotorConfig config_;
    dBodyID body_ = nullptr;
    dGeomID geom_ = nullptr;
    std::array<double, kRotors> throttle_{};
    std::array<double, kRotors> speed_{};
    std::array<double, kRotors> thrust_fraction_{1.0, 1.0, 1.0, 1.0};
    Vec3 velocity_before_ = Vec3::Zero();
    Vec3 acceleration_ned_ = Vec3::Zero();
    Vec3 wind_ned_ = Vec3::Zero();
    uint32_t rejected_ = 0;
    VehicleState state_;

    VehicleState read_state() const;
};

}  // namespace sim
