#pragma once
#include <cstdint>

#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/modules/param_cache.hpp"
#include "firmware/modules/tracking/constant_velocity_model.hpp"
#include "firmware/msg/target_position_ned.hpp"
#include "firmware/msg/target_position_ned_filtered.hpp"
#include "hal/clock.hpp"

namespace tracking {

// The target tracker task: predicts the 6-state constant-velocity filter every run, corrects it
// on each new target_position_ned with that detection's covariance, and publishes the estimate
// on target_position_ned_filtered. The system noise comes from the TRK_SIG_* parameters; the
// filter is re-discretised (Van Loan) only when one of them really changes.
class TargetTracker {
public:
    static constexpr uint16_t kRateHz = 50;
    static constexpr float kNoiseTolerance = 1e-5f;  // relative, see noise_changed()

    TargetTracker(const core::Topic<msg::TargetPositionNed>& detections,
                  core::Topic<msg::TargetPositionNedFiltered>& estimate, core::ParamRegistry& params,
                  const hal::Clock& clock);

    bool init();
    void update();

    const TargetFilter& filter() const { return filter_; }
    unsigned discretisations() const { return filter_.discretisations(); }
    uint32_t rejected() const { return rejected_; }

private:
    void refresh_params();
    void initialise_at(const Eigen::Vector3f& position);
    bool fresh(uint64_t now_us) const;  // corrected within TRK_LOST_TIME of now_us

    core::Subscription<msg::TargetPositionNed> detections_;
    core::Topic<msg::TargetPositionNedFiltered>& estimate_;
    core::ParamRegistry& registry_;
    const hal::Clock& clock_;
    modules::ParamTable table_;
    core::ParamHandle handles_[9];

    TargetFilter filter_;
    TargetFilter::StateVector noise_ = TargetFilter::StateVector::Zero();
    bool initialised_ = false;
    bool configured_ = false;
    uint64_t last_correction_us_ = 0;
    uint32_t corrections_ = 0;
    uint32_t rejected_ = 0;
};

}  // namespace tracking
