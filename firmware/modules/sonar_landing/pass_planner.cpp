#include "firmware/modules/sonar_landing/pass_planner.hpp"

namespace sonar_landing {

int plan_next_pass(const EdgeEstimator& estimator, float edge_sigma_m, float goal_sigma_m) {
    if (estimator.centre_sigma() <= goal_sigma_m) return -1;
    const float north = estimator.predicted_sigma_after_chord(0, edge_sigma_m);
    const float east = estimator.predicted_sigma_after_chord(1, edge_sigma_m);
    if (north < east) return 0;
    if (east < north) return 1;
    return estimator.centre_sigma(0) >= estimator.centre_sigma(1) ? 0 : 1;
}

}  // namespace sonar_landing
