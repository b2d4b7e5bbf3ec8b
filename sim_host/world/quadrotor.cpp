#include "sim_host/world/quadrotor.hpp"

#include <cmath>

namespace sim {

Quadrotor::Quadrotor(World& world, const QuadrotorConfig& config) : config_(config) {
    body_ = dBodyCreate(world.ode_world());
    dMass mass;
    // FLU and FRD share the x axis and flip y and z: principal moments stay the same.
    dMassSetParameters(&mass, config_.mass_kg, 0, 0, 0, config_.inertia_kg_m2.x(),
                       config_.inertia_kg_m2.y(), config_.inertia_kg_m2.z(), 0, 0, 0);
    dBodySetMass(body_, &mass);
    dBodySetGyroscopicMode(body_, 1);
    geom_ = dCreateBox(world.space(), config_.box_size_m.x(), config_.box_size_m.y(),
                       config_.box_size_m.z());
    dGeomSetBody(geom_, body_);
    World::tag(geom_, BodyKind::Vehicle);
    VehicleState resting;
    resting.position_ned = Vec3(0, 0, -0.5 * config_.box_size_m.z());
    reset(resting, 0.0);
}

Quadrotor::~Quadrotor() {
    dGeomDestroy(geom_);
    dBodyDestroy(body_);
}

void Quadrotor::set_command(const hal::MotorCommand& command) {
    for (int i = 0; i < kRotors; ++i) {
        double t = command.throttle[i];
        if (!command.armed) {
            t = 0.0;
        } else if (std::isnan(t)) {
            ++rejected_;
            t = 0.0;
        } else if (t < 0.0 || t > 1.0) {
            ++rejected_;
            t = t < 0.0 ? 0.0 : 1.0;
        }
        throttle_[i] = t;
    }
}

void Quadrotor::reset(const VehicleState& s, double throttle) {
    const Vec3 p = ned_to_enu(s.position_ned);
    const Vec3 v = ned_to_enu(s.velocity_ned);
    dBodySetPosition(body_, p.x(), p.y(), p.z());
    dBodySetLinearVel(body_, v.x(), v.y(), v.z());
    dMatrix3 r;
    const Mat3 r_enu_flu = enu_flu_from_ned_frd(s.attitude);
    to_ode_rotation(r_enu_flu, r);
    dBodySetRotation(body_, r);
    const Vec3 w = r_enu_flu * frd_to_flu(s.angular_velocity_frd);  // world-frame rate for ODE
    dBodySetAngularVel(body_, w.x(), w.y(), w.z());
    const double t = throttle < 0.0 ? 0.0 : (throttle > 1.0 ? 1.0 : throttle);
    throttle_.fill(t);
    speed_.fill(std::sqrt(t));
    velocity_before_ = s.velocity_ned;
    acceleration_ned_.setZero();
    state_ = read_state();
}

Vec3 Quadrotor::rotor_position_frd(int i) const {
    const double c = config_.arm_m * std::sqrt(0.5);
    // 1 front-right, 2 rear-left, 3 front-left, 4 rear-right (0-based here).
    static constexpr int kSignX[kRotors] = {+1, -1, +1, -1};
    static constexpr int kSignY[kRotors] = {+1, -1, -1, +1};
    return Vec3(kSignX[i] * c, kSignY[i] * c, 0.0);
}

double Quadrotor::rotor_thrust(int i) const {
    // Multiplied first: times 1 is exact, so the nominal thrust is the same number it was.
    return config_.thrust_max_n * thrust_fraction_[i] * speed_[i] * speed_[i];
}

void Quadrotor::apply_forces(double dt) {
    // Exact discretisation of the first-order lag: the step response reaches 1 - 1/e at tau.
    const double alpha = 1.0 - std::exp(-dt / config_.motor_tau_s);
    Vec3 force_frd = Vec3::Zero();
    Vec3 torque_frd = Vec3::Zero();
    for (int i = 0; i < kRotors; ++i) {
        speed_[i] += alpha * (std::sqrt(throttle_[i]) - speed_[i]);
        const double thrust = rotor_thrust(i);
        const Vec3 f(0, 0, -thrust);  // rotors push along -z FRD (up)
        force_frd += f;
        torque_frd += rotor_position_frd(i).cross(f);
        torque_frd.z() += reaction_sign(i) * config_.torque_per_thrust_m * thrust;
    }
    const VehicleState& s = state_;
    // Drag opposes the motion through the air, not over the ground: in wind the airframe is
    // pushed downwind until the controller tilts against it.
    const Vec3 v_frd = s.attitude.transpose() * (s.velocity_ned - wind_ned_);
    force_frd -= Vec3(config_.drag_xy_n_s_m * v_frd.x(), config_.drag_xy_n_s_m * v_frd.y(),
                      config_.drag_z_n_s_m * v_frd.z());
    torque_frd -= config_.angular_drag_n_m_s * s.angular_velocity_frd;

    const Vec3 f_flu = frd_to_flu(force_frd);
    const Vec3 t_flu = frd_to_flu(torque_frd);
    dBodyAddRelForce(body_, f_flu.x(), f_flu.y(), f_flu.z());
    dBodyAddRelTorque(body_, t_flu.x(), t_flu.y(), t_flu.z());
    velocity_before_ = s.velocity_ned;
}

void Quadrotor::after_step(double dt) {
    state_ = read_state();
    acceleration_ned_ = (state_.velocity_ned - velocity_before_) / dt;
}

VehicleState Quadrotor::read_state() const {
    VehicleState s;
    s.position_ned = enu_to_ned(from_ode(dBodyGetPosition(body_)));
    s.velocity_ned = enu_to_ned(from_ode(dBodyGetLinearVel(body_)));
    const Mat3 r_enu_flu = from_ode_rotation(dBodyGetRotation(body_));
    s.attitude = ned_frd_from_enu_flu(r_enu_flu);
    s.angular_velocity_frd =
        flu_to_frd(r_enu_flu.transpose() * from_ode(dBodyGetAngularVel(body_)));
    return s;
}

}  // namespace sim
