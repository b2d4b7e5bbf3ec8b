#pragma once
#include <initializer_list>
#include <Eigen/Core>
#include <cstdint>

namespace sonar_landing {

// The platform's square top as three unknowns, x = (centre north, centre east, half side a),
// estimated from the edge lines the sonar crossed. Each edge crossing on axis k (0 north,
// 1 east), corrected for the footprint, is a measurement of one edge line:
//   z = c_k + side * a + noise,  side -1 for the south or west edge, +1 for the north or east edge,
// so two opposite edges give the centre along k and the side together, and a side known from
// earlier passes lets one edge place the centre. A chord flown past the pad's span (across a
// rounded corner of the region the footprint can touch) is short; only its midpoint, which the
// symmetry keeps on the centre line, is fused then. A linear Kalman filter in float: 3x3, no heap.
class EdgeEstimator {
public:
    using Vec3 = Eigen::Vector3f;
    using Mat3 = Eigen::Matrix3f;

    // Before the first crossing: the centre somewhere around a guess, the side near the pad's.
    void reset(const Eigen::Vector2f& centre, float centre_sigma_m, float half_side_m, float half_side_sigma_m);

    void add_edge(int axis, float side, float coordinate_m, float sigma_m);
    void add_midpoint(int axis, float coordinate_m, float sigma_m);

    Eigen::Vector2f centre() const { return x_.head<2>(); }
    float half_side() const { return x_(2); }
    float half_side_sigma() const;
    Eigen::Matrix2f centre_covariance() const { return P_.topLeftCorner<2, 2>(); }
    float centre_sigma(int axis) const;
    // The larger of the two axes' standard deviations: what the descent waits on.
    float centre_sigma() const;
    // The centre's sigma (larger axis) expected after a full chord on an axis, both edges
    // measured with sigma_m: the planner's figure of merit for the next pass.
    float predicted_sigma_after_chord(int axis, float sigma_m) const;
    // ... and after a midpoint alone on that axis, measured with sigma_m.
    float predicted_sigma_after_midpoint(int axis, float sigma_m) const;
    uint32_t edges_fused() const { return edges_; }
    // How far a chord is from what the estimate expects, before fusing it: the squared
    // Mahalanobis distance of its two edge lines (low: side -1, high: +1) from c -+ a, with the
    // estimate's covariance and the edges' own (chi-square, 2 dof), or of its midpoint from c
    // (1 dof). A chord of steps that were not the platform (noise on a low top's threshold, a
    // gust's tilt) lands metres from an estimate known to centimetres.
    float chord_distance2(int axis, float low_m, float low_sigma_m, float high_m, float high_sigma_m) const;
    float midpoint_distance2(int axis, float coordinate_m, float sigma_m) const;
    // ... and of one edge line (side -1 or +1) from c + side * a (1 dof).
    float edge_distance2(int axis, float side, float coordinate_m, float sigma_m) const;
    // The centre's sigma (larger axis) expected after one edge line on an axis, measured with sigma_m.
    float predicted_sigma_after_edge(int axis, float side, float sigma_m) const;

private:
    static void update(Vec3& x, Mat3& P, const Vec3& h, float z, float r2);
    // The centre's sigma (larger axis) after edge lines on an axis (side -1, +1; 0 the midpoint).
    float predicted_sigma(int axis, std::initializer_list<float> sides, float sigma_m) const;

    Vec3 x_ = Vec3::Zero();
    Mat3 P_ = Mat3::Identity();
    uint32_t edges_ = 0;
};

}  // namespace sonar_landing
