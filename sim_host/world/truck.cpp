#include "sim_host/world/truck.hpp"

#include <algorithm>
#include <cmath>

namespace sim {

SmoothVariation::SmoothVariation(Rng& rng, double typical_period) {
    double total = 0;
    for (size_t k = 0; k < weight_.size(); ++k) {
        weight_[k] = rng.uniform(0.5, 1.0);
        omega_[k] = 2.0 * M_PI / (typical_period * rng.uniform(0.5, 2.0));
        phase_[k] = rng.uniform(0.0, 2.0 * M_PI);
        total += weight_[k];
    }
    for (double& w : weight_) w /= total;  // weights sum to 1: |value| <= 1
    for (size_t k = 0; k < weight_.size(); ++k) {
        cos_phase_[k] = std::cos(phase_[k]);
        term_[k] = AnchoredSine(omega_[k], phase_[k]);
        weight_omega_[k] = weight_[k] * omega_[k];
        weight_per_omega_[k] = weight_[k] / omega_[k];
    }
}

double SmoothVariation::value(double x) const {
    double v = 0;
    for (size_t k = 0; k < weight_.size(); ++k) v += weight_[k] * std::sin(omega_[k] * x + phase_[k]);
    return v;
}

double SmoothVariation::integral(double x) const {
    double v = 0;
    for (size_t k = 0; k < weight_.size(); ++k)
        v += weight_[k] * (cos_phase_[k] - std::cos(omega_[k] * x + phase_[k])) / omega_[k];
    return v;
}

double SmoothVariation::derivative(double x) const {
    double v = 0;
    for (size_t k = 0; k < weight_.size(); ++k)
        v += weight_[k] * omega_[k] * std::cos(omega_[k] * x + phase_[k]);
    return v;
}

Truck::Truck(World& world, const TruckConfig& config, Rng& rng)
    : config_(config),
      road_(config.start_north_m, config.start_east_m, config.road_radius_m),
      speed_(rng, config.speed_period_s),
      lateral_(rng, config.lateral_period_m),
      lateral_at_start_(lateral_.value(0.0)) {
    body_ = dBodyCreate(world.ode_world());
    dBodySetKinematic(body_);
    world.add_posed_kinematic(body_);  // place_body sets its whole state whenever it is placed
    const Vec3& bed = config_.bed_size_m;
    const Vec3& cab = config_.cab_size_m;
    const double bed_bottom = config_.bed_top_m - bed.z();
    bed_ = dCreateBox(world.space(), bed.x(), bed.y(), bed.z());
    dGeomSetBody(bed_, body_);
    dGeomSetOffsetPosition(bed_, 0, 0, config_.bed_top_m - 0.5 * bed.z());  // body FLU
    World::tag(bed_, BodyKind::TruckBed);
    cab_ = dCreateBox(world.space(), cab.x(), cab.y(), cab.z());
    dGeomSetBody(cab_, body_);
    dGeomSetOffsetPosition(cab_, 0.5 * (bed.x() + cab.x()), 0, bed_bottom + 0.5 * cab.z());
    World::tag(cab_, BodyKind::TruckCab);
    before_step(0.0, world.dt());
}

Truck::~Truck() {
    dGeomDestroy(bed_);
    dGeomDestroy(cab_);
    dBodyDestroy(body_);
}

void SmoothVariation::anchored_value_and_derivative(double x, double& value, double& derivative) const {
    value = derivative = 0;
    for (size_t k = 0; k < weight_.size(); ++k) {
        double s = 0, c = 1;
        term_[k].at(x, s, c);
        value += weight_[k] * s;
        derivative += weight_omega_[k] * c;
    }
}

double SmoothVariation::anchored_integral(double x) const {
    double v = 0;
    for (size_t k = 0; k < weight_.size(); ++k) {
        double s = 0, c = 1;
        term_[k].at(x, s, c);
        v += weight_per_omega_[k] * (cos_phase_[k] - c);
    }
    return v;
}

TruckState Truck::pose_at(double t) const {
    TruckState s;
    const double v0 = config_.speed_m_s;
    const double a = config_.speed_variation;
    // Travelled distance: integral of v0 (1 + a f(t)).
    const double travelled = v0 * (t + a * speed_.anchored_integral(t));
    // The lateral bias is a function of distance, not time: a parked truck stays put, and the
    // bias swings at a rate proportional to speed. It starts at zero so the truck starts on the
    // road's centre line.
    const double half = 0.5 * config_.lateral_max_m;
    double bias = 0, bias_rate = 0;
    lateral_.anchored_value_and_derivative(travelled, bias, bias_rate);
    const double lateral = half * (bias - lateral_at_start_);
    const double slope = half * bias_rate;  // d lateral / d s
    const FigureEightRoad::Point p = road_.at(config_.start_s_m + travelled);
    const Vec3 right(p.right_north, p.right_east, 0.0);
    s.position_ned = Vec3(p.north_m, p.east_m, 0.0) + lateral * right;
    s.yaw_rad = p.heading_rad + std::atan(slope);
    s.bed_top_centre_ned = s.position_ned + Vec3(0, 0, -config_.bed_top_m);
    s.road_s_m = config_.start_s_m + travelled;
    s.lateral_m = lateral;
    return s;
}

void Truck::before_step(double t, double dt) {
    advance(t, dt);
    place_body();
}

void Truck::advance(double t, double dt) {
    t_ = t;
    dt_ = dt;
    stale_ = true;
}

void Truck::settle() const {
    const double t = t_;
    const double dt = dt_;
    stale_ = false;
    state_t_ = t;
    TruckState now = t == next_t_ ? next_ : pose_at(t);
    next_t_ = t + dt;
    next_ = pose_at(next_t_);
    const TruckState& next = next_;
    now.velocity_ned = (next.position_ned - now.position_ned) / dt;
    // The turn of one step, well under half a turn: wrapped by hand (std::remainder is a call).
    double turn = next.yaw_rad - now.yaw_rad;
    if (turn > M_PI) turn -= 2.0 * M_PI;
    if (turn < -M_PI) turn += 2.0 * M_PI;
    now.yaw_rate_rad_s = turn / dt;
    state_ = now;
}

void Truck::place_body() {
    if (!placed_) {
        dGeomEnable(bed_);
        dGeomEnable(cab_);
        placed_ = true;
    }
    const TruckState& now = state();
    const Vec3 p = ned_to_enu(now.position_ned);
    dBodySetPosition(body_, p.x(), p.y(), p.z());
    dBodySetRotation(body_, ode_rotation_of_yaw(now.yaw_rad).data());
    const Vec3 v = ned_to_enu(now.velocity_ned);
    dBodySetLinearVel(body_, v.x(), v.y(), v.z());
    dBodySetAngularVel(body_, 0, 0, -now.yaw_rate_rad_s);  // NED yaw is about -z in ENU
}

void Truck::withdraw_body() {
    if (!placed_) return;
    dGeomDisable(bed_);
    dGeomDisable(cab_);
    placed_ = false;
}

double SmoothVariation::max_omega() const { return *std::max_element(omega_.begin(), omega_.end()); }

double Truck::max_speed_m_s() const {
    // Of the road point under the bed's centre. Along the road v0 (1 + a f) with |f| <= 1 per
    // unit of time; per unit of distance the lateral offset half (bias - bias at start) swings at
    // most half * max omega, and, at most 2 half off the centre line, turns with the road's
    // heading at 1 / radius.
    const double along = std::fabs(config_.speed_m_s) * (1.0 + std::fabs(config_.speed_variation));
    const double half = 0.5 * std::fabs(config_.lateral_max_m);
    const double turn = config_.road_radius_m > 0 ? 1.0 / config_.road_radius_m : 0.0;
    return along * (1.0 + half * lateral_.max_omega() + 2.0 * half * turn);
}

double Truck::bounding_radius_m() const {
    const Vec3& bed = config_.bed_size_m;
    const Vec3& cab = config_.cab_size_m;
    const double bed_bottom = config_.bed_top_m - bed.z();
    const double ahead = 0.5 * bed.x() + cab.x();
    const double side = 0.5 * std::max(bed.y(), cab.y());
    const double up = std::max({std::fabs(config_.bed_top_m), std::fabs(bed_bottom), std::fabs(bed_bottom + cab.z())});
    return Vec3(ahead, side, up).norm();
}

}  // namespace sim
