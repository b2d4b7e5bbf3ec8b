#include "sim_host/world/world.hpp"

#include <atomic>
#include <cstdarg>
#include <cstdint>
#include <cstdio>

namespace sim {

namespace {
std::atomic<uint64_t> g_ode_messages{0};

// ODE reports solver trouble (e.g. "LCP internal error" after a violent crash) as messages on
// stderr. They are counted and the first few printed, so a batch run is not flooded.
void on_ode_message(int number, const char* format, va_list args) {
    if (g_ode_messages.fetch_add(1) < 5) {
        std::fprintf(stderr, "ODE message %d: ", number);
        std::vfprintf(stderr, format, args);
        std::fputc('\n', stderr);
    }
}
}  // namespace

uint64_t World::ode_messages() { return g_ode_messages.load(); }

World::World(const WorldConfig& config) : config_(config) {
    // ODE counts its initialisations, so several worlds (one per test) may coexist.
    dInitODE2(0);
    dAllocateODEDataForThread(dAllocateMaskAll);
    dSetMessageHandler(&on_ode_message);
    world_ = dWorldCreate();
    // A simple space tests every pair in insertion order: with a handful of geometries it is as
    // fast as a hash space, and its order never depends on memory addresses, which keeps runs
    // bit-reproducible.
    space_ = dSimpleSpaceCreate(nullptr);
    contact_group_ = dJointGroupCreate(0);
    dWorldSetGravity(world_, 0, 0, -config_.gravity_m_s2);  // ENU: gravity along -z
    dWorldSetAutoDisableFlag(world_, 0);
    // Ground plane z = 0 (ENU), normal up: the solid half-space is below it.
    ground_ = dCreatePlane(space_, 0, 0, 1, 0);
    tag(ground_, BodyKind::Ground);
}

World::~World() {
    dJointGroupDestroy(contact_group_);
    dSpaceDestroy(space_);  // destroys the geometries still in it
    dWorldDestroy(world_);
    dCloseODE();
}

namespace {
// A geometry's user data points at its kind in this table (an integer cast to a pointer would
// hide the kind from the optimiser's alias analysis, and a geometry without data reads None).
constexpr BodyKind kKinds[] = {BodyKind::None, BodyKind::Ground, BodyKind::Platform,
                               BodyKind::TruckBed, BodyKind::TruckCab, BodyKind::Vehicle};
static_assert(sizeof(kKinds) / sizeof(kKinds[0]) == static_cast<size_t>(BodyKind::Count), "one entry a kind");
}  // namespace

void World::tag(dGeomID geom, BodyKind kind) {
    const auto index = static_cast<size_t>(kind);
    if (index >= static_cast<size_t>(BodyKind::Count)) return;
    dGeomSetData(geom, const_cast<BodyKind*>(&kKinds[index]));
}

BodyKind World::kind_of(dGeomID geom) {
    const void* data = dGeomGetData(geom);
    return data != nullptr ? *static_cast<const BodyKind*>(data) : BodyKind::None;
}

void World::add_posed_kinematic(dBodyID body) { posed_kinematic_.push_back(body); }

void World::step() {
    contacts_.clear();
    for (auto& row : touching_) row.fill(false);
    dSpaceCollide(space_, this, &World::near_callback);
    // ODE steps every enabled body as an island of its own: a posed kinematic body alone would
    // cost a whole island's stepping (about a sixth of the physics) for a pose its owner replaces
    // after the step. Disabled, it is skipped; with a contact it is enabled again before the step,
    // so the islands are built (and ordered) exactly as if it had never been disabled.
    for (dBodyID body : posed_kinematic_) {
        if (dBodyGetNumJoints(body) > 0)
            dBodyEnable(body);
        else
            dBodyDisable(body);
    }
    dWorldStep(world_, dt());
    dJointGroupEmpty(contact_group_);
    time_us_ += config_.step_us;
    ++steps_;
}

bool World::touching(BodyKind a, BodyKind b) const {
    return touching_[static_cast<size_t>(a)][static_cast<size_t>(b)];
}

void World::near_callback(void* data, dGeomID g1, dGeomID g2) {
    static_cast<World*>(data)->collide_pair(g1, g2);
}

namespace {
bool is_dynamic(dBodyID body) { return body != nullptr && !dBodyIsKinematic(body); }
}  // namespace

void World::collide_pair(dGeomID g1, dGeomID g2) {
    dBodyID b1 = dGeomGetBody(g1);
    dBodyID b2 = dGeomGetBody(g2);
    // Static and kinematic geometries move by decree: contacts between them would do nothing.
    if (!is_dynamic(b1) && !is_dynamic(b2)) return;
    if (b1 == b2) return;

    constexpr int kMaxContacts = 16;
    dContact contact[kMaxContacts];
    const int limit = config_.contact.max_per_pair < kMaxContacts ? config_.contact.max_per_pair
                                                                  : kMaxContacts;
    const int n = dCollide(g1, g2, limit, &contact[0].geom, sizeof(dContact));
    if (n <= 0) return;

    const BodyKind k1 = kind_of(g1);
    const BodyKind k2 = kind_of(g2);
    touching_[static_cast<size_t>(k1)][static_cast<size_t>(k2)] = true;
    touching_[static_cast<size_t>(k2)][static_cast<size_t>(k1)] = true;
    for (int i = 0; i < n; ++i) {
        dSurfaceParameters& s = contact[i].surface;
        s.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
        s.mu = config_.contact.friction;
        s.soft_erp = config_.contact.soft_erp;
        s.soft_cfm = config_.contact.soft_cfm;
        dJointID joint = dJointCreateContact(world_, contact_group_, &contact[i]);
        dJointAttach(joint, b1, b2);
        contacts_.push_back(ContactPoint{k1, k2, enu_to_ned(from_ode(contact[i].geom.pos)),
                                         contact[i].geom.depth});
    }
}

}  // namespace sim
