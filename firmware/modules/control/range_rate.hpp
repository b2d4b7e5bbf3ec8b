#pragma once
#include <cstdint>

namespace control {

// How fast the ground comes up, from the downward range finder alone: the rate of change of
// its readings, low-passed. The failsafe's descent without position uses it near the ground,
// where a vertical velocity estimate fed by a bad fix may be metres per second off. A reading
// that jumps (an edge passing under: a platform, the truck's bed) restarts the rate instead of
// showing as a spike; one that is invalid or stale leaves no rate.
class RangeRate {
public:
    static constexpr float kJumpM = 0.3f;      // between two readings at 20 Hz: an edge, not motion
    static constexpr float kSmoothing = 0.3f;  // weight of the newest difference
    static constexpr uint64_t kStaleUs = 300000;

    void update(uint64_t time_us, float distance_m, bool valid);
    // True while the rate is from readings newer than kStaleUs at now_us.
    bool fresh(uint64_t now_us) const;
    // Positive when the range grows (climbing); NED vertical velocity is its negative.
    float rate_m_s() const { return rate_; }

private:
    uint64_t last_us_ = 0;
    float last_m_ = 0.f;
    float rate_ = 0.f;
    bool have_last_ = false;
    bool have_rate_ = false;
};

}  // namespace control
