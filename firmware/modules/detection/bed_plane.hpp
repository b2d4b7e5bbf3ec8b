#pragma once
#include <cstdint>

namespace detection {

// The height of the truck's cargo bed, measured by the downward sonar when the vehicle is over
// it: the vehicle's estimated height plus the sonar's reading turned vertical. A reading counts
// as one of the bed only when the vehicle is within radius_m of the track's centre and the
// reading is no longer than max_range_m (so the sonar's cone, which echoes from the nearest
// thing in it, sits inside the bed's outline: at 5 m its 1.3 m radius reaches the cab in front
// of the bed, 1.2 m higher, and a plane taken there put every later ray 1.4 m high), the sonar
// sees something above the ground, and the height it gives agrees with the track's own within
// gate_sigmas and never by more than max_step_m. The bed's height does not change on a
// flat road, so the readings are averaged; the plane's variance is sd_m^2, what the estimator's
// height and the sonar leave uncertain, however many readings went in.
class BedPlane {
public:
    struct Config {
        float radius_m = 0.5f;
        float max_range_m = 3.f;
        float max_step_m = 0.5f;
        float sd_m = 0.05f;
        float gate_sigmas = 3.f;
        float ground_step_m = 0.5f;  // ground minus reading above which something is below
    };
    struct Reading {
        bool sonar_valid = false;
        float sonar_distance_m = 0.f;
        float cos_tilt = 1.f;        // the body z axis' vertical component (R_22)
        float vehicle_down_m = 0.f;  // estimated, NED down from the home (ground) level
        bool track_valid = false;
        float track_offset_m = 0.f;  // horizontal distance vehicle - track centre
        float track_down_m = 0.f;
        float track_var_down_m2 = 0.f;
    };

    void configure(const Config& c) { config_ = c; }
    // True when the reading was taken as one of the bed.
    bool observe(const Reading& r);
    void reset() {
        samples_ = 0;
        sum_ = 0.f;
    }

    bool known() const { return samples_ > 0; }
    float down_m() const { return samples_ > 0 ? sum_ / static_cast<float>(samples_) : 0.f; }
    float var_m2() const { return config_.sd_m * config_.sd_m; }
    uint32_t samples() const { return samples_; }
    uint32_t refused() const { return refused_; }

private:
    Config config_;
    uint32_t samples_ = 0;
    float sum_ = 0.f;
    uint32_t refused_ = 0;
};

}  // namespace detection
