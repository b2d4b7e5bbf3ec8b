#include "firmware/modules/sonar_landing/edge_estimator.hpp"

#include <cmath>

namespace sonar_landing {

namespace {
// The measurement row of an edge line along axis, c(axis) + side * a (side 0: the midpoint).
EdgeEstimator::Vec3 edge_row(int axis, float side) {
    EdgeEstimator::Vec3 h = EdgeEstimator::Vec3::Zero();
    h(axis) = 1.f;
    h(2) = side;
    return h;
}
}  // namespace

void EdgeEstimator::reset(const Eigen::Vector2f& centre, float centre_sigma_m, float half_side_m,
                          float half_side_sigma_m) {
    x_ = Vec3(centre.x(), centre.y(), half_side_m);
    P_.setZero();
    P_(0, 0) = P_(1, 1) = centre_sigma_m * centre_sigma_m;
    P_(2, 2) = half_side_sigma_m * half_side_sigma_m;
    edges_ = 0;
}

void EdgeEstimator::update(Vec3& x, Mat3& P, const Vec3& h, float z, float r2) {
    const Vec3 ph = P * h;
    const float s = h.dot(ph) + r2;
    const Vec3 k = ph / s;
    x += k * (z - h.dot(x));
    P -= k * ph.transpose();
    P = 0.5f * (P + P.transpose()).eval();  // keeps it symmetric against float rounding
}

void EdgeEstimator::add_edge(int axis, float side, float coordinate_m, float sigma_m) {
    update(x_, P_, edge_row(axis, side), coordinate_m, sigma_m * sigma_m);
    ++edges_;
}

void EdgeEstimator::add_midpoint(int axis, float coordinate_m, float sigma_m) {
    update(x_, P_, edge_row(axis, 0.f), coordinate_m, sigma_m * sigma_m);
    edges_ += 2;
}

float EdgeEstimator::chord_distance2(int axis, float low_m, float low_sigma_m, float high_m, float high_sigma_m) const {
    const Vec3 h1 = edge_row(axis, -1.f);
    const Vec3 h2 = edge_row(axis, 1.f);
    const float y1 = low_m - h1.dot(x_);
    const float y2 = high_m - h2.dot(x_);
    // S = H P H' + R, inverted by hand (2 x 2).
    const float s11 = h1.dot(P_ * h1) + low_sigma_m * low_sigma_m;
    const float s22 = h2.dot(P_ * h2) + high_sigma_m * high_sigma_m;
    const float s12 = h1.dot(P_ * h2);
    const float det = s11 * s22 - s12 * s12;
    if (!(det > 0.f)) return 0.f;  // degenerate: nothing to judge it by
    return (s22 * y1 * y1 - 2.f * s12 * y1 * y2 + s11 * y2 * y2) / det;
}

float EdgeEstimator::midpoint_distance2(int axis, float coordinate_m, float sigma_m) const {
    const float y = coordinate_m - x_(axis);
    const float s = P_(axis, axis) + sigma_m * sigma_m;
    return s > 0.f ? y * y / s : 0.f;
}

float EdgeEstimator::edge_distance2(int axis, float side, float coordinate_m, float sigma_m) const {
    const Vec3 h = edge_row(axis, side);
    const float y = coordinate_m - h.dot(x_);
    const float s = h.dot(P_ * h) + sigma_m * sigma_m;
    return s > 0.f ? y * y / s : 0.f;
}

float EdgeEstimator::predicted_sigma_after_edge(int axis, float side, float sigma_m) const {
    return predicted_sigma(axis, {side}, sigma_m);
}

float EdgeEstimator::predicted_sigma(int axis, std::initializer_list<float> sides, float sigma_m) const {
    // The covariance does not depend on the measured values: fuse placeholder edge lines.
    Vec3 x = x_;
    Mat3 P = P_;
    for (float side : sides) {
        const Vec3 h = edge_row(axis, side);
        update(x, P, h, h.dot(x), sigma_m * sigma_m);
    }
    return std::sqrt(std::fmax(P(0, 0), P(1, 1)));
}

float EdgeEstimator::half_side_sigma() const { return std::sqrt(P_(2, 2)); }

float EdgeEstimator::centre_sigma(int axis) const { return std::sqrt(P_(axis, axis)); }

float EdgeEstimator::centre_sigma() const { return std::sqrt(std::fmax(P_(0, 0), P_(1, 1))); }

float EdgeEstimator::predicted_sigma_after_chord(int axis, float sigma_m) const {
    return predicted_sigma(axis, {-1.f, 1.f}, sigma_m);  // both edges of a chord
}

float EdgeEstimator::predicted_sigma_after_midpoint(int axis, float sigma_m) const {
    return predicted_sigma(axis, {0.f}, sigma_m);
}

}  // namespace sonar_landing
