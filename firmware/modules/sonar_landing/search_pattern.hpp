#pragma once
#include <Eigen/Core>
#include <cstddef>

namespace sonar_landing {

enum class PatternType : int { LawnMower = 0,
                               Spiral = 1 };

// The square the platform's centre is known to lie in, and how wide a swath one pass covers:
// the platform is seen while any of its top is inside the sonar's footprint, so a pass detects a
// platform whose centre is within footprint radius + half the pad of the track.
struct SearchArea {
    Eigen::Vector2f centre = Eigen::Vector2f(0.f, 100.f);
    float size_m = 3.f;
};

// Track spacing from the footprint at the platform's top and the pad size, with an overlap factor
// below 1 so neighbouring swaths overlap.
float track_spacing(float footprint_radius_m, float pad_size_m, float overlap);

// Corner points of the pattern (horizontal NED), in flying order. LawnMower: tracks along north,
// each in the middle of a strip at most one spacing wide, stepped east, alternating direction, each overshooting the area by margin so both edges of a
// platform at the border are crossed. Spiral: a square spiral out from the centre with legs growing
// by one spacing every two turns, until it covers the area plus margin. Returns the count (at most
// capacity; a pattern that would not fit is cut, which the caller sees as count == capacity).
// sweep: how many times the pattern was flown without a find. A lawn-mower's odd sweeps put their
// tracks on the strips' borders (one more track), half a strip from the even ones': the swath the
// spacing counts on is the level cone's, and a low top seen tilted in wind shows only on a
// segment of the rim away from the lean (SonarGeometry::sensitive_reach), which may not reach a
// pad centred at a strip's border. The spiral is the same every sweep.
size_t make_pattern(PatternType type, const SearchArea& area, float spacing_m, float margin_m,
                    Eigen::Vector2f* out, size_t capacity, int sweep = 0);

}  // namespace sonar_landing
