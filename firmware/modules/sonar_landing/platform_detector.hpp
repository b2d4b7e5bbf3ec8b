#pragma once
#include <Eigen/Core>
#include <cmath>
#include <cstdint>

namespace sonar_landing {

// The sonar as the landing logic needs it: usable range and cone. Outside [min, max] it reads
// nothing useful (its dead zones), and a margin inside each end keeps readings that graze them out.
struct SonarGeometry {
    float min_range_m = 0.02f;
    float max_range_m = 5.0f;
    float cone_radius_at_max_m = 1.34f;
    float dead_zone_margin_m = 0.1f;
    float noise_m = 0.01f;  // one reading's standard deviation (the sensor's)

    // Radius of the cone's footprint at a distance: it grows linearly from the sonar.
    float footprint_radius(float distance_m) const { return cone_radius_at_max_m * distance_m / max_range_m; }
    // What the sonar reads over flat ground, as a fraction of its height, tilted by tilt_rad: the
    // nearest echo projected on the axis. A ground point at horizontal offset t from below the
    // apex projects to h cos(tilt) - (t . u) sin(tilt), u the horizontal direction away from the
    // lean; least at the rim on that side, whose ray is half_angle - tilt from the vertical:
    // cos(half_angle) / cos(half_angle - tilt), for every tilt (level 1; 0.14 rad 0.973, which is
    // 6 cm short of h cos(tilt) at 3.5 m, about a 5 cm platform's step).
    float flat_ground_factor(float tilt_rad) const {
        const float half_angle = std::atan(cone_radius_at_max_m / max_range_m);
        return std::cos(half_angle) / std::cos(half_angle - tilt_rad);
    }
    // How far from the point where the cone's axis meets the ground, along the unit horizontal
    // direction d, the part of the footprint (radius radius_m) that can show a step reaches. A
    // top point q metres further towards the lean (lean: the axis's horizontal tan per axis) than
    // the nearest ground echo (the rim away from the lean) projects q sin(tilt) further along the
    // axis: seen against threshold_m only within g = (step_m - threshold_m) / sin(tilt) of that
    // rim. Where g spans the footprint (a tall step, or level) that is the rim, radius_m; for a
    // low step seen tilted it is the end of the circular segment of depth g on the rim away from
    // the lean (forward flight leans back: the front rim sees a low top, and its far edge is seen
    // when the front segment leaves it). *per_step, if given, is the reach's change per metre of
    // step (0 at the rim): a reading's noise times it is that edge's spread along d. *across, if
    // given, is the part of the reach the segment's half chord makes (w |d x b|: 0 at the rim or
    // along the lean): how far the continuous cone's segment reaches sideways, which a beam
    // sampled by a few rays at its rim (or whose rim echoes weakly) may not.
    static float sensitive_reach(float radius_m, const Eigen::Vector2f& lean, const Eigen::Vector2f& d,
                                 float step_m, float threshold_m, float* per_step = nullptr,
                                 float* across = nullptr);
    bool usable(float distance_m) const {
        return distance_m >= min_range_m + dead_zone_margin_m && distance_m <= max_range_m - dead_zone_margin_m;
    }
};

// Detects the platform as a step in the sonar distance against the height above the ground:
// step = height - distance - ground reference. The reference follows, slowly, what the ground
// itself reads as a step while off the platform (the sonar's mount below the body, the height
// estimate's drift), so a platform a few centimetres tall stands out. "On" needs a step above
// on_step and "off" a step below off_step (hysteresis), each confirmed by a run of samples.
// Readings in the dead zones, invalid, or while the ground itself would be out of range are no
// evidence either way and leave the state as it is.
class PlatformDetector {
public:
    struct Config {
        float on_step_m = 0.5f;
        float off_step_m = 0.3f;
        uint8_t confirm_samples = 2;
        float ground_rate = 0.05f;   // per reading: the reference's time constant is 20 readings
        float ground_pull_m = 0.2f;  // the largest difference one reading pulls it by
        // A top at least this tall (0: none) is judged against its own height as well: its fall
        // is a step under half the top's, and a jump to it in one reading is its rise. With
        // thresholds of centimetres the ground's reading against a reference a few centimetres
        // off decides both otherwise: after a tall top the sonar's rim slides down its side wall
        // and then reads ground that stays past the "off" threshold, and the fall came a metre
        // late (or the rise a metre early on ground read "on").
        float tall_top_m = 0.f;
    };
    // Rerise: on the platform already, the step jumped in one reading to a tall top: the rise
    // before it was ground read "on", and edge_position() is now this reading's.
    enum class Edge : uint8_t { None,
                                Rising,
                                Falling,
                                Rerise };

    void configure(const Config& config, const SonarGeometry& sonar) {
        config_ = config;
        sonar_ = sonar;
    }
    // Off the platform; the ground reference is kept (reset_ground() clears it too).
    void reset();
    void reset_ground() {
        ground_ref_ = 0.f;
        ground_known_ = false;
    }
    float ground_reference_m() const { return ground_ref_; }

    // position: where the vehicle was for this sample (horizontal, NED). On an edge, edge_position()
    // is where the first sample of the confirming run was taken, so the confirmation delay does
    // not shift the edge along the path.
    // lean: the cone axis's horizontal tan per axis for this sample, kept with an edge (edge_lean()).
    Edge update(float distance_m, bool valid, float height_above_ground_m, const Eigen::Vector2f& position,
                const Eigen::Vector2f& lean = Eigen::Vector2f::Zero());

    bool on_platform() const { return on_; }
    const Eigen::Vector2f& edge_position() const { return edge_position_; }
    // The reading and its step at that first sample: between the ground's and the top's, the
    // cone's rim met the platform's side wall, which places the edge exactly (the rim reaches
    // footprint_radius(distance) from the axis).
    float edge_distance_m() const { return edge_distance_; }
    float edge_step_m() const { return edge_step_; }
    const Eigen::Vector2f& edge_lean() const { return edge_lean_; }
    float last_step_m() const { return last_step_; }
    // The step a reading on the top must exceed to be the top's (the "off" threshold, or half a
    // tall top's height), and that height as the detector follows it.
    float fall_step_m() const;
    float top_level_m() const { return top_level_; }
    uint32_t ignored_samples() const { return ignored_; }

private:
    Config config_;
    SonarGeometry sonar_;
    bool on_ = false;
    uint8_t run_ = 0;
    Eigen::Vector2f run_start_ = Eigen::Vector2f::Zero();
    Eigen::Vector2f edge_position_ = Eigen::Vector2f::Zero();
    Eigen::Vector2f run_start_lean_ = Eigen::Vector2f::Zero();
    Eigen::Vector2f edge_lean_ = Eigen::Vector2f::Zero();
    float run_start_distance_ = 0.f;
    float run_start_step_ = 0.f;
    float edge_distance_ = 0.f;
    float edge_step_ = 0.f;
    float last_step_ = 0.f;
    float top_level_ = 0.f;  // while on: the top's step, followed over its readings
    float ground_ref_ = 0.f;
    bool ground_known_ = false;
    uint32_t ignored_ = 0;
};

}  // namespace sonar_landing
