#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "firmware/modules/gimbal/pointing.hpp"
#include "firmware/modules/gimbal/yaw_hold.hpp"

namespace gimbal {

// The automatic pointing, run at the controller's rate: which yaw to go to (point_at's, or the
// held one near nadir, YawHold), how the yaw gets there (at the servo's slew rate, the short way
// within the gimbal's yaw range), and the pitch for the yaw the gimbal is at on that way.
//
// The pitch was point_at's, the pitch for the yaw wanted, while the servo still slewed towards
// that yaw; over a target below, the wanted yaw can be half a turn away. Descending onto the bed
// (0.7 m above it, the bed 0.3 m aside: 0.4 rad off nadir, past the image's 0.39 rad half height),
// the camera looked where the yaw was going, or straight down with the yaw held across the bed's
// direction, and lost the bed (100 seeds each: 5, 11 and 31 runs lost a capture of the final
// descent at 2, 4.2 and 6 m/s). The pitch for the yaw the gimbal has looks as close to the target
// as that yaw allows, straight down while the target is behind it; the yaw goes the way the
// servo can (no wrap past +-pi), no faster than it; and the hold near nadir is narrower than
// YawHold's default (0.1/0.15 rad, not 0.25/0.35), so the yaw is already turned towards the bed
// when, in the last metre, its offset becomes a large angle (then 0, 0 and 13 runs).
class GimbalPointer {
public:
    struct Config {
        YawHold::Config hold{0.1f, 0.15f};
        float yaw_rate_rad_s = 2.f;         // the servo's slew rate (SIM_GMB_RATE); 0: no limit
        float yaw_limit_rad = 3.14159265f;  // the yaw stays within +-this (no slip ring)
        // A yaw wanted this little past the stop (across the tail, the other side of +-pi) is
        // pointed at from the stop instead of by turning the long way round (up to 2 pi, 3 s at
        // 2 rad/s, blind): from the stop the target is that angle aside of the camera's plane,
        // inside the image's half width (0.5 rad at HFOV 1 rad) at any elevation. 0: none.
        float wrap_tolerance_rad = 0.35f;
        float lead_min_rad = 0.02f;  // lead_yaw's: a lead closer to the vertical is held
    };

    void configure(const Config& c);
    // Starts from the angles last commanded (a manual or sweep command before automatic).
    void reset(float pitch_rad, float yaw_rad);
    // direction: vehicle to target, NED; dt_s: time since the previous update. lead_ned: where
    // the target will be, vehicle to target, a little later (the track and the vehicle carried on
    // at their velocities); near nadir the yaw goes to its bearing from the vehicle's heading
    // instead of being held (NaN: held, as YawHold does).
    GimbalAngles update(const Eigen::Vector3f& direction_ned, const Eigen::Quaternionf& q_body_to_ned, float dt_s,
                        const Eigen::Vector3f& lead_ned = Eigen::Vector3f::Constant(NAN));

    float yaw_rad() const { return yaw_; }
    bool holding() const { return hold_.holding(); }

private:
    Config config_;
    YawHold hold_;
    float pitch_ = -0.5f;
    float yaw_ = 0.f;
};

// Near nadir, the yaw for a target at lead_ned: its horizontal bearing less the vehicle's heading
// (the body's tilt left out: close to the vertical it swings the body-frame bearing by as much
// as the offset does, and the servo cannot follow it; the pitch takes the tilt). NaN when the
// lead is within min_off_vertical_rad of the vertical (its bearing is noise) or not finite.
float lead_yaw(const Eigen::Vector3f& lead_ned, const Eigen::Quaternionf& q_body_to_ned, float min_off_vertical_rad);

// The pitch that looks at the target (body frame) from the yaw plane at yaw_rad: -pi/2 is straight
// down; below -pi/2 when the target is behind that plane (over nadir, down to GMB_PITCH_MIN).
float pitch_in_yaw_plane(const Eigen::Vector3f& direction_body, float yaw_rad);

// Of yaw_rad and its turns by +-2 pi, the one within +-limit nearest to current_rad (the servo
// does not wrap); clamped to +-limit when none is within it. A turn at most tolerance_rad past the
// limit counts too, as the limit itself (the stop nearest to where the yaw is wanted).
float nearest_yaw(float yaw_rad, float current_rad, float limit_rad, float tolerance_rad = 0.f);

}  // namespace gimbal
