#pragma once
#include <cstdint>

namespace tracking {

// Whether a track is the truck or the tracker's answer to stray detections: confirmed once it has
// taken `hits` detections in a row, each within max_gap_s of the one before and each through the
// innovation gate, at least min_age_s after the track began, with its horizontal position
// variance at most var_max_m2. A camera on the truck detects it at its frame rate (2 Hz: a gap of
// 0.5 s, 1 s past a missed frame); false detections come at a fraction of that rate
// (SIM_CAM_FALSE 10 %: one every 5 s on average) and so almost never in a run (TRK_CONF_HITS's
// comment has the numbers). The innovation gate alone cannot tell them apart: a young coasted
// track's covariance is so wide that any of them passes it. Coasting (no detection at all, the
// truck out of view or beyond the camera's range) keeps the confirmation: the pursuit of the
// prediction is for that. A detection fused after a gap begins a new run and the confirmation
// with it: a confirmed track that lost the truck took in stray detections through its widened
// gate, drifted with them and was pursued away from the road (camera false 10 %, seed 5: left
// airborne at the time limit 200-300 m from the truck).
class TrackConfirmation {
public:
    struct Config {
        uint32_t hits = 6;
        float max_gap_s = 1.2f;
        float min_age_s = 1.f;
        float var_max_m2 = 25.f;
    };

    void configure(const Config& c) { config_ = c; }

    // A new track, begun on one detection at t_us: its first hit.
    void start(uint64_t t_us) {
        started_us_ = t_us;
        last_us_ = t_us;
        run_ = 1;
        confirmed_ = false;
    }

    // A detection at t_us fused into the track, which then has this horizontal position variance
    // (the larger of north and east).
    void hit(uint64_t t_us, float var_horizontal_m2) {
        const float gap_s = t_us > last_us_ ? static_cast<float>(t_us - last_us_) * 1e-6f : 0.f;
        run_ = gap_s > config_.max_gap_s ? 1u : run_ + 1u;
        if (run_ == 1u) confirmed_ = false;
        if (t_us > last_us_) last_us_ = t_us;
        const float age_s = t_us > started_us_ ? static_cast<float>(t_us - started_us_) * 1e-6f : 0.f;
        if (run_ >= config_.hits && age_s >= config_.min_age_s && var_horizontal_m2 <= config_.var_max_m2) {
            confirmed_ = true;
        }
    }

    bool confirmed() const { return confirmed_; }
    uint32_t run() const { return run_; }

private:
    Config config_;
    uint64_t started_us_ = 0;
    uint64_t last_us_ = 0;
    uint32_t run_ = 0;
    bool confirmed_ = false;
};

}  // namespace tracking
