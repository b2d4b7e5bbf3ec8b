#include "firmware/modules/sonar_landing/pass_span.hpp"

#include <cmath>

namespace sonar_landing {

namespace {
float span_half(const EdgeEstimator& e, int axis) {
    const float sc = e.centre_sigma(axis);
    const float sa = e.half_side_sigma();
    return e.half_side() + 3.f * std::sqrt(sc * sc + sa * sa);
}
}  // namespace

bool could_be_the_pad(const EdgeEstimator& estimator, int axis, const ChordVerdict& verdict) {
    const float c = estimator.centre()(axis);
    const float half = span_half(estimator, axis);
    return verdict.high >= c - half && verdict.low <= c + half;
}

bool pad_still_ahead(const EdgeEstimator& estimator, int axis, float direction, float footprint_m, float raw_fall) {
    const float last_seen = estimator.centre()(axis) + direction * (span_half(estimator, axis) + footprint_m);
    return direction * (last_seen - raw_fall) > 0.f;
}

}  // namespace sonar_landing
