#include "firmware/modules/sonar_landing/chord_log.hpp"

namespace sonar_landing {

void ChordLog::reset(const Eigen::Vector2f& centre, float centre_sigma_m, float half_side_m, float half_side_sigma_m) {
    centre_ = centre;
    centre_sigma_ = centre_sigma_m;
    half_ = half_side_m;
    half_sigma_ = half_side_sigma_m;
    count_ = 0;
}

void ChordLog::add(int axis, const ChordVerdict& verdict, bool fused) {
    if (count_ == kMaxChords) {
        for (size_t i = 1; i < kMaxChords; ++i) entries_[i - 1] = entries_[i];
        --count_;
    }
    Entry& e = entries_[count_++];
    e.verdict = verdict;
    e.axis = static_cast<uint8_t>(axis);
    e.fused = fused;
}

void ChordLog::fit(EdgeEstimator* e, const bool* use, size_t skip) const {
    e->reset(centre_, centre_sigma_, half_, half_sigma_);
    for (size_t i = 0; i < count_; ++i) {
        if (!use[i] || i == skip) continue;
        const ChordVerdict& v = entries_[i].verdict;
        if (v.form == ChordUse::Edges) {
            e->add_edge(entries_[i].axis, -1.f, v.low, v.low_sigma);
            e->add_edge(entries_[i].axis, 1.f, v.high, v.high_sigma);
        } else {
            e->add_midpoint(entries_[i].axis, v.midpoint, v.midpoint_sigma);
        }
    }
}

float ChordLog::excess(const EdgeEstimator& e, const Entry& entry) {
    // Its squared distance over its gate: above 1, the others say it is not the platform's.
    const ChordVerdict& v = entry.verdict;
    if (v.form == ChordUse::Edges) {
        return e.chord_distance2(entry.axis, v.low, v.low_sigma, v.high, v.high_sigma) / kChordGate2;
    }
    return e.midpoint_distance2(entry.axis, v.midpoint, v.midpoint_sigma) / kChordGate1;
}

bool ChordLog::refit(EdgeEstimator* estimator) {
    // Two chords that disagree are left to a third: one against one says nothing of which is
    // right (the one that passed its gate stays, as before).
    if (count_ < 3) return false;
    bool use[kMaxChords];
    for (size_t i = 0; i < count_; ++i) use[i] = true;
    size_t left = count_;
    // Each round drops one chord, while three are left to judge it.
    for (int round = 0; round < kMaxDrops && left >= 3; ++round) {
        size_t worst = count_;
        float worst_excess = 1.f;
        for (size_t i = 0; i < count_; ++i) {
            if (!use[i]) continue;
            EdgeEstimator others;
            fit(&others, use, i);
            const float x = excess(others, entries_[i]);
            if (x > worst_excess) {
                worst_excess = x;
                worst = i;
            }
        }
        if (worst == count_) break;
        use[worst] = false;
        --left;
    }
    bool changed = false;
    for (size_t i = 0; i < count_; ++i) changed = changed || use[i] != entries_[i].fused;
    if (!changed) return false;
    for (size_t i = 0; i < count_; ++i) {
        if (entries_[i].fused && !use[i]) ++dropped_;
        entries_[i].fused = use[i];
    }
    fit(estimator, use, count_);
    return true;
}

}  // namespace sonar_landing
