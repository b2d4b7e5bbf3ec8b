#pragma once
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>

#include "firmware/modules/sonar_landing/chord_log.hpp"
#include "firmware/modules/sonar_landing/edge_estimator.hpp"
#include "firmware/modules/sonar_landing/platform_detector.hpp"
#include "firmware/modules/sonar_landing/search_pattern.hpp"

namespace sonar_landing {

// The sonar-only search and landing (course chapter 2) as a state machine over plain inputs:
//   Climb -> Transit (cruise speed to the pattern's first point) -> Search (pattern) --rising
//   edge--> Pass (the chord under way, then passes planned one at a time) -> Centre (over the
//   estimate, platform confirmed under the vehicle) -> Descend (down to just above the top seen
//   by the sonar) -> Land (asks the control module to land) -> Done once landed.
// Every edge crossed feeds the EdgeEstimator; after each chord the next pass is the one that
// shrinks the centre's uncertainty most, and the descent starts once that uncertainty is below
// centre_sigma_m. The first chord, found by the search, may cross a corner of the pad: only its
// midpoint is fused. A pass that sees no complete chord sends the search back to the pattern.
class SonarLandingController {
public:
    struct Config {
        SearchArea area;
        PatternType pattern = PatternType::LawnMower;
        SonarGeometry sonar;
        PlatformDetector::Config detector;
        float search_height_m = 3.5f;  // above the ground (take-off level)
        float pad_size_m = 2.f;
        float platform_min_height_m = 0.8f;  // sets the step thresholds (at most 5/8 and 3/8 of it)
        float platform_max_height_m = 1.3f;  // raises the search height if need be
        float overlap = 0.8f;
        float cruise_speed_m_s = 8.f;  // to the search region
        float search_speed_m_s = 3.f;
        float fine_speed_m_s = 1.5f;  // the planned passes
        float accept_radius_m = 0.25f;
        float centre_sigma_m = 0.03f;  // descend once the centre is known this well (each axis)
        float edge_sigma_m = 0.03f;    // one edge crossing: navigation error, cone's raggedness
        float position_gain = 0.8f;    // the position controller's (it slows this far before a goal)
        uint8_t max_passes = 8;
        float hover_radius_m = 0.04f;  // over the centre within this, and slower than 0.1 m/s
        float flare_height_m = 0.4f;   // above the top, where the Land mode takes over
        float descend_speed_m_s = 1.5f;
    };
    struct Inputs {
        uint64_t now_us = 0;
        Eigen::Vector3f position = Eigen::Vector3f::Zero();    // NED
        Eigen::Vector3f velocity = Eigen::Vector3f::Zero();    // NED
        Eigen::Vector3f body_down = Eigen::Vector3f::UnitZ();  // the body's z axis (the sonar's) in NED
        float sonar_distance_m = 0.f;
        float sonar_age_s = 0.f;  // now minus the reading's timestamp
        bool sonar_valid = false;
        bool sonar_updated = false;
        bool landed = false;
        bool armed = true;
    };
    struct Outputs {
        Eigen::Vector3f setpoint = Eigen::Vector3f::Zero();
        float speed_limit_m_s = 0.f;
        bool request_land = false;
        bool request_disarm = false;
    };
    enum class State : uint8_t { Idle,
                                 Climb,
                                 Transit,
                                 Search,
                                 PassStart,
                                 Pass,
                                 Centre,
                                 Descend,
                                 Land,
                                 Done,
                                 Failed };

    static constexpr size_t kMaxPatternPoints = 64;

    void configure(const Config& config);
    // Starts over: builds the pattern, climbs to search height above the vehicle's position.
    void start(const Eigen::Vector3f& position);
    Outputs update(const Inputs& in);

    State state() const { return state_; }
    static const char* state_name(State s);
    Eigen::Vector2f centre_estimate() const { return estimator_.centre(); }
    float centre_sigma() const { return estimator_.centre_sigma(); }
    const EdgeEstimator& estimator() const { return estimator_; }
    size_t pattern_size() const { return pattern_count_; }
    const Eigen::Vector2f& pattern_point(size_t i) const { return pattern_[i]; }
    float spacing() const { return spacing_; }
    uint32_t passes_flown() const { return passes_; }
    // Chords too far from the estimate to be the platform's (EdgeEstimator::chord_distance2).
    uint32_t chords_refused() const { return chords_refused_; }
    // Edges fused on the way back to the centre (plan_or_descend's approach).
    uint32_t approach_edges() const { return approach_edges_; }
    // The measurement's chords, and how many fused ones the later chords outvoted (ChordLog).
    const ChordLog& chord_log() const { return chords_; }
    const PlatformDetector& detector() const { return detector_; }
    // The detector's thresholds as configure() derived them from the expected heights.
    const PlatformDetector::Config& detector_config() const { return config_.detector; }
    // The pass the planner chose last (axis 0 north, 1 east; direction +-1 along it).
    int planned_axis() const { return pass_axis_; }
    float planned_direction() const { return pass_dir_; }

    // The next pass's axis (pass_planner.hpp), or -1: known well enough to descend.
    int plan_next_axis() const;

private:
    // The estimator and the chord log from the same prior: the centre, and the pad's half side
    // as configured (SL_PAD_SIZE) with pad_half_sigma_m().
    void reset_estimate(const Eigen::Vector2f& centre, float centre_sigma_m);
    float pad_half_m() const { return 0.5f * config_.pad_size_m; }
    // The half side's prior sigma. A low top's upwind edge is blurred whichever way it is flown
    // (in wind its sensitive_reach, pass after pass), so its chords say little of the side, and a
    // prior of a tenth of the side let edges placed short by 0.2-0.4 m shrink it and carry the
    // error into the centre through the sharp downwind edge (3 m, 0.05-0.3 m in wind, seed 101:
    // the side 0.91 m, the centre 0.11 m off at 1.6 sigma). SL_PAD_SIZE is the pad as built,
    // known to centimetres: 2 % of the side (4 cm on 2 m) there. Thresholds of decimetres keep the
    // tenth: their edges are sharp and measure the side themselves.
    float pad_half_sigma_m() const { return (low_steps() ? 0.02f : 0.1f) * config_.pad_size_m; }
    void remake_pattern(int sweep);
    void begin_pass(int axis, float direction, const Eigen::Vector2f& through, float half_length, float speed);
    // approach_sigma_m: the sigma of the far edge the last chord left (0: none to meet again).
    void plan_or_descend(float approach_sigma_m = 0.f);
    // The Centre state's way back over that edge (plan_or_descend): its rise fused when the gate
    // agrees; at the rise (or over the centre without one) the descent goes on if the centre is
    // within the goal, else the planned pass is flown. Returns whether it left the Centre state.
    bool fly_approach(PlatformDetector::Edge edge, const Inputs& in);
    // Over the centre as estimated now, at the search height (the Centre state's hold).
    void hold_over_estimate();
    // A pass spent (a chord fused or refused, or one flown over chords that were not the pad's):
    // counted, its direction remembered so the axis is flown the other way next.
    void count_pass();
    // Horizontally this close to the hold counts as over it.
    static constexpr float kOverHoldM = 0.3f;
    // The edge line the detector's latest edge crossed, along the pass's axis.
    // *sigma: its standard deviation (edge_sigma, and the spread of a low top's segment end).
    // *reach: how far from the axis the edge was placed (sensitive_reach, or the rim); *across:
    // the part of it sideways (sensitive_reach's across).
    float edge_coordinate(bool rising, float speed, float* sigma, float* reach = nullptr,
                          float* across = nullptr) const;
    // The pass's rising edge, kept with what its reach was computed from ...
    void note_rise(float speed);
    // ... and placed again with the top's height this pass measured (a low top's only).
    void refresh_rise();
    // A chord: its two edge lines with their sigmas, the raw positions of its edges and its mean
    // cross position.
    void on_chord(float near_edge, float far_edge, float near_sigma, float far_sigma, float raw_rise, float raw_fall,
                  float cross, float across);
    bool reached(const Eigen::Vector3f& position, const Eigen::Vector3f& target) const;
    float search_z() const { return -config_.search_height_m; }
    // Thresholds of centimetres (SL_PLAT_HMIN under 0.4 m): a low top, seen only where the cone
    // reaches nearest (sensitive_reach), and tilted readings kept.
    bool low_steps() const { return config_.detector.on_step_m < 0.25f; }
    float edge_sigma(float speed) const;
    // One step's standard deviation (a low top's edge spreads by it times the reach's slope).
    float step_sigma() const;
    // A low top's fall's extra sigma for coming early (premature_fall_sigma), from the pass's
    // steps on the top; chord_m: how far the pass flew over it.
    float fall_doubt(float chord_m) const;
    float pass_half_length(int axis, float speed) const;
    // Whether the measurement's last chord along the axis was a low top's sideways one
    // (ChordJudge's): the wind's lean across it stays, so the next will be too.
    bool sideways(int axis) const { return axis_sideways_[axis]; }

    Config config_;
    PlatformDetector detector_;
    EdgeEstimator estimator_;
    ChordLog chords_;
    State state_ = State::Idle;
    Eigen::Vector2f pattern_[kMaxPatternPoints];
    size_t pattern_count_ = 0;
    size_t pattern_index_ = 0;
    float spacing_ = 1.f;
    float pattern_margin_ = 0.f;

    int pass_axis_ = 0;
    float pass_dir_ = 1.f;
    float last_dir_[2] = {-1.f, -1.f};
    float pass_speed_ = 1.f;
    bool pass_first_ = false;        // the search's own chord: midpoint only
    bool pass_passed_over_ = false;  // a chord of this pass was not the pad's (pass_span.hpp)
    Eigen::Vector3f pass_start_ = Eigen::Vector3f::Zero();
    Eigen::Vector3f pass_end_ = Eigen::Vector3f::Zero();
    bool pass_rise_seen_ = false;
    float pass_rise_ = 0.f;
    float pass_rise_sigma_ = 0.f;
    float pass_rise_raw_ = 0.f;
    float pass_cross_ = 0.f;
    float pass_rise_reach_ = 0.f;
    float pass_rise_across_ = 0.f;
    bool axis_sideways_[2] = {false, false};
    float pass_rise_radius_ = 0.f;
    Eigen::Vector2f pass_rise_lean_ = Eigen::Vector2f::Zero();
    float top_distance_ = 0.f;  // the sonar's latest reading of the top
    float top_step_ = 0.f;      // ... and the step it made (the platform's height)
    float top_mean_ = 0.f;      // ... averaged over the top's readings
    bool top_known_ = false;
    float pass_top_sum_ = 0.f;   // the pass's steps on the top since its rise (a low top's
    float pass_top_sum2_ = 0.f;  // fall may come early: fall_odds.hpp) ...
    uint16_t pass_top_n_ = 0;    // ... and how many
    uint32_t passes_ = 0;
    uint32_t chords_refused_ = 0;
    uint32_t approach_edges_ = 0;
    bool approach_pending_ = false;  // Centre: the way back's edge still to be met

    Eigen::Vector3f hold_ = Eigen::Vector3f::Zero();
    float flare_z_ = 0.f;
    uint64_t settle_start_us_ = 0;
    float settle_ref_ = 0.f;    // Centre: the ground reference on arrival over the estimate ...
    float settle_sum_ = 0.f;    // ... the steps read against it since ...
    uint8_t settle_count_ = 0;  // ... and how many
    uint64_t last_sonar_us_ = 0;
    float sonar_period_s_ = 0.05f;
    uint8_t search_misses_ = 0;
    uint8_t blind_sweeps_ = 0;  // sweeps of the pattern without a rising edge
    bool sweep_found_ = false;
};

}  // namespace sonar_landing
