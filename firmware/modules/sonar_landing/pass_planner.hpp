#pragma once
#include "firmware/modules/sonar_landing/edge_estimator.hpp"

namespace sonar_landing {

// The next centring pass: the axis (0 north, 1 east) whose full chord through the estimate, its
// two edges measured with edge_sigma_m, leaves the centre's larger standard deviation smallest;
// -1 when the centre is already known within goal_sigma_m on both axes. Ties go to the axis
// that is worse known now, then to north.
// midpoint_only (per axis, or nullptr): that axis's chord will give its midpoint only (a low top
// flown across the lean: ChordJudge's sideways), predicted as one with edge_sigma_m / sqrt 2. A
// full chord's prediction there pins the side, which such a chord never does: every pass went
// to that axis and the other was never flown (3 m, 0.05-0.3 m in wind, seed 43).
int plan_next_pass(const EdgeEstimator& estimator, float edge_sigma_m, float goal_sigma_m,
                   const bool* midpoint_only = nullptr);

}  // namespace sonar_landing
