#pragma once
#include <cmath>
#include <cstdint>
#include <limits>

namespace sim {

// sin and cos of (omega x + phase), for an x that moves a little at a time (the truck's time and
// distance along its road, every physics step): from the exact values at the grid point below x,
// on a grid fine enough (omega times a cell is 1/64 rad) that the rest, d, is closed by a Taylor
// series of three terms each (its first term left out is below 1e-16). Within a few units in the
// last place of std::sin and std::cos, at about a third of their cost. The grid point's values are
// cached, but each is the one any call in that cell would compute: the result depends on x alone,
// never on which x were asked for before (a log or a referee asking for the truck leaves the
// flight as it was).
class AnchoredSine {
public:
    AnchoredSine() = default;
    AnchoredSine(double omega, double phase)
        : omega_(omega), phase_(phase), cell_(std::fabs(omega) > 0 ? (1.0 / 64) / std::fabs(omega) : 0.0),
          per_cell_(std::fabs(omega) > 0 ? 64 * std::fabs(omega) : 0.0) {}

    void at(double x, double& sin_out, double& cos_out) const {
        const double n = cell_below(x * per_cell_);
        if (!(n == index_)) {  // (NaN compares unequal: a NaN x gives NaN, as std::sin does)
            index_ = n;
            const double a = omega_ * (n * cell_) + phase_;
            s0_ = std::sin(a);
            c0_ = std::cos(a);
        }
        // The series by multiplications only: a division is ten times a product's latency.
        const double d = omega_ * (x - n * cell_);
        const double d2 = d * d;
        const double sin_d = d * (1 - d2 * (1.0 / 6) * (1 - d2 * (1.0 / 20)));              // d - d^3/6 + d^5/120
        const double cos_d = 1 - d2 * 0.5 * (1 - d2 * (1.0 / 12) * (1 - d2 * (1.0 / 30)));  // 1 - d^2/2 + d^4/24 - d^6/720
        sin_out = s0_ * cos_d + c0_ * sin_d;
        cos_out = c0_ * cos_d - s0_ * sin_d;
    }

private:
    // floor(v), by one truncating conversion where v fits (std::floor is a call without SSE4.1).
    static double cell_below(double v) {
        if (!(std::fabs(v) < 4e15)) return std::floor(v);
        const double n = static_cast<double>(static_cast<int64_t>(v));
        return n > v ? n - 1 : n;
    }


    double omega_ = 0;
    double phase_ = 0;
    double cell_ = 0;      // of x; 0 (one cell) when omega is 0
    double per_cell_ = 0;  // 1 / cell_
    mutable double index_ = std::numeric_limits<double>::quiet_NaN();
    mutable double s0_ = 0;
    mutable double c0_ = 1;
};

}  // namespace sim
