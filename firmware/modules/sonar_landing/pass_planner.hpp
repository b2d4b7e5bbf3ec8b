#pragma once
#include "firmware/modules/sonar_landing/edge_estimator.hpp"

namespace sonar_landing {

// The next centring pass: the axis (0 north, 1 east) whose full chord through the estimate, its
// two edges measured with edge_sigma_m, leaves the centre's larger standard deviation smallest;
// -1 when the centre is already known within goal_sigma_m on both axes. Ties go to the axis
// that is worse known now, then to north.
int plan_next_pass(const EdgeEstimator& estimator, float edge_sigma_m, float goal_sigma_m);

}  // namespace sonar_landing
