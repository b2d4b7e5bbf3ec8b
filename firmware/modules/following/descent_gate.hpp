#pragma once
#include <Eigen/Core>
#include <cstdint>

namespace following {

// May the vehicle go lower over the bed? Judged on what matters at touchdown: the horizontal
// offset from the tracked bed centre, the horizontal speed relative to it, and how well the track
// knows where the bed is. The allowed offset and speed shrink with the height (wide up high, where
// there is time to correct; tight in the last metre, where there is none), and the gate opens
// only after the vehicle has been inside it for a dwell, so one lucky sample does not start a
// descent. Outside, the follower holds its height; a lost track is its own verdict.
class DescentGate {
public:
    struct Config {
        float radius_high_m = 1.0f;   // offset allowed at height_high
        float radius_low_m = 0.35f;   // offset allowed at height_low and below
        float speed_high_m_s = 0.8f;  // relative speed allowed at height_high
        float speed_low_m_s = 0.5f;   // ... at height_low and below
        float height_high_m = 6.f;
        float height_low_m = 1.f;
        float var_max_m2 = 0.5f;  // largest horizontal position variance of the track
        float dwell_s = 0.5f;
    };
    struct Inputs {
        Eigen::Vector2f offset = Eigen::Vector2f::Zero();  // vehicle minus bed, horizontal
        Eigen::Vector2f relative_velocity = Eigen::Vector2f::Zero();
        float var_horizontal_m2 = 1e6f;  // the track's larger horizontal position variance
        float height_m = 0.f;            // above the bed
        bool track_fresh = false;
    };
    enum class Verdict : uint8_t { Open,
                                   Closed,
                                   Lost };

    void configure(const Config& c) { config_ = c; }
    void reset() {
        inside_s_ = 0.f;
        outside_s_ = 0.f;
    }
    Verdict update(const Inputs& in, float dt);
    // The limits at a height (for tests and logs).
    float radius_at(float height_m) const;
    float speed_at(float height_m) const;
    float outside_for_s() const { return outside_s_; }

private:
    float blend(float high, float low, float height_m) const;
    Config config_;
    float inside_s_ = 0.f;
    float outside_s_ = 0.f;
};

}  // namespace following
