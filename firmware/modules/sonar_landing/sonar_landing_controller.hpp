#pragma once
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>

#include "firmware/modules/sonar_landing/platform_detector.hpp"
#include "firmware/modules/sonar_landing/search_pattern.hpp"

namespace sonar_landing {

// The sonar-only search and landing (course chapter 2) as a state machine over plain inputs:
//   Climb -> Search (pattern) --rising edge--> pass along north (coarse) -> pass along east through
//   the first chord's midpoint (fine) -> pass along north through the new centre (fine) -> Centre
//   (hover over the estimate, platform confirmed under the vehicle) -> Land (asks the control
//   module to land) -> Done once the land detector says landed.
// Each pass crosses the whole platform; the midpoint of its rising and falling edges is the centre
// along the pass, whatever the track's offset, because the detection region (pad grown by the
// footprint) is symmetric about both of the pad's axes. A pass that sees no platform sends the
// search back to the pattern.
class SonarLandingController {
public:
    struct Config {
        SearchArea area;
        PatternType pattern = PatternType::LawnMower;
        SonarGeometry sonar;
        PlatformDetector::Config detector;
        float search_height_m = 3.5f;   // above the ground (take-off level)
        float pad_size_m = 2.f;
        float platform_max_height_m = 1.3f;
        float overlap = 0.8f;
        float search_speed_m_s = 2.f;
        float coarse_speed_m_s = 1.f;
        float fine_speed_m_s = 0.4f;
        float accept_radius_m = 0.25f;
        float settle_time_s = 2.f;
    };
    struct Inputs {
        uint64_t now_us = 0;
        Eigen::Vector3f position = Eigen::Vector3f::Zero();  // NED
        float sonar_distance_m = 0.f;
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
    enum class State : uint8_t { Idle, Climb, Search, PassStart, Pass, Centre, Land, Done, Failed };

    static constexpr size_t kMaxPatternPoints = 64;

    void configure(const Config& config);
    // Starts over: builds the pattern, climbs to search height above the vehicle's position.
    void start(const Eigen::Vector3f& position);
    Outputs update(const Inputs& in);

    State state() const { return state_; }
    static const char* state_name(State s);
    const Eigen::Vector2f& centre_estimate() const { return centre_; }
    size_t pattern_size() const { return pattern_count_; }
    const Eigen::Vector2f& pattern_point(size_t i) const { return pattern_[i]; }
    float spacing() const { return spacing_; }
    uint32_t passes_flown() const { return passes_; }
    const PlatformDetector& detector() const { return detector_; }

private:
    // A straight pass over the platform: pass_axis_ 0 is north, 1 is east.
    void begin_pass(int axis, const Eigen::Vector2f& through, float speed);
    bool reached(const Eigen::Vector3f& position, const Eigen::Vector3f& target) const;
    float search_z() const { return -config_.search_height_m; }

    Config config_;
    PlatformDetector detector_;
    State state_ = State::Idle;
    Eigen::Vector2f pattern_[kMaxPatternPoints];
    size_t pattern_count_ = 0;
    size_t pattern_index_ = 0;
    float spacing_ = 1.f;
    float pass_half_length_ = 3.f;

    int pass_axis_ = 0;
    int pass_number_ = 0;  // 0: coarse north, 1: fine east, 2: fine north
    float pass_speed_ = 1.f;
    Eigen::Vector3f pass_start_ = Eigen::Vector3f::Zero();
    Eigen::Vector3f pass_end_ = Eigen::Vector3f::Zero();
    bool pass_rise_seen_ = false;
    float pass_rise_ = 0.f;
    uint32_t passes_ = 0;

    Eigen::Vector2f first_hit_ = Eigen::Vector2f::Zero();
    Eigen::Vector2f centre_ = Eigen::Vector2f::Zero();
    Eigen::Vector3f hold_ = Eigen::Vector3f::Zero();
    uint64_t settle_start_us_ = 0;
    bool settling_ = false;
    uint8_t search_misses_ = 0;
};

}  // namespace sonar_landing
