#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include <ode/ode.h>

#include "sim_host/world/frames.hpp"
#include "sim_host/world/profiled.hpp"

namespace sim {

// What a collision geometry belongs to, so contacts can be reported as "the vehicle touches the
// truck bed" rather than as raw ODE handles.
enum class BodyKind : uint8_t { None = 0,
                                Ground,
                                Platform,
                                TruckBed,
                                TruckCab,
                                Vehicle,
                                Count };

struct ContactConfig {
    double friction = 1.0;   // Coulomb coefficient (ODE friction pyramid, dContactApprox1)
    double soft_erp = 0.2;   // fraction of penetration corrected per step
    double soft_cfm = 1e-5;  // constraint softness, keeps resting contacts stable
    int max_per_pair = 8;    // contact points kept per colliding pair of geoms
};

struct WorldConfig {
    uint32_t step_us = 2000;  // fixed physics step
    double gravity_m_s2 = 9.80665;
    ContactConfig contact;
};

// One contact point of the last step, in local NED.
struct ContactPoint {
    BodyKind a = BodyKind::None;
    BodyKind b = BodyKind::None;
    Vec3 position_ned = Vec3::Zero();
    double depth_m = 0;
};

// The ODE world, its collision space, the ground plane and the contact joints. Other components
// create their bodies and geometries in it and tag each geometry with its BodyKind.
class World {
public:
    explicit World(const WorldConfig& config);
    ~World();
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    dWorldID ode_world() const { return world_; }
    dSpaceID space() const { return space_; }
    dGeomID ground() const { return ground_; }

    static void tag(dGeomID geom, BodyKind kind);
    static BodyKind kind_of(dGeomID geom);
    // A kinematic body whose owner sets its whole pose and velocity before every step (the
    // truck): step() leaves it out of the integration whenever no contact joins it to a moving
    // body, since ODE's integration of it would be overwritten anyway.
    void add_posed_kinematic(dBodyID body);

    // Collides, adds this step's contact joints, integrates one fixed step, and advances time.
    // Forces must be added to the bodies before the call (ODE clears them after integrating).
    SIM_PROFILED void step();

    uint64_t time_us() const { return time_us_; }
    uint32_t step_us() const { return config_.step_us; }
    double dt() const { return config_.step_us * 1e-6; }
    double gravity() const { return config_.gravity_m_s2; }
    uint64_t steps() const { return steps_; }

    // Whether geometries of the two kinds were in contact during the last step.
    bool touching(BodyKind a, BodyKind b) const;
    const std::vector<ContactPoint>& contacts() const { return contacts_; }

    // ODE warnings seen by this process (all worlds): counted, only the first few printed.
    static uint64_t ode_messages();

private:
    static void near_callback(void* data, dGeomID g1, dGeomID g2);
    void collide_pair(dGeomID g1, dGeomID g2);

    WorldConfig config_;
    dWorldID world_ = nullptr;
    dSpaceID space_ = nullptr;
    dJointGroupID contact_group_ = nullptr;
    dGeomID ground_ = nullptr;
    uint64_t time_us_ = 0;
    uint64_t steps_ = 0;
    std::vector<dBodyID> posed_kinematic_;
    std::vector<ContactPoint> contacts_;
    std::array<std::array<bool, static_cast<size_t>(BodyKind::Count)>,
               static_cast<size_t>(BodyKind::Count)>
        touching_{};
};

}  // namespace sim
