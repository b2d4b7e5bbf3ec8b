#include "sim_host/world/figure_eight.hpp"

#include <cmath>

namespace sim {

FigureEightRoad::FigureEightRoad(double start_north_m, double start_east_m, double radius_m)
    : start_north_(start_north_m), start_east_(start_east_m), radius_(radius_m) {}

double FigureEightRoad::length() const { return 4.0 * M_PI * radius_; }

FigureEightRoad::Point FigureEightRoad::at(double s) const {
    const double r = radius_;
    const double total = length();
    s = std::fmod(s, total);
    if (s < 0) s += total;
    // Angles are measured in the north-east plane from north towards east: a point of a circle
    // is centre + r (cos a, sin a), and a growing angle runs clockwise seen from above. The start
    // is the west point (a = -pi/2) of loop A; the touching point is A's east point (a = pi/2)
    // and B's west point (a = -pi/2).
    Point p;
    double centre_e, a;
    int sense;           // +1 clockwise (angle grows with s), -1 counter-clockwise
    if (s < M_PI * r) {  // first half of A
        centre_e = start_east_ + r, a = -M_PI / 2 + s / r, sense = +1;
    } else if (s < 3 * M_PI * r) {  // all of B, counter-clockwise
        centre_e = start_east_ + 3 * r, a = -M_PI / 2 - (s - M_PI * r) / r, sense = -1;
    } else {  // second half of A, back to the start
        centre_e = start_east_ + r, a = M_PI / 2 + (s - 3 * M_PI * r) / r, sense = +1;
    }
    const double centre_n = start_north_;
    p.north_m = centre_n + r * std::cos(a);
    p.east_m = centre_e + r * std::sin(a);
    // Tangent: d/da (cos a, sin a) = (-sin a, cos a), times the sense of travel.
    p.heading_rad = std::atan2(sense * std::cos(a), -sense * std::sin(a));
    p.curvature = sense / r;
    return p;
}

double FigureEightRoad::distance_to(double north_m, double east_m) const {
    const double da = std::hypot(north_m - start_north_, east_m - (start_east_ + radius_));
    const double db = std::hypot(north_m - start_north_, east_m - (start_east_ + 3 * radius_));
    return std::fmin(std::fabs(da - radius_), std::fabs(db - radius_));
}

}  // namespace sim
