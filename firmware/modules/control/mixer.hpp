#pragma once
#include <Eigen/Core>

namespace control {

// Quad-X in PX4 numbering: 1 front-right (CCW), 2 rear-left (CCW), 3 front-left (CW),
// 4 rear-right (CW). Throttle_i = thrust + scale * (roll_i * tx + pitch_i * ty + yaw_i * tz),
// torques normalised to -1..1, throttles 0..1.
class QuadXMixer {
public:
    struct Result {
        Eigen::Vector4f throttle = Eigen::Vector4f::Zero();
        bool saturated = false;  // something was cut to fit 0..1
    };

    // scale: throttle difference per unit torque command.
    explicit QuadXMixer(float scale = 0.25f);

    // Attitude wins over thrust: roll/pitch are kept whole when they fit in the 0..1 range (cut
    // proportionally when alone they do not), yaw gets what room is left, and the collective
    // thrust is shifted last to bring every motor inside 0..1.
    Result mix(const Eigen::Vector3f& torque, float thrust) const;

    // The exact inverse of the unsaturated mix: throttles -> (tx, ty, tz, thrust).
    Eigen::Vector4f unmix(const Eigen::Vector4f& throttle) const;

    // Columns: d throttle / d (tx, ty, tz, thrust).
    const Eigen::Matrix4f& matrix() const { return matrix_; }

private:
    Eigen::Matrix4f matrix_;
    Eigen::Matrix4f inverse_;
};

}  // namespace control
