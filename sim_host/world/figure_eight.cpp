#include "sim_host/world/figure_eight.hpp"

#include <cmath>

namespace sim {

FigureEightRoad::FigureEightRoad(double start_north_m, double start_east_m, double radius_m)
    : start_north_(start_north_m),
      start_east_(start_east_m),
      radius_(radius_m),
      loop_a_(1.0 / radius_m, -M_PI / 2),
      loop_b_(-1.0 / radius_m, M_PI / 2) {}

double FigureEightRoad::length() const { return 4.0 * M_PI * radius_; }

FigureEightRoad::Point FigureEightRoad::at(double s) const {
    const double r = radius_;
    const double total = length();
    s = std::fmod(s, total);
    if (s < 0) s += total;
    // Angles are measured in the north-east plane from north towards east: a point of a circle
    // is centre + r (cos a, sin a), and a growing angle runs clockwise seen from above. The start
    // is the west point (a = -pi/2) of loop A; the touching point is A's east point (a = pi/2)
    // and B's west point (a = -pi/2). Loop A is driven clockwise from the start, half way round,
    // then all of loop B counter-clockwise, then the second half of A: on A, a = s / r - pi/2
    // (the second half's 2 pi further on is the same point), on B a = pi/2 - s / r.
    Point p;
    double centre_e, a, sin_a, cos_a;
    int sense;  // +1 clockwise (angle grows with s), -1 counter-clockwise
    if (s < M_PI * r || s >= 3 * M_PI * r) {
        centre_e = start_east_ + r, a = s / r - M_PI / 2, sense = +1;
        loop_a_.at(s, sin_a, cos_a);
    } else {
        centre_e = start_east_ + 3 * r, a = M_PI / 2 - s / r, sense = -1;
        loop_b_.at(s, sin_a, cos_a);
    }
    p.north_m = start_north_ + r * cos_a;
    p.east_m = centre_e + r * sin_a;
    // Tangent: d/da (cos a, sin a) = (-sin a, cos a), times the sense of travel: the heading is
    // a + sense pi/2, wrapped into [-pi, pi); the right of it, -sense (cos a, sin a).
    const double heading = a + sense * (M_PI / 2);
    p.heading_rad = heading - 2 * M_PI * std::floor((heading + M_PI) / (2 * M_PI));
    p.curvature = sense / r;
    p.right_north = -sense * cos_a;
    p.right_east = -sense * sin_a;
    return p;
}

double FigureEightRoad::distance_to(double north_m, double east_m) const {
    const double da = std::hypot(north_m - start_north_, east_m - (start_east_ + radius_));
    const double db = std::hypot(north_m - start_north_, east_m - (start_east_ + 3 * radius_));
    return std::fmin(std::fabs(da - radius_), std::fabs(db - radius_));
}

}  // namespace sim
