#pragma once
#include <cstdint>

#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/modules/param_cache.hpp"
#include "firmware/modules/position_control/position_controller.hpp"
#include "firmware/msg/position_control_status.hpp"
#include "firmware/msg/position_setpoint.hpp"
#include "firmware/msg/velocity_setpoint.hpp"
#include "firmware/msg/vehicle_local_position.hpp"
#include "hal/clock.hpp"

namespace position_control {

// The course's position controller as a task: position_setpoint + vehicle_local_position ->
// velocity_setpoint (POS_GAIN, limited to POS_MAX_SPEED or the setpoint's own limit, with the
// setpoint's feed-forward) and position_control_status (goal reached within POS_ACCEPT_RAD). A
// setpoint older than POS_SP_TIMEOUT is not acted on: the control module then holds.
class PositionControlModule {
public:
    static constexpr uint16_t kRateHz = 50;

    PositionControlModule(const core::Topic<msg::PositionSetpoint>& setpoint,
                          const core::Topic<msg::VehicleLocalPosition>& position,
                          core::Topic<msg::VelocitySetpoint>& velocity, core::Topic<msg::PositionControlStatus>& status,
                          core::ParamRegistry& params, const hal::Clock& clock);
    bool init();
    void update();
    const PositionController& controller() const { return controller_; }

private:
    core::Subscription<msg::PositionSetpoint> setpoint_;
    core::Subscription<msg::VehicleLocalPosition> position_;
    core::Topic<msg::VelocitySetpoint>& velocity_;
    core::Topic<msg::PositionControlStatus>& status_;
    core::ParamRegistry& registry_;
    const hal::Clock& clock_;
    modules::ParamTable table_;
    core::ParamHandle handles_[4];
    PositionController controller_;
    uint64_t setpoint_time_us_ = 0;
};

}  // namespace position_control
