#include "firmware/modules/sonar_landing/pass_planner.hpp"

#include <cmath>

namespace sonar_landing {

namespace {
float predicted(const EdgeEstimator& estimator, int axis, float edge_sigma_m, const bool* midpoint_only) {
    if (midpoint_only != nullptr && midpoint_only[axis]) {
        return estimator.predicted_sigma_after_midpoint(axis, edge_sigma_m * std::sqrt(0.5f));
    }
    return estimator.predicted_sigma_after_chord(axis, edge_sigma_m);
}
}  // namespace

int plan_next_pass(const EdgeEstimator& estimator, float edge_sigma_m, float goal_sigma_m, const bool* midpoint_only) {
    if (estimator.centre_sigma() <= goal_sigma_m) return -1;
    const float north = predicted(estimator, 0, edge_sigma_m, midpoint_only);
    const float east = predicted(estimator, 1, edge_sigma_m, midpoint_only);
    if (north < east) return 0;
    if (east < north) return 1;
    return estimator.centre_sigma(0) >= estimator.centre_sigma(1) ? 0 : 1;
}

}  // namespace sonar_landing
