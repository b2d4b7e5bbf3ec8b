#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sitl {

// The vehicle's true state at one instant.
struct TruthSample {
    uint64_t time_us = 0;
    Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  // body FRD -> NED
    Eigen::Vector3d position_ned = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity_ned = Eigen::Vector3d::Zero();
};

// The last stretch of truth, so that an estimate that refers to a past instant (a filter's fusion
// horizon lags the present) is compared with the truth of that instant, not of now.
class TruthHistory {
public:
    // Keeps samples no older than span_us behind the newest.
    explicit TruthHistory(uint64_t span_us = 1000000) : span_us_(span_us) {}

    // Samples must come in increasing time; an older or repeated one is ignored.
    void push(const TruthSample& s);

    // The truth at time_us, interpolated between the two samples around it (linear for position
    // and velocity, slerp for attitude); false when time_us is outside what is kept.
    bool at(uint64_t time_us, TruthSample& out) const;

    size_t size() const { return count_; }

private:
    // 0: oldest. The ring's size is a power of two (64, doubled when full), so the wrap is a mask:
    // a division in each step of at()'s binary search was a fifth of the referee's work.
    const TruthSample& nth(size_t k) const { return ring_[(head_ + k) & (ring_.size() - 1)]; }

    uint64_t span_us_;
    std::vector<TruthSample> ring_;
    size_t head_ = 0;  // index of the oldest sample
    size_t count_ = 0;
};

}  // namespace sitl
