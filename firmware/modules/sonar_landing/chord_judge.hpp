#pragma once
#include "firmware/modules/sonar_landing/edge_estimator.hpp"

namespace sonar_landing {

// One chord of a pass, as the controller measured it: its near (rising) and far (falling) edge
// lines along the pass's axis, each with its sigma, the raw positions where the steps were
// seen, and what the judgement needs of the pass and the sonar.
struct Chord {
    int axis = 0;           // 0 north, 1 east
    float direction = 1.f;  // +-1 along the axis
    float near_edge = 0.f, far_edge = 0.f;
    float near_sigma = 0.f, far_sigma = 0.f;  // a low top's (thresholds of centimetres): each its own
    float sampling_sigma = 0.f;               // edge_sigma(): a tall top's edges are as sharp as the sampling
    bool low_steps = false;
    float raw_rise = 0.f, raw_fall = 0.f;
    float cross = 0.f;        // the pass's mean position across its axis
    float footprint_m = 0.f;  // the cone's radius at the top
    bool first = false;       // the search's own chord: midpoint only
    // A low top's: the least of its two edges' sideways reach (SonarGeometry::sensitive_reach's
    // across), 0 when either edge is the rim's. Over kSidewaysM (0.1 m) the chord's length is the cone's
    // model as much as the pad's: its midpoint only.
    float across_m = 0.f;
    // The pad's half side as configured (SL_PAD_SIZE) and its prior sigma; 0: not known.
    float pad_half_m = 0.f, pad_half_sigma_m = 0.f;
};

enum class ChordUse : unsigned char { Edges,
                                      Midpoint,
                                      Refused };

struct ChordVerdict {
    ChordUse use = ChordUse::Refused;
    ChordUse form = ChordUse::Midpoint;                              // Edges or Midpoint: what it is (or would be) fused as
    float low = 0.f, high = 0.f, low_sigma = 0.f, high_sigma = 0.f;  // Edges: side -1 and +1
    float midpoint = 0.f, midpoint_sigma = 0.f;                      // Midpoint
    // A low top's chord with both edges reaching sideways past kSidewaysM: its midpoint only,
    // and the axis's next chord will be one too (the planner's prediction).
    bool sideways = false;
};

// What the estimator should make of a chord. Both edges, where the pass ran across the pad's
// span (its track within the side, the other axis's doubt included) and the half chord agrees
// with the side, as estimated or as configured; otherwise only its midpoint, with an uncertainty grown by how much the chord
// falls short of a full one. A far edge line behind the near one (the rim grazing the pad's
// side or corner) is never a full chord. Either is refused when it is further from the estimate
// than chi-square allows at 1e-4 (EdgeEstimator::chord_distance2, midpoint_distance2): steps that
// were not the platform's.
ChordVerdict judge_chord(const EdgeEstimator& estimator, const Chord& chord);

// The chi-square gates at 1e-4: 2 degrees of freedom (both edges) and 1 (a midpoint).
constexpr float kChordGate2 = 18.42f;
constexpr float kChordGate1 = 15.14f;
// A low top's chord whose two edges both reach sideways further than this is its midpoint only.
constexpr float kSidewaysM = 0.1f;

}  // namespace sonar_landing
