#include "sim_host/world/platform.hpp"

#include <cmath>

namespace sim {

Platform::Platform(World& world, const PlatformConfig& config, Rng& rng) : config_(config) {
    height_ = rng.uniform(config_.height_min_m, config_.height_max_m);
    const double half = 0.5 * config_.region_size_m;
    north_ = config_.region_north_m + rng.uniform(-half, half);
    east_ = config_.region_east_m + rng.uniform(-half, half);
    // A static geometry (no body): the platform never moves.
    geom_ = dCreateBox(world.space(), config_.top_size_m, config_.top_size_m, height_);
    const Vec3 centre = ned_to_enu(Vec3(north_, east_, -0.5 * height_));
    dGeomSetPosition(geom_, centre.x(), centre.y(), centre.z());
    World::tag(geom_, BodyKind::Platform);
}

Platform::~Platform() { dGeomDestroy(geom_); }

bool Platform::covers(double north_m, double east_m) const {
    const double half = 0.5 * config_.top_size_m;
    return std::fabs(north_m - north_) <= half && std::fabs(east_m - east_) <= half;
}

}  // namespace sim
