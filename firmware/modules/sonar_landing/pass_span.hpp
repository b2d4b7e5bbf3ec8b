#pragma once
#include "firmware/modules/sonar_landing/chord_judge.hpp"
#include "firmware/modules/sonar_landing/edge_estimator.hpp"

namespace sonar_landing {

// Where along a pass the pad may be, from the estimate: its edges as estimated, three sigmas of
// the centre and of the side beyond them. A chord that ends a pass is its measurement of the
// pad; one that could not be the pad's (a step of the height's wander or a turn's tilt in the
// run-up, metres from an estimate known to centimetres) should not end a pass that has yet to
// fly over that span.

// Whether a judged chord may be the pad's by where it lies: its two edge lines touch the span
// where the pad may be along the pass's axis. (One there that its gate refused may still be: the
// estimate may be the wrong one, which the chord log judges.)
bool could_be_the_pad(const EdgeEstimator& estimator, int axis, const ChordVerdict& verdict);

// Whether a pass along axis in direction (+-1) has yet to reach the end of that span, where the
// sonar's axis can last see the top (footprint_m beyond it), at a fall seen at raw_fall.
bool pad_still_ahead(const EdgeEstimator& estimator, int axis, float direction, float footprint_m, float raw_fall);

}  // namespace sonar_landing
