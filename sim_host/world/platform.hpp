#pragma once
#include <ode/ode.h>

#include "sim_host/world/frames.hpp"
#include "sim_host/world/rng.hpp"
#include "sim_host/world/world.hpp"

namespace sim {

// The landing platform of the sonar task: a box standing on the ground, its height and the
// centre of its square top drawn at random (in that order) when the world is built.
struct PlatformConfig {
    double region_north_m = 0.0;  // centre of the square search region, local NED
    double region_east_m = 100.0;
    double region_size_m = 3.0;  // side of the square the platform centre is drawn in
    double top_size_m = 2.0;     // side of the square top
    double height_min_m = 0.8;
    double height_max_m = 1.3;
};

class Platform {
public:
    Platform(World& world, const PlatformConfig& config, Rng& rng);
    ~Platform();
    Platform(const Platform&) = delete;
    Platform& operator=(const Platform&) = delete;

    // Centre of the top face, local NED (z = -height).
    Vec3 top_centre_ned() const { return Vec3(north_, east_, -height_); }
    double height_m() const { return height_; }
    double top_size_m() const { return config_.top_size_m; }
    // Whether the horizontal point lies over the top face.
    bool covers(double north_m, double east_m) const;
    dGeomID geom() const { return geom_; }

private:
    PlatformConfig config_;
    double height_ = 0;
    double north_ = 0;
    double east_ = 0;
    dGeomID geom_ = nullptr;
};

}  // namespace sim
