#pragma once
#include <string>

#include <Eigen/Core>

#include "sim_host/world/outcome_limits.hpp"

namespace sitl {

struct RefereeInput;

using OutcomeLimits = sim::OutcomeLimits;

// How a run ended, judged from the truth only: a crash or a flyaway whenever it happened (the
// first one seen names the reason), else success as the mission's own criterion says, else what
// the vehicle was doing at the end. A vehicle touching a surface but still armed (or sliding)
// is none of safe and airborne: it is its own class.
enum class Outcome { Success,
                     Safe,
                     Crash,
                     Flyaway,
                     Airborne,
                     LandedArmed };
const char* outcome_name(Outcome outcome);

class OutcomeJudge {
public:
    explicit OutcomeJudge(const OutcomeLimits& limits) : limits_(limits) {}

    void observe(const RefereeInput& in);
    // The mission's success and whether the run hit its time limit decide among the rest.
    Outcome outcome(bool mission_success) const;
    std::string reason(bool mission_success, bool timed_out) const;

    bool crashed() const { return crashed_; }
    bool flew_away() const { return flew_away_; }

private:
    OutcomeLimits limits_;
    bool started_ = false;
    Eigen::Vector2d home_ = Eigen::Vector2d::Zero();
    bool airborne_seen_ = false;
    bool was_touching_ = true;  // it starts standing on the ground
    double previous_down_speed_ = 0;
    bool crashed_ = false;
    bool flew_away_ = false;
    std::string why_;  // of the first crash or flyaway
    // The last instant observed.
    bool touching_ = false;
    bool armed_ = false;
    double speed_ = 0;
};

}  // namespace sitl
