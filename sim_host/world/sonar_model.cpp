#include "sim_host/world/sonar_model.hpp"

#include <algorithm>
#include <cmath>

namespace sim {

SonarModel::SonarModel(const SonarConfig& config, Rng& rng)
    : config_(config), rng_(rng), schedule_(config.rate_hz) {
    // One ray geometry outside every space, re-aimed for each direction: it never takes part in
    // the world's contact generation.
    ray_ = dCreateRay(nullptr, 1.0);
    // Rays reach a little past the far end of the range, so an echo just beyond it is seen and
    // reported as out of range rather than as silence.
    const double reach = 1.5 * config_.max_range_m;
    const double half_angle = half_angle_rad();
    const int rings = config_.rings < 0 ? 0 : config_.rings;
    for (int ring = 0; ring <= rings; ++ring) {
        const double tilt = rings == 0 ? 0.0 : half_angle * ring / rings;
        const int count = ring == 0 ? 1 : config_.rays_per_ring;
        for (int k = 0; k < count; ++k) {
            // Alternate rings are turned by half a step so the rays cover the cone evenly.
            const double azimuth = 2.0 * M_PI * (k + 0.5 * (ring % 2)) / count;
            fan_.push_back(Ray{Vec3(std::sin(tilt) * std::cos(azimuth), std::sin(tilt) * std::sin(azimuth),
                                    std::cos(tilt)),
                               reach / std::cos(tilt)});
        }
    }
}

SonarModel::~SonarModel() { dGeomDestroy(ray_); }

double SonarModel::half_angle_rad() const {
    return std::atan2(config_.cone_radius_m, config_.max_range_m);
}

double SonarModel::reach_m() const {
    double longest = 0;
    for (const Ray& ray : fan_) longest = std::max(longest, ray.length_m);
    return config_.mount_frd_m.norm() + longest;
}

namespace {
// ODE's boxes [min x, max x, min y, max y, min z, max z]; a plane's is infinite.
bool boxes_overlap(const dReal* a, const dReal* b) {
    return a[0] <= b[1] && b[0] <= a[1] && a[2] <= b[3] && b[2] <= a[3] && a[4] <= b[5] && b[4] <= a[5];
}
}  // namespace

double SonarModel::cast(const VehicleState& vehicle) const {
    const Vec3 origin_ned = vehicle.position_ned + vehicle.attitude * config_.mount_frd_m;
    const Vec3 axis_ned = vehicle.attitude * Vec3::UnitZ();  // body down
    const Vec3 origin = ned_to_enu(origin_ned);

    double nearest = -1.0;
    for (const Ray& ray : fan_) {
        const Vec3 dir = ned_to_enu(vehicle.attitude * ray.dir_frd);
        dGeomRaySet(ray_, origin.x(), origin.y(), origin.z(), dir.x(), dir.y(), dir.z());
        dGeomRaySetLength(ray_, ray.length_m);
        dReal ray_box[6];
        dGeomGetAABB(ray_, ray_box);
        for (dGeomID target : targets_) {
            // A target whose bounding box the ray's misses cannot echo it: the exact test (the
            // dearer part of a reading) is left out, with the same result.
            if (!dGeomIsEnabled(target)) continue;  // withdrawn from the world (the truck's, far away)
            dReal target_box[6];
            dGeomGetAABB(target, target_box);
            if (!boxes_overlap(ray_box, target_box)) continue;
            dContactGeom hit;
            if (dCollide(ray_, target, 1, &hit, sizeof(dContactGeom)) < 1) continue;
            const double along_axis = (enu_to_ned(from_ode(hit.pos)) - origin_ned).dot(axis_ned);
            if (along_axis >= 0 && (nearest < 0 || along_axis < nearest)) nearest = along_axis;
        }
    }
    return nearest;
}

bool SonarModel::step(uint64_t now_us, const VehicleState& vehicle, hal::RangeSample& out) {
    if (!schedule_.due(now_us)) return false;
    const double truth = cast(vehicle);
    // One draw per reading whatever the outcome, so the random sequence never depends on
    // where the vehicle flies.
    double measured = truth + rng_.gaussian(0.0, config_.noise_m);
    const SonarFaults& faults = config_.faults;
    bool echo = truth >= 0;
    // Fault draws come after the noise, one each and only when their rate is set, in this order.
    if (faults.dropout_rate > 0.0 && rng_.uniform01() < faults.dropout_rate) {
        echo = false;
        ++dropouts_;
    }
    if (faults.spike_rate > 0.0 && rng_.uniform01() < faults.spike_rate) {
        const double upper = echo ? std::min(truth, config_.max_range_m) : config_.max_range_m;
        measured = rng_.uniform(config_.min_range_m, std::max(upper, config_.min_range_m));
        echo = true;
        ++spikes_;
    }
    out.timestamp_us = now_us;
    out.min_range_m = static_cast<float>(config_.min_range_m);
    out.max_range_m = static_cast<float>(config_.max_range_m);
    out.valid = echo && measured >= config_.min_range_m && measured <= config_.max_range_m;
    out.distance_m = out.valid ? static_cast<float>(measured) : 0.0f;
    if (faults.stuck.active_us(now_us)) {
        if (!stuck_held_) {
            stuck_held_ = true;
            stuck_reading_ = last_;
        }
        out = stuck_reading_;
        out.timestamp_us = now_us;
    } else {
        stuck_held_ = false;
    }
    last_ = out;
    return true;
}

}  // namespace sim
