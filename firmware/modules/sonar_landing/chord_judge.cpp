#include "firmware/modules/sonar_landing/chord_judge.hpp"

#include <cmath>

namespace sonar_landing {

ChordVerdict judge_chord(const EdgeEstimator& estimator, const Chord& c) {
    ChordVerdict v;
    const bool near_low = c.near_edge <= c.far_edge;
    v.low = near_low ? c.near_edge : c.far_edge;
    v.high = near_low ? c.far_edge : c.near_edge;
    const float both = c.sampling_sigma;
    v.low_sigma = !c.low_steps ? both : near_low ? c.near_sigma
                                                 : c.far_sigma;
    v.high_sigma = !c.low_steps ? both : near_low ? c.far_sigma
                                                  : c.near_sigma;
    const float sigma =
        !c.low_steps ? both : std::sqrt(0.5f * (v.low_sigma * v.low_sigma + v.high_sigma * v.high_sigma));
    const int other = 1 - c.axis;
    const float offset = std::fabs(c.cross - estimator.centre()(other));
    // Signed along the pass: a far edge line behind the near one is no full chord, however long.
    const float half = 0.5f * c.direction * (c.far_edge - c.near_edge);
    const float a = estimator.half_side();
    // The half chord measures the side (with the edges' noise halved) only where the pass runs
    // across the pad's span; shorter, it crossed a corner.
    const float a_sigma = std::sqrt(estimator.half_side_sigma() * estimator.half_side_sigma() + 0.5f * sigma * sigma);
    const bool across_span = offset + 2.f * estimator.centre_sigma(other) <= a;
    // Or as configured: a side estimated from one wrong chord (a low top's edge late with a small
    // sigma) would otherwise make every right chord after it a midpoint, which says nothing of
    // the side, and nothing could outvote it (ChordLog).
    const float pad_sigma = std::sqrt(c.pad_half_sigma_m * c.pad_half_sigma_m + 0.5f * sigma * sigma);
    const bool nominal_length = c.pad_half_m > 0.f && std::fabs(half - c.pad_half_m) <= 3.f * pad_sigma + 0.1f;
    const bool full_length = std::fabs(half - a) <= 3.f * a_sigma + 0.1f || nominal_length;
    // Both edges placed by a segment's end sideways (a low top seen tilted, flown across the
    // lean): each reach is the continuous cone's half chord of that segment, which the beam's
    // rim may not echo from (the simulated sonar's 8 rim rays: 0.64 m or nothing where the
    // model says 0.58-0.8 m). The error is the same at both ends: the length is the model's,
    // the midpoint is the pad's (20 m, 0.05-0.3 m in wind, seed 43: every north chord 0.3-0.5 m
    // short, fused as full, set the side to 0.78 m, and the one sharp east edge placed the
    // centre 0.2 m off).
    v.sideways = c.low_steps && c.across_m > kSidewaysM;
    if (!c.first && across_span && full_length && !v.sideways) {
        const float d2 = estimator.chord_distance2(c.axis, v.low, v.low_sigma, v.high, v.high_sigma);
        v.form = ChordUse::Edges;
        v.use = d2 > kChordGate2 ? ChordUse::Refused : ChordUse::Edges;
        return v;
    }
    // The midpoint is on the centre line only for a round, continuous footprint; near the
    // tangent of the region it can touch, a few rim rays see a short, lopsided chord. How much
    // shorter than a full one it is bounds how far off its midpoint may be. A low top's chord
    // (its ends each where the part of the cone that sees it reaches) may also come out long, a
    // fall seen late by the height estimate's wander over the top: that bounds it as well.
    const float full_half = a + c.footprint_m;
    const float raw_half = 0.5f * std::fabs(c.raw_fall - c.raw_rise);
    // Sideways, the chord may be short by as much as the reach the model gave each end.
    const float model_slack = v.sideways ? c.across_m : 0.f;
    const float shortfall =
        std::fmax((c.low_steps ? std::fabs(a - half) : full_half - raw_half) - model_slack - 2.f * sigma, 0.f);
    v.midpoint = 0.5f * (v.low + v.high);
    v.midpoint_sigma = std::sqrt(0.5f * sigma * sigma + shortfall * shortfall);
    const float d2 = estimator.midpoint_distance2(c.axis, v.midpoint, v.midpoint_sigma);
    v.use = d2 > kChordGate1 ? ChordUse::Refused : ChordUse::Midpoint;
    return v;
}

}  // namespace sonar_landing
