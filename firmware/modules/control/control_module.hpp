#pragma once
#include <cstdint>

#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/modules/control/attitude_controller.hpp"
#include "firmware/modules/control/mixer.hpp"
#include "firmware/modules/control/range_rate.hpp"
#include "firmware/modules/control/rate_controller.hpp"
#include "firmware/modules/control/velocity_controller.hpp"
#include "firmware/core/param_set.hpp"
#include "firmware/msg/actuator_controls.hpp"
#include "firmware/msg/actuator_outputs.hpp"
#include "firmware/msg/attitude_setpoint.hpp"
#include "firmware/msg/distance_sensor.hpp"
#include "firmware/msg/rates_setpoint.hpp"
#include "firmware/msg/vehicle_attitude.hpp"
#include "firmware/msg/vehicle_command.hpp"
#include "firmware/msg/vehicle_land_detected.hpp"
#include "firmware/msg/vehicle_local_position.hpp"
#include "firmware/msg/vehicle_status.hpp"
#include "firmware/msg/velocity_setpoint.hpp"
#include "hal/clock.hpp"
#include "firmware/modules/base_rate.hpp"
#include "firmware/modules/module_context.hpp"

namespace control {

// The inner loops and the flight modes, one task at the base rate:
//   vehicle_command -> mode (Disarmed, Idle, Takeoff, Hold, Offboard, Land, Descend), vehicle_status
//   mode + velocity_setpoint (Offboard) -> velocity PID -> thrust vector -> attitude setpoint ->
//   attitude P -> body-rate PID -> quad-X mixer -> actuator_outputs (the app writes the motors).
// Commands that do not fit the mode (disarm in flight, arm in the air) are refused and counted.
// Offboard without a fresh velocity setpoint falls back to Hold; Land disarms once the land
// detector says landed.
class ControlModule {
public:
    // Every parameter of the module, named as the table in the .cpp names it.
    struct Params {
        core::FloatParam hover_thr;   // MPC_HOVER_THR
        core::FloatParam velxy_p;     // MPC_VELXY_P
        core::FloatParam velxy_i;     // MPC_VELXY_I
        core::FloatParam velxy_d;     // MPC_VELXY_D
        core::FloatParam velz_p;      // MPC_VELZ_P
        core::FloatParam velz_i;      // MPC_VELZ_I
        core::FloatParam tiltmax;     // MPC_TILTMAX
        core::FloatParam thr_min;     // MPC_THR_MIN
        core::FloatParam thr_max;     // MPC_THR_MAX
        core::FloatParam hold_p;      // MPC_HOLD_P
        core::FloatParam tko_speed;   // MPC_TKO_SPEED
        core::FloatParam land_speed;  // MPC_LAND_SPEED
        core::FloatParam sp_timeout;  // MPC_SP_TIMEOUT
        core::FloatParam roll_p;      // MC_ROLL_P
        core::FloatParam pitch_p;     // MC_PITCH_P
        core::FloatParam yaw_p;       // MC_YAW_P
        core::FloatParam rr_p;        // MC_RR_P
        core::FloatParam rr_i;        // MC_RR_I
        core::FloatParam rr_d;        // MC_RR_D
        core::FloatParam pr_p;        // MC_PR_P
        core::FloatParam pr_i;        // MC_PR_I
        core::FloatParam pr_d;        // MC_PR_D
        core::FloatParam yr_p;        // MC_YR_P
        core::FloatParam yr_i;        // MC_YR_I
        core::FloatParam idle_thr;    // MC_IDLE_THR
    };

    static constexpr uint16_t kRateHz = modules::kBaseRateHz;  // every tick

    explicit ControlModule(const modules::ModuleContext& context);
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
    core::Subscription<msg::DistanceSensor> range_;  // Descend's sink rate near the ground
    core::Topic<msg::VehicleStatus>& status_;
    core::Topic<msg::AttitudeSetpoint>& attitude_sp_out_;
    core::Topic<msg::RatesSetpoint>& rates_sp_out_;
    core::Topic<msg::ActuatorControls>& controls_out_;
    core::Topic<msg::ActuatorOutputs>& outputs_out_;
    core::ParamRegistry& registry_;
    const hal::Clock& clock_;
    core::ParamBinding params_;
    Params p_;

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
    float descend_speed_ = 0.7f;  // the Descend command's
    RangeRate range_rate_;
};

}  // namespace control
