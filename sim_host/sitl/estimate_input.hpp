#pragma once
#include <cstdint>

#include "firmware/modules/flight_topics.hpp"
#include "sim_host/sitl/estimation_score.hpp"

namespace sitl {

// The firmware's published navigation estimate, as the referee takes it: the attitude once
// vehicle_attitude has been published at all, position and velocity once the estimate says valid.
NavigationEstimate navigation_estimate(const modules::FlightTopics& topics);

// One estimator_status as the referee takes it (doubles, full covariance blocks).
HorizonEstimate horizon_estimate(const msg::EstimatorStatus& status);

// Tells a new estimator_status from one already seen, by the topic's publication count; nothing
// is new while the estimator has never published one (generation 0).
class HorizonWatch {
public:
    bool fresh(const modules::FlightTopics& topics) {
        const uint32_t g = topics.estimator_status.generation();
        if (g == seen_) return false;
        seen_ = g;
        return true;
    }

private:
    uint32_t seen_ = 0;
};

}  // namespace sitl
