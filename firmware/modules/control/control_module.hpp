#pragma once
#include <cstdint>

#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/modules/control/attitude_controller.hpp"
#include "firmware/modules/control/mixer.hpp"
#include "firmware/modules/control/rate_controller.hpp"
#include "firmware/modules/control/velocity_controller.hpp"
#include "firmware/modules/param_cache.hpp"
#include "firmware/msg/actuator_controls.hpp"
#include "firmware/msg/actuator_outputs.hpp"
#include "firmware/msg/attitude_setpoint.hpp"
#include "firmware/msg/rates_setpoint.hpp"
#include "firmware/msg/vehicle_attitude.hpp"
#include "firmware/msg/vehicle_command.hpp"
#include "firmware/msg/vehicle_land_detected.hpp"
#include "firmware/msg/vehicle_local_position.hpp"
#include "firmware/msg/vehicle_status.hpp"
#include "firmware/msg/velocity_setpoint.hpp"
#include "hal/clock.hpp"

namespace control {

// The inner loops and the flight modes, one task at the base rate:
//   vehicle_command -> mode (Disarmed, Idle, Takeoff, Hold, Offboard, Land), vehicle_status
//   mode + velocity_setpoint (Offboard) -> velocity PID -> thrust vector -> attitude setpoint ->
//   attitude P -> body-rate PID -> quad-X mixer -> actuator_outputs (the app writes the motors).
// Commands that do not fit the mode (disarm in flight, arm in the air) are refused and counted.
// Offboard without a fresh velocity setpoint falls back to Hold; Land disarms once the land
// detector says landed.
class ControlModule {
public:
    static constexpr uint16_t kRateHz = 250;

    struct Topics {
        const core::Topic<msg::VehicleCommand, 8>& command;
        const core::Topic<msg::VelocitySetpoint>& velocity_setpoint;
        const core::Topic<msg::VehicleLocalPosition>& local_position;
        const core::Topic<msg::VehicleAttitude>& attitude;
        const core::Topic<msg::VehicleLandDetected>& land_detected;
        core::Topic<msg::VehicleStatus>& status;
        core::Topic<msg::AttitudeSetpoint>& attitude_setpoint;
        core::Topic<msg::RatesSetpoint>& rates_setpoint;
        core::Topic<msg::ActuatorControls>& actuator_controls;
        core::Topic<msg::ActuatorOutputs>& actuator_outputs;
    };

    ControlModule(const Topics& topics, core::ParamRegistry& params, const hal::Clock& clock);
    bool init();
    void update();

    msg::VehicleStatus::Mode mode() const { return mode_; }
    uint32_t commands_rejected() const { return rejected_; }

private:
    using Mode = msg::VehicleStatus::Mode;
    void refresh_params();
    void handle(const msg::VehicleCommand& cmd);
    void enter(Mode m);
    bool airborne() const;
    Eigen::Vector3f hold_velocity(const Eigen::Vector3f& target) const;

    core::Subscription<msg::VehicleCommand> command_;
    core::Subscription<msg::VelocitySetpoint> velocity_sp_;
    core::Subscription<msg::VehicleLocalPosition> local_position_;
    core::Subscription<msg::VehicleAttitude> attitude_;
    core::Subscription<msg::VehicleLandDetected> land_;
    core::Topic<msg::VehicleStatus>& status_;
    core::Topic<msg::AttitudeSetpoint>& attitude_sp_out_;
    core::Topic<msg::RatesSetpoint>& rates_sp_out_;
    core::Topic<msg::ActuatorControls>& controls_out_;
    core::Topic<msg::ActuatorOutputs>& outputs_out_;
    core::ParamRegistry& registry_;
    const hal::Clock& clock_;
    modules::ParamTable table_;
    core::ParamHandle handles_[25];

    VelocityController velocity_;
    AttitudeController attitude_ctrl_;
    RateController rate_;
    QuadXMixer mixer_;

    Mode mode_ = Mode::Disarmed;
    bool takeoff_done_ = false;
    uint32_t rejected_ = 0;
    Eigen::Vector3f position_ = Eigen::Vector3f::Zero();
    Eigen::Vector3f velocity_est_ = Eigen::Vector3f::Zero();
    Eigen::Vector3f hold_ = Eigen::Vector3f::Zero();  // Hold/Land/Takeoff target (Takeoff: z is the goal)
    float hold_yaw_ = 0.f;
    float yaw_ = 0.f;
    float takeoff_height_ = 0.f;
    Eigen::Vector3f last_rates_ = Eigen::Vector3f::Zero();
    Eigen::Vector3f rate_derivative_ = Eigen::Vector3f::Zero();
    uint64_t velocity_sp_time_us_ = 0;
    // Cached parameters.
    float hover_ = 0.5f, hold_gain_ = 1.f, takeoff_speed_ = 1.5f, land_speed_ = 0.7f, sp_timeout_ = 0.5f;
    float idle_ = 0.05f;
};

}  // namespace control
