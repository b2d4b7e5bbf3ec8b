#pragma once
#include <cstdint>

#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/core/param_set.hpp"
#include "firmware/modules/position_control/position_controller.hpp"
#include "firmware/msg/position_control_status.hpp"
#include "firmware/msg/position_setpoint.hpp"
#include "firmware/msg/velocity_setpoint.hpp"
#include "firmware/msg/vehicle_local_position.hpp"
#include "hal/clock.hpp"
#include "firmware/modules/module_context.hpp"

namespace position_control {

// The course's position controller as a task: position_setpoint + vehicle_local_position ->
// velocity_setpoint (POS_GAIN, limited to POS_MAX_SPEED or the setpoint's own limit, with the
// setpoint's feed-forward) and position_control_status (goal reached within POS_ACCEPT_RAD). A
// setpoint older than POS_SP_TIMEOUT is not acted on: the control module then holds.
class PositionControlModule {
public:
    // Every parameter of the module, named as the table in the .cpp names it.
    struct Params {
        core::FloatParam gain;        // POS_GAIN
        core::FloatParam accept_rad;  // POS_ACCEPT_RAD
        core::FloatParam max_speed;   // POS_MAX_SPEED
        core::FloatParam sp_timeout;  // POS_SP_TIMEOUT
    };

    static constexpr uint16_t kRateHz = 50;

    explicit PositionControlModule(const modules::ModuleContext& context);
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
    core::ParamBinding params_;
    Params p_;
    PositionController controller_;
    uint64_t setpoint_time_us_ = 0;
};

}  // namespace position_control
