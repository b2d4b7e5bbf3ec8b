#include "firmware/modules/sonar_landing/sonar_landing_controller.hpp"

#include <cmath>

#include "firmware/modules/sonar_landing/chord_judge.hpp"
#include "firmware/modules/sonar_landing/fall_odds.hpp"
#include "firmware/modules/sonar_landing/pass_planner.hpp"
#include "firmware/modules/sonar_landing/pass_span.hpp"

namespace sonar_landing {

namespace {
Eigen::Vector2f unit(int axis) { return axis == 0 ? Eigen::Vector2f(1.f, 0.f) : Eigen::Vector2f(0.f, 1.f); }
}  // namespace

const char* SonarLandingController::state_name(State s) {
    switch (s) {
        case State::Idle: return "idle";
        case State::Climb: return "climb";
        case State::Transit: return "transit";
        case State::Search: return "search";
        case State::PassStart: return "pass_start";
        case State::Pass: return "pass";
        case State::Centre: return "centre";
        case State::Descend: return "descend";
        case State::Land: return "land";
        case State::Done: return "done";
        case State::Failed: return "failed";
    }
    return "?";
}

void SonarLandingController::configure(const Config& config) {
    config_ = config;
    // High enough to clear the tallest platform by 0.8 m, low enough that the ground stays in
    // the sonar's range (with its margin and the mount's offset).
    const float lowest = config_.platform_max_height_m + 0.8f;
    const float highest = config_.sonar.max_range_m - config_.sonar.dead_zone_margin_m - 0.1f;
    config_.search_height_m = std::fmin(std::fmax(config_.search_height_m, lowest), highest);
    // The lowest platform must still clear the "on" threshold, with the hysteresis below it.
    config_.detector.on_step_m = std::fmin(config_.detector.on_step_m, 0.625f * config_.platform_min_height_m);
    config_.detector.off_step_m = std::fmin(config_.detector.off_step_m, 0.375f * config_.platform_min_height_m);
    // Thresholds of centimetres: a top of 0.2 m and more is judged against its own height too
    // (PlatformDetector::Config::tall_top_m), 0.1 m clear of the ground's few centimetres of
    // error. Thresholds of decimetres need not: the ground's error is a small part of them.
    config_.detector.tall_top_m = low_steps() ? 0.2f : 0.f;
    detector_.configure(config_.detector, config_.sonar);
}

void SonarLandingController::start(const Eigen::Vector3f& position) {
    // The footprint is smallest at the tallest platform, so that is the swath we can count on.
    const float distance_to_top = config_.search_height_m - config_.platform_max_height_m;
    const float footprint = config_.sonar.footprint_radius(distance_to_top);
    spacing_ = track_spacing(footprint, config_.pad_size_m, config_.overlap);
    pattern_margin_ = 0.5f * config_.pad_size_m + footprint;
    remake_pattern(0);
    pattern_index_ = 0;
    detector_.reset();
    detector_.reset_ground();
    reset_estimate(config_.area.centre, 0.5f * config_.area.size_m + pattern_margin_);
    passes_ = 0;
    chords_refused_ = 0;
    approach_edges_ = 0;
    approach_pending_ = false;
    search_misses_ = 0;
    blind_sweeps_ = 0;
    sweep_found_ = false;
    last_dir_[0] = last_dir_[1] = -1.f;
    top_distance_ = distance_to_top;
    top_step_ = config_.platform_max_height_m;
    top_mean_ = top_step_;
    top_known_ = false;
    last_sonar_us_ = 0;
    hold_ = Eigen::Vector3f(position.x(), position.y(), search_z());
    state_ = pattern_count_ > 0 ? State::Climb : State::Failed;
}

void SonarLandingController::remake_pattern(int sweep) {
    pattern_count_ =
        make_pattern(config_.pattern, config_.area, spacing_, pattern_margin_, pattern_, kMaxPatternPoints, sweep);
}

void SonarLandingController::reset_estimate(const Eigen::Vector2f& centre, float centre_sigma_m) {
    estimator_.reset(centre, centre_sigma_m, pad_half_m(), pad_half_sigma_m());
    chords_.reset(centre, centre_sigma_m, pad_half_m(), pad_half_sigma_m());
    axis_sideways_[0] = axis_sideways_[1] = false;
}

void SonarLandingController::hold_over_estimate() {
    const Eigen::Vector2f c = estimator_.centre();
    hold_ = Eigen::Vector3f(c.x(), c.y(), search_z());
}

void SonarLandingController::count_pass() {
    ++passes_;
    last_dir_[pass_axis_] = pass_dir_;
}

bool SonarLandingController::fly_approach(PlatformDetector::Edge edge, const Inputs& in) {
    const bool near = (in.position.head<2>() - hold_.head<2>()).norm() <= kOverHoldM;
    if (edge != PlatformDetector::Edge::Rising && !near) return false;
    approach_pending_ = false;
    if (edge == PlatformDetector::Edge::Rising) {
        float sigma = 0.f;
        const float speed = std::fmax(std::fabs(in.velocity(pass_axis_)), 0.1f);
        const float e = edge_coordinate(true, speed, &sigma);
        const float side = -pass_dir_;  // the edge the last chord left, flown back to
        if (estimator_.edge_distance2(pass_axis_, side, e, sigma) <= kChordGate1) {
            estimator_.add_edge(pass_axis_, side, e, sigma);
            ++approach_edges_;
        } else {
            ++chords_refused_;
        }
    }
    pass_dir_ = -pass_dir_;
    if (estimator_.centre_sigma() <= config_.centre_sigma_m) {
        hold_over_estimate();  // agreed and within the goal: on to the centre as it now is
        return false;
    }
    // Not seen, or not where the estimate said: the pass after all.
    plan_or_descend();
    return true;
}

bool SonarLandingController::reached(const Eigen::Vector3f& position, const Eigen::Vector3f& target) const {
    return (position - target).norm() <= config_.accept_radius_m;
}

float SonarLandingController::step_sigma() const {
    // A step is a reading against the ground reference of readings seconds earlier: the sonar's
    // noise and what the height estimate wandered since (1.5 cm over a 2.5 s chord, measured in
    // SITL), independent.
    constexpr float kWander = 0.015f;
    return std::sqrt(config_.sonar.noise_m * config_.sonar.noise_m + kWander * kWander);
}

float SonarLandingController::fall_doubt(float chord_m) const {
    // Thresholds of decimetres are far from a top's readings; a few readings say nothing of
    // their spread.
    if (!low_steps() || pass_top_n_ < 5) return 0.f;
    const float n = static_cast<float>(pass_top_n_);
    const float mean = pass_top_sum_ / n;
    const float var = std::fmax(pass_top_sum2_ / n - mean * mean, 0.f);
    // At least the sonar's own noise: a handful of readings can look steadier than it is.
    const float sd = std::fmax(std::sqrt(var), config_.sonar.noise_m);
    return premature_fall_sigma(mean, sd, detector_.fall_step_m(), chord_m);
}

float SonarLandingController::edge_sigma(float speed) const {
    // An edge falls anywhere between two readings: uniform over one sample's travel.
    const float travel = speed * sonar_period_s_;
    return std::sqrt(config_.edge_sigma_m * config_.edge_sigma_m + travel * travel / 12.f);
}

float SonarLandingController::pass_half_length(int axis, float speed) const {
    // Across the pad and the footprint on both sides, wherever the centre may still be, plus the
    // stretch over which the position controller slows before the pass's end (the far edge is
    // crossed at full speed) and room to confirm it.
    const float reach = estimator_.half_side() + config_.sonar.footprint_radius(top_distance_);
    const float doubt = std::fmin(3.f * estimator_.centre_sigma(axis), reach);
    return reach + doubt + 0.3f + speed / config_.position_gain;
}

void SonarLandingController::begin_pass(int axis, float direction, const Eigen::Vector2f& through, float half_length,
                                        float speed) {
    pass_axis_ = axis;
    pass_dir_ = direction;
    pass_speed_ = speed;
    const Eigen::Vector2f a = through - unit(axis) * (direction * half_length);
    const Eigen::Vector2f b = through + unit(axis) * (direction * half_length);
    pass_start_ = Eigen::Vector3f(a.x(), a.y(), search_z());
    pass_end_ = Eigen::Vector3f(b.x(), b.y(), search_z());
    pass_rise_seen_ = false;
    pass_first_ = false;
    pass_passed_over_ = false;
    state_ = State::PassStart;
}

int SonarLandingController::plan_next_axis() const {
    if (passes_ >= config_.max_passes) return -1;
    // Two chords at least: one alone never crossed both axes.
    const float goal = passes_ >= 2 ? config_.centre_sigma_m : 0.f;
    const bool midpoint_only[2] = {sideways(0), sideways(1)};
    return plan_next_pass(estimator_, edge_sigma(config_.fine_speed_m_s), goal, midpoint_only);
}

void SonarLandingController::plan_or_descend(float approach_sigma_m) {
    const int axis = plan_next_axis();
    if (axis < 0 && estimator_.centre_sigma() > 4.f * config_.centre_sigma_m) {
        // Out of passes and still far from sure (chords that disagree, or steps that were not
        // the platform): no descent on that; back to the pattern where it was.
        detector_.reset();
        passes_ = 0;
        state_ = State::Search;
        return;
    }
    // The way back to the centre crosses again the edge the last chord left (the same rim, the
    // other way, a few seconds on): where that one edge would bring the centre within the goal,
    // it is measured on the way instead of flying another pass, and the descent waits on it
    // (fly_approach). 3 m, 0.05-0.3 m in wind: seeds 158, 132, 113 and 111 had 0.030-0.032 m
    // after their third chord, and a fourth pass, 5-6 s more.
    const bool approach = axis >= 0 && low_steps() && approach_sigma_m > 0.f && passes_ >= 2 &&
                          estimator_.predicted_sigma_after_edge(pass_axis_, pass_dir_, approach_sigma_m) <=
                              config_.centre_sigma_m;
    if (axis < 0 || approach) {
        hold_over_estimate();
        settle_start_us_ = 0;
        state_ = State::Centre;
        approach_pending_ = approach;
        if (approach) pass_dir_ = -pass_dir_;  // flown back: edge_coordinate's direction
        return;
    }
    // Each axis is flown back and forth in turn: whatever lag is left in the edge positions
    // shifts a chord along its direction of flight, and opposite passes cancel it.
    const float direction = -last_dir_[axis];
    begin_pass(axis, direction, estimator_.centre(), pass_half_length(axis, config_.fine_speed_m_s),
               config_.fine_speed_m_s);
}

float SonarLandingController::edge_coordinate(bool rising, float speed, float* sigma, float* reach_out,
                                              float* across_out) const {
    // Moving along +dir, the cone's leading rim meets the near edge first and its trailing rim
    // leaves the far edge last, each footprint_radius(reading) from the axis. A low top seen
    // tilted shows only on the rim away from the lean (SonarGeometry::sensitive_reach): the part
    // of the footprint that leads (near edge) or trails (far edge) is then a segment's end, which
    // the reading's noise spreads along the pass.
    const float sign = rising ? pass_dir_ : -pass_dir_;
    const float r = config_.sonar.footprint_radius(detector_.edge_distance_m());
    const float threshold = rising ? config_.detector.on_step_m : config_.detector.off_step_m;
    float per_step = 0.f;
    float across = 0.f;
    // (A tall top, against thresholds of decimetres, shows over the whole footprint.)
    const float reach = low_steps() ? SonarGeometry::sensitive_reach(r, detector_.edge_lean(), unit(pass_axis_) * sign,
                                                                     top_mean_, threshold, &per_step, &across)
                                    : r;
    if (reach_out != nullptr) *reach_out = reach;
    if (across_out != nullptr) *across_out = across;
    float e = detector_.edge_position()(pass_axis_) + sign * reach;
    // A reading of the side wall places the edge exactly; one of the top or of the ground only
    // says the step fell since the previous reading: half a reading's travel back, on average.
    const float step = detector_.edge_step_m();
    const bool wall = step > 0.1f && step < top_step_ - 0.1f;
    if (!wall) e -= pass_dir_ * speed * 0.5f * sonar_period_s_;
    if (sigma != nullptr) {
        const float spread = step_sigma() * per_step;
        const float base = edge_sigma(speed);
        *sigma = std::sqrt(base * base + spread * spread);
    }
    return e;
}

void SonarLandingController::note_rise(float speed) {
    pass_rise_seen_ = true;
    pass_top_sum_ = 0.f;
    pass_top_sum2_ = 0.f;
    pass_top_n_ = 0;
    pass_rise_ = edge_coordinate(true, speed, &pass_rise_sigma_, &pass_rise_reach_, &pass_rise_across_);
    const Eigen::Vector2f& at = detector_.edge_position();
    pass_rise_raw_ = at(pass_axis_);
    pass_cross_ = at(1 - pass_axis_);
    pass_rise_radius_ = config_.sonar.footprint_radius(detector_.edge_distance_m());
    pass_rise_lean_ = detector_.edge_lean();
}

void SonarLandingController::refresh_rise() {
    // A low top's near edge is where the part of the cone that sees it leads, which depends on
    // the top's height: known at the rise only from earlier tops (or a guess), by the fall from
    // this one's own readings (a search flown tilted in wind read 6 cm for a 14 cm top: its near
    // edge came out 1.4 m short).
    if (!low_steps()) return;
    float per_step = 0.f;
    const float reach = SonarGeometry::sensitive_reach(pass_rise_radius_, pass_rise_lean_, unit(pass_axis_) * pass_dir_,
                                                       top_mean_, config_.detector.on_step_m, &per_step,
                                                       &pass_rise_across_);
    pass_rise_ += pass_dir_ * (reach - pass_rise_reach_);
    pass_rise_reach_ = reach;
    const float spread = step_sigma() * per_step;
    const float base = edge_sigma(pass_speed_);
    pass_rise_sigma_ = std::sqrt(base * base + spread * spread);
}

void SonarLandingController::on_chord(float near_edge, float far_edge, float near_sigma, float far_sigma,
                                      float raw_rise, float raw_fall, float cross, float across) {
    Chord c;
    c.axis = pass_axis_;
    c.direction = pass_dir_;
    c.near_edge = near_edge;
    c.far_edge = far_edge;
    c.near_sigma = near_sigma;
    c.far_sigma = far_sigma;
    c.sampling_sigma = edge_sigma(pass_speed_);
    c.low_steps = low_steps();
    c.raw_rise = raw_rise;
    c.raw_fall = raw_fall;
    c.cross = cross;
    c.footprint_m = config_.sonar.footprint_radius(top_distance_);
    c.first = pass_first_;
    c.across_m = across;
    c.pad_half_m = pad_half_m();
    c.pad_half_sigma_m = pad_half_sigma_m();
    const ChordVerdict v = judge_chord(estimator_, c);
    if (low_steps() && !pass_first_ && !could_be_the_pad(estimator_, pass_axis_, v) &&
        pad_still_ahead(estimator_, pass_axis_, pass_dir_, config_.sonar.footprint_radius(top_distance_), raw_fall)) {
        // Not the platform's (a step of the height's wander or a turn's tilt at the pass's start,
        // metres from an estimate known to centimetres): the pass flies on, as the pad it was
        // planned across is still ahead; ending it there cost a whole pass (3 m, 0.05-0.3 m in
        // wind, seeds 147 and 185: 0.6 m chords 3 m off, and a fourth pass, 5 s more). A refused
        // one is logged all the same: later chords may outvote the estimate that refused it.
        // Thresholds of decimetres: no tilt makes such a step (a chord off the estimate there is
        // the fix's noise: on a 0.5 m fix, flying on made 8 of 100 full missions' landings 1-4 s
        // slower).
        if (v.use == ChordUse::Refused) {
            ++chords_refused_;
            chords_.add(pass_axis_, v, false);
            chords_.refit(&estimator_);
        }
        pass_passed_over_ = true;
        pass_rise_seen_ = false;
        return;
    }
    // Known from this chord on: the planner's prediction for the axis (a lean measured at the
    // pass's end would be the braking's, along the other axis).
    axis_sideways_[pass_axis_] = v.sideways;
    switch (v.use) {
        case ChordUse::Edges:
            estimator_.add_edge(pass_axis_, -1.f, v.low, v.low_sigma);
            estimator_.add_edge(pass_axis_, 1.f, v.high, v.high_sigma);
            break;
        case ChordUse::Midpoint: estimator_.add_midpoint(pass_axis_, v.midpoint, v.midpoint_sigma); break;
        case ChordUse::Refused: ++chords_refused_; break;  // planned again
    }
    // Judged again against all the others: a wrong chord fused early is dropped once the later
    // ones outvote it, and the ones it had refused are fused (ChordLog).
    chords_.add(pass_axis_, v, v.use != ChordUse::Refused);
    chords_.refit(&estimator_);
    count_pass();
    // A full chord's far edge can be met again on the way back; a midpoint's edges are the
    // model's as much as the pad's.
    plan_or_descend(v.use == ChordUse::Edges ? far_sigma : 0.f);
}

SonarLandingController::Outputs SonarLandingController::update(const Inputs& in) {
    Outputs out;
    const Eigen::Vector2f here = in.position.head<2>();
    PlatformDetector::Edge edge = PlatformDetector::Edge::None;
    if (in.sonar_updated) {
        const uint64_t age_us = static_cast<uint64_t>(std::fmax(in.sonar_age_s, 0.f) * 1e6f);
        const uint64_t taken_us = in.now_us > age_us ? in.now_us - age_us : 0;
        if (last_sonar_us_ != 0 && taken_us > last_sonar_us_) {
            sonar_period_s_ = std::fmin(std::fmax(static_cast<float>(taken_us - last_sonar_us_) * 1e-6f, 0.01f), 0.2f);
        }
        last_sonar_us_ = taken_us;
        // Where the cone's axis met the ground's level when the reading was taken: the vehicle's
        // position then, plus the lean of the axis with the body's tilt (a tilt of 5 degrees, in
        // wind or braking, moves it 0.2 m at 2.5 m).
        const float depth = in.sonar_valid ? in.sonar_distance_m : -in.position.z();
        const Eigen::Vector2f lean = in.body_down.z() > 0.5f ? Eigen::Vector2f(in.body_down.head<2>() / in.body_down.z())
                                                             : Eigen::Vector2f::Zero();
        const float age = std::fmax(in.sonar_age_s, 0.f);
        const Eigen::Vector2f taken = here - in.velocity.head<2>() * age + lean * depth;
        // Over flat ground a tilted cone reads its nearest echo projected on its axis: the ray
        // at its rim on the side away from the lean (flat_ground_factor), not the vertical ray.
        // That, not the height, is what a step is measured from; tilted more than in turns and
        // hard braking, or climbing, the reading is no evidence.
        const float tilt = std::acos(std::fmin(std::fmax(in.body_down.z(), -1.f), 1.f));
        const float seen = config_.sonar.flat_ground_factor(tilt);
        const float ground = -(in.position.z() - in.velocity.z() * age) * seen;  // the height then
        // Only a low platform needs that care: a tall one's step dwarfs those centimetres, and
        // skipping the readings of a turn would move its edges to the turn's end. A low one's
        // edges seen tilted are placed by sensitive_reach, so braking at a pass's end (0.12 rad)
        // and hovering in a 5 m/s wind (0.09 rad) still count: 0.1 rad made its falls late by
        // metres there, and the wind's search blind.
        const float max_tilt = low_steps() ? 0.3f : 0.5f;
        const bool steady = tilt <= max_tilt && std::fabs(in.velocity.z()) < 0.5f;
        edge = detector_.update(in.sonar_distance_m, in.sonar_valid && steady, ground, taken, lean);
        if (state_ == State::Centre && settle_start_us_ != 0 && in.sonar_valid && steady &&
            config_.sonar.usable(in.sonar_distance_m) && settle_count_ < 255) {
            settle_sum_ += ground - in.sonar_distance_m - settle_ref_;
            ++settle_count_;
        }
        // Every step on the top, whatever its value, for how likely an early fall was.
        if (state_ == State::Pass && pass_rise_seen_ && detector_.on_platform() && in.sonar_valid && steady &&
            config_.sonar.usable(in.sonar_distance_m) && pass_top_n_ < 0xFFFF) {
            const float st = detector_.last_step_m();
            pass_top_sum_ += st;
            pass_top_sum2_ += st * st;
            ++pass_top_n_;
        }
        // The top's distance sets the footprint; a reading that already sees the ground again
        // (the first of a falling edge's confirming run) is not one.
        if (detector_.on_platform() && in.sonar_valid && config_.sonar.usable(in.sonar_distance_m) &&
            detector_.last_step_m() > std::fmax(config_.detector.on_step_m, detector_.fall_step_m())) {
            top_distance_ = in.sonar_distance_m;
            top_step_ = detector_.last_step_m();
            // The top's height averaged over readings: a low one's reach depends on it
            // (sensitive_reach), and one reading is a centimetre off.
            top_mean_ = top_known_ ? top_mean_ + 0.1f * (top_step_ - top_mean_) : top_step_;
            top_known_ = true;
        }
    }

    switch (state_) {
        case State::Idle:
        case State::Done:
        case State::Failed:
            out.setpoint = in.position;
            break;

        case State::Climb:
            out.setpoint = hold_;
            out.speed_limit_m_s = config_.search_speed_m_s;
            if (reached(in.position, hold_)) state_ = State::Transit;
            break;

        case State::Transit: {
            const Eigen::Vector2f& wp = pattern_[0];
            out.setpoint = Eigen::Vector3f(wp.x(), wp.y(), search_z());
            out.speed_limit_m_s = config_.cruise_speed_m_s;
            // Slow at the end, so the first leg starts straight (a chord flown while turning has
            // no midpoint on the centre line).
            if ((in.position - out.setpoint).norm() <= 1.f && in.velocity.norm() <= 0.5f * config_.search_speed_m_s) {
                pattern_index_ = 0;
                // What the cruise made of the steps is not trusted: the search starts off the
                // platform (its first point is outside the region by the pad and a footprint).
                detector_.reset();
                state_ = State::Search;
            }
            break;
        }

        case State::Search: {
            const Eigen::Vector2f& wp = pattern_[pattern_index_];
            out.setpoint = Eigen::Vector3f(wp.x(), wp.y(), search_z());
            out.speed_limit_m_s = config_.search_speed_m_s;
            if (edge == PlatformDetector::Edge::Rising) {
                sweep_found_ = true;
                const Eigen::Vector2f hit = detector_.edge_position();
                const float r = config_.sonar.footprint_radius(top_distance_);
                const float reach = pad_half_m() + r;
                const Eigen::Vector2f leg = pattern_index_ > 0 ? Eigen::Vector2f(wp - pattern_[pattern_index_ - 1])
                                                               : Eigen::Vector2f(wp - hit);
                const int axis = std::fabs(leg.x()) >= std::fabs(leg.y()) ? 0 : 1;
                // The leg is the first pass only if the vehicle flies straight along it.
                const Eigen::Vector2f v = in.velocity.head<2>();
                const bool aligned = std::fabs(leg(1 - axis)) <= 0.01f * leg.norm() && leg.norm() > 0.f &&
                                     std::fabs(v(1 - axis)) <= 0.5f * std::fabs(v(axis));
                const float dir = leg(axis) >= 0.f ? 1.f : -1.f;
                Eigen::Vector2f guess = hit;
                if (aligned) guess(axis) += dir * reach;
                reset_estimate(guess, reach);
                passes_ = 0;
                last_dir_[0] = last_dir_[1] = -1.f;
                if (aligned) {
                    // The search leg is the first pass: it goes on across the pad.
                    begin_pass(axis, dir, hit, 0.f, config_.search_speed_m_s);
                    const Eigen::Vector2f end = hit + unit(axis) * (dir * (2.f * reach + 0.5f +
                                                                           config_.search_speed_m_s / config_.position_gain));
                    pass_end_ = Eigen::Vector3f(end.x(), end.y(), search_z());
                    note_rise(config_.search_speed_m_s);
                    state_ = State::Pass;
                } else {
                    begin_pass(0, 1.f, hit, 2.f * reach + 0.5f + config_.search_speed_m_s / config_.position_gain,
                               config_.search_speed_m_s);
                }
                pass_first_ = true;
                break;
            }
            if ((in.position - out.setpoint).norm() <= 1.f) {
                if (++pattern_index_ >= pattern_count_) {
                    // Nothing found: fly the pattern once more (a platform seen through noise
                    // dropouts), then give up.
                    pattern_index_ = 0;
                    if (++search_misses_ >= 2) {
                        state_ = State::Failed;
                    } else if (!sweep_found_) {
                        // Nothing seen on the whole sweep: flown again half a strip over
                        // (make_pattern's sweep), as in wind a low top at a strip's border can
                        // lie beyond what the leaning cone sees. A sweep that found the platform
                        // (and lost it in the passes) is flown again as it was: it sees it there.
                        remake_pattern(++blind_sweeps_);
                    }
                    sweep_found_ = false;
                }
            }
            break;
        }

        case State::PassStart:
            out.setpoint = pass_start_;
            out.speed_limit_m_s = config_.search_speed_m_s;
            // No need to stop there: the run-up to the near edge straightens the path.
            if ((in.position - pass_start_).norm() <= 2.f * config_.accept_radius_m) {
                detector_.reset();  // the pass starts off the platform by construction
                state_ = State::Pass;
            }
            break;

        case State::Pass: {
            out.setpoint = pass_end_;
            out.speed_limit_m_s = pass_speed_;
            const Eigen::Vector2f at = detector_.edge_position();
            if (edge == PlatformDetector::Edge::Rising || edge == PlatformDetector::Edge::Rerise) {
                note_rise(pass_speed_);
            } else if (edge == PlatformDetector::Edge::Falling && pass_rise_seen_) {
                refresh_rise();
                float fall_sigma = 0.f;
                float fall_across = 0.f;
                const float fall = edge_coordinate(false, pass_speed_, &fall_sigma, nullptr, &fall_across);
                const float doubt = fall_doubt(std::fabs(at(pass_axis_) - pass_rise_raw_));
                // The larger, not the sum: the spread and the early fall are both the step's error.
                fall_sigma = std::fmax(fall_sigma, doubt);
                on_chord(pass_rise_, fall, pass_rise_sigma_, fall_sigma, pass_rise_raw_, at(pass_axis_),
                         0.5f * (pass_cross_ + at(1 - pass_axis_)), std::fmin(pass_rise_across_, fall_across));
                break;
            }
            if (reached(in.position, pass_end_)) {
                if (pass_passed_over_) {
                    // Only chords that were not the pad's: the pass is spent all the same.
                    count_pass();
                    plan_or_descend();
                } else {
                    // Crossed without a complete chord: back to the pattern where it was.
                    state_ = State::Search;
                }
            }
            break;
        }

        case State::Centre: {
            out.setpoint = hold_;
            out.speed_limit_m_s = config_.search_speed_m_s;
            if (approach_pending_ && fly_approach(edge, in)) break;
            // Near the estimate and the platform under the sonar: descend, and finish converging
            // on the way down.
            const bool near = (here - hold_.head<2>()).norm() <= kOverHoldM && std::fabs(in.position.z() - hold_.z()) < 0.3f;
            if (!near) break;
            // Arriving over a top of centimetres after a fall seen on it (its readings dip
            // through the "off" threshold), the detector needs a few readings to see it again:
            // half a second over the estimate before it is judged off the pad.
            // The detector, once off, lets its reference creep up to such a top: the readings
            // of that half second are judged against the reference as it was on arrival, their
            // mean (a tenth of one reading's noise) against the "off" threshold.
            if (settle_start_us_ == 0) {
                settle_start_us_ = in.now_us;
                settle_ref_ = detector_.ground_reference_m();
                settle_sum_ = 0.f;
                settle_count_ = 0;
            }
            const bool judged = !low_steps() || in.now_us - settle_start_us_ >= 500000u;
            const bool settled_on = low_steps() && judged && settle_count_ >= 5 &&
                                    settle_sum_ / static_cast<float>(settle_count_) > config_.detector.off_step_m;
            if (detector_.on_platform() || settled_on) {
                flare_z_ = in.position.z() + top_distance_ - config_.flare_height_m;
                settle_start_us_ = in.now_us;
                state_ = State::Descend;
            } else if (judged) {
                // The estimate is off the pad (a disturbed pass): measure again from here.
                const float r = config_.sonar.footprint_radius(top_distance_);
                const float reach = pad_half_m() + r;
                reset_estimate(hold_.head<2>(), reach);
                passes_ = 0;
                begin_pass(0, 1.f, hold_.head<2>(), 2.f * reach + 0.5f + config_.search_speed_m_s / config_.position_gain,
                           config_.fine_speed_m_s);
                pass_first_ = true;
            }
            break;
        }

        case State::Descend: {
            // Down over the estimate in position control to flare height above the top, then the
            // Land mode. It holds where it starts, so it starts only over the centre, still: until
            // then the descent waits at the flare height (a looser radius after a while, so a
            // gusty hover does not hold it up for ever). Converged, the setpoint goes a metre below
            // the flare point, so the vehicle passes it at speed instead of creeping up to it.
            if (in.sonar_updated && detector_.on_platform() && in.sonar_valid &&
                config_.sonar.usable(in.sonar_distance_m) && detector_.last_step_m() > config_.detector.on_step_m) {
                flare_z_ = 0.8f * flare_z_ + 0.2f * (in.position.z() + in.sonar_distance_m - config_.flare_height_m);
            }
            const bool patient = in.now_us - settle_start_us_ > 6000000u;
            const float radius = patient ? 2.5f * config_.hover_radius_m : config_.hover_radius_m;
            const bool over = (here - hold_.head<2>()).norm() <= radius && in.velocity.head<2>().norm() < 0.1f;
            out.setpoint = Eigen::Vector3f(hold_.x(), hold_.y(), over ? flare_z_ + 1.f : flare_z_);
            out.speed_limit_m_s = config_.descend_speed_m_s;
            if (over && in.position.z() >= flare_z_ - 0.05f) state_ = State::Land;
            break;
        }

        case State::Land:
            out.setpoint = Eigen::Vector3f(hold_.x(), hold_.y(), in.position.z());
            out.request_land = true;
            if (in.landed) {
                out.request_disarm = true;
                if (!in.armed) state_ = State::Done;
            }
            break;
    }
    if (state_ == State::Idle || state_ == State::Done || state_ == State::Failed) out.setpoint = in.position;
    return out;
}

}  // namespace sonar_landing
