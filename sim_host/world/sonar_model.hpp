#pragma once
#include <cstdint>
#include <vector>

#include <ode/ode.h>

#include "hal/range_finder.hpp"
#include "sim_host/world/fault_window.hpp"
#include "sim_host/world/frames.hpp"
#include "sim_host/world/quadrotor.hpp"
#include "sim_host/world/rng.hpp"
#include "sim_host/world/schedule.hpp"
#include "sim_host/world/profiled.hpp"

namespace sim {

// Faults of the sonar (all off by default). A rate above zero draws one uniform number per
// reading; at zero it draws nothing, so a run without faults keeps its random sequence.
struct SonarFaults {
    double dropout_rate = 0.0;  // a reading comes back with no echo (invalid)
    // A false short echo: uniform between the minimum range and the true one (the maximum range
    // when there is no true echo in reach).
    double spike_rate = 0.0;
    FaultWindow stuck;  // the reading of the window's start is repeated until it ends
};

struct SonarConfig {
    double rate_hz = 20.0;
    double min_range_m = 0.02;          // dead zone below
    double max_range_m = 5.0;           // dead zone above
    double cone_radius_m = 1.34;        // radius of the cone at max_range_m
    double noise_m = 0.01;              // standard deviation added to each reading
    Vec3 mount_frd_m{0.0, 0.0, 0.055};  // cone apex in body FRD: the underside of the airframe
    int rings = 2;                      // rings of rays around the axis, evenly spread in angle
    int rays_per_ring = 8;
    SonarFaults faults;
};

// A downward sonar: the cone is sampled by a ray along its axis and rings of rays up to its
// half-angle. The reading is the nearest echo projected on the axis, as the course describes;
// readings in a dead zone, or with no echo at all, are reported invalid with distance 0.
class SonarModel {
public:
    SonarModel(const SonarConfig& config, Rng& rng);
    ~SonarModel();
    SonarModel(const SonarModel&) = delete;
    SonarModel& operator=(const SonarModel&) = delete;

    // Geometry the sound can echo from (ground, platform, truck).
    void add_target(dGeomID geom) { targets_.push_back(geom); }

    // Noise-free nearest echo projected on the axis; negative when nothing is within reach.
    double cast(const VehicleState& vehicle) const;

    SIM_PROFILED bool step(uint64_t now_us, const VehicleState& vehicle, hal::RangeSample& out);

    double half_angle_rad() const;
    // How far from the vehicle's centre a ray can find an echo.
    double reach_m() const;
    int ray_count() const { return 1 + config_.rings * config_.rays_per_ring; }
    uint32_t dropouts() const { return dropouts_; }
    uint32_t spikes() const { return spikes_; }

private:
    SonarConfig config_;
    Rng& rng_;
    Schedule schedule_;
    std::vector<dGeomID> targets_;
    dGeomID ray_ = nullptr;
    // The cone's rays in the body frame and their lengths, fixed by the configuration: worked
    // out once instead of at every reading.
    struct Ray {
        Vec3 dir_frd;
        double length_m;
    };
    std::vector<Ray> fan_;
    uint32_t dropouts_ = 0;
    uint32_t spikes_ = 0;
    bool stuck_held_ = false;  // the stuck reading is latched
    hal::RangeSample stuck_reading_;
    hal::RangeSample last_;  // the reading before this one, what a stuck sonar keeps repeating
};

}  // namespace sim
