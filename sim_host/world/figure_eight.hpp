#pragma once
#include "sim_host/world/anchored_sine.hpp"
#include "sim_host/world/frames.hpp"

namespace sim {

// The truck's road: two circles of the same radius touching at one point, driven as an "8".
// From the start point the road runs north along loop A (centre one radius east of the start),
// half way round to the touching point, all round loop B (centre three radii east of the start)
// in the other sense, then back along the second half of loop A to the start. The heading is
// continuous everywhere; the curvature changes sign at the touching point.
// With the default start (0, -50) and radius 50 m, loop A is centred on the take-off point and
// loop B on (0, 100), the platform's search region: the course's two roundabouts.
class FigureEightRoad {
public:
    FigureEightRoad(double start_north_m, double start_east_m, double radius_m);

    struct Point {
        double north_m = 0;
        double east_m = 0;
        double heading_rad = 0;  // direction of travel, NED yaw (0 north, pi/2 east)
        double curvature = 0;    // 1/m, positive when turning right (clockwise from above)
        double right_north = 0;  // unit vector to the right of the direction of travel
        double right_east = 0;
    };

    // s is the arc length from the start, any real value (the road repeats every length()).
    // The circles' sines and cosines are anchored (AnchoredSine: the truck asks every step).
    Point at(double s) const;
    double length() const;
    double radius() const { return radius_; }

    // Horizontal distance from a point to the nearest point of the road (both loops).
    double distance_to(double north_m, double east_m) const;

private:
    double start_north_;
    double start_east_;
    double radius_;
    // The angle on loop A is s / r - pi/2 on both its halves (2 pi apart), on loop B pi/2 - s / r.
    AnchoredSine loop_a_;
    AnchoredSine loop_b_;
};

}  // namespace sim
