#pragma once
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>

#include "firmware/modules/sonar_landing/chord_judge.hpp"
#include "firmware/modules/sonar_landing/edge_estimator.hpp"

namespace sonar_landing {

// Every chord of one measurement of the platform (since the estimator's last reset), fused or
// refused, so the estimate can be made again from all of them. The chi-square gate judges each
// chord against the estimate of the chords before it: one wrong chord fused early with a small
// sigma (a low top's edge 0.4 m late in wind, read as sharp) makes every right chord after it
// look wrong, and they are refused while the wrong one stays. Here each chord is judged against
// the estimate of all the others (leave one out) and the worst one past the gate is dropped,
// then again, until every chord left agrees: the majority wins, whichever came first.
class ChordLog {
public:
    static constexpr size_t kMaxChords = 10;  // the search's chord, 8 passes and one more
    static constexpr int kMaxDrops = 3;       // per refit: bounds its work in one sonar task run

    // The estimator's prior, as EdgeEstimator::reset() takes it; forgets every chord.
    void reset(const Eigen::Vector2f& centre, float centre_sigma_m, float half_side_m, float half_side_sigma_m);
    // A chord as judge_chord() made it (its form: both edges or the midpoint only), fused or not.
    // Full: the oldest is forgotten.
    void add(int axis, const ChordVerdict& verdict, bool fused);
    // Drops, one at a time (at most kMaxDrops), the chord furthest past its gate from the
    // estimate of the others, until none is; the others are fused (afresh, from the prior) into
    // *estimator. Returns whether the set of chords fused changed (then *estimator is replaced;
    // else untouched). Every chord counts, fused or refused: a chord that passed its gate
    // against a wrong estimate may be the wrong one (3 m, 0.05-0.3 m in wind, seed 66). Work:
    // kMaxChords fits of up to kMaxChords chords a round, about 200 fusions of 3 states.
    bool refit(EdgeEstimator* estimator);

    size_t size() const { return count_; }
    bool fused(size_t i) const { return entries_[i].fused; }
    uint32_t dropped() const { return dropped_; }

private:
    struct Entry {
        ChordVerdict verdict;
        uint8_t axis = 0;
        bool fused = false;
    };
    void fit(EdgeEstimator* e, const bool* use, size_t skip) const;
    static float excess(const EdgeEstimator& e, const Entry& entry);

    Entry entries_[kMaxChords];
    size_t count_ = 0;
    Eigen::Vector2f centre_ = Eigen::Vector2f::Zero();
    float centre_sigma_ = 1.f, half_ = 1.f, half_sigma_ = 0.1f;
    uint32_t dropped_ = 0;
};

}  // namespace sonar_landing
