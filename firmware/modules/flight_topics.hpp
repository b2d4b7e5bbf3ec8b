#pragma once
#include "firmware/core/topic.hpp"
#include "firmware/msg/actuator_controls.hpp"
#include "firmware/msg/actuator_outputs.hpp"
#include "firmware/msg/attitude_setpoint.hpp"
#include "firmware/msg/distance_sensor.hpp"
#include "firmware/msg/estimator_status.hpp"
#include "firmware/msg/gimbal_command.hpp"
#include "firmware/msg/gimbal_request.hpp"
#include "firmware/msg/gimbal_status.hpp"
#include "firmware/msg/mission_command.hpp"
#include "firmware/msg/mission_status.hpp"
#include "firmware/msg/phase_report.hpp"
#include "firmware/msg/position_control_status.hpp"
#include "firmware/msg/position_setpoint.hpp"
#include "firmware/msg/rates_setpoint.hpp"
#include "firmware/msg/sensor_imu.hpp"
#include "firmware/msg/sensor_mag.hpp"
#include "firmware/msg/sensor_position_fix.hpp"
#include "firmware/msg/target_position_image.hpp"
#include "firmware/msg/target_position_ned.hpp"
#include "firmware/msg/target_position_ned_filtered.hpp"
#include "firmware/msg/vehicle_attitude.hpp"
#include "firmware/msg/vehicle_command.hpp"
#include "firmware/msg/vehicle_land_detected.hpp"
#include "firmware/msg/vehicle_local_position.hpp"
#include "firmware/msg/vehicle_status.hpp"
#include "firmware/msg/velocity_setpoint.hpp"

namespace modules {

// Every topic of the flight stack, created once by the application, with the names a user types
// at the console (`listener vehicle_local_position`).
struct FlightTopics {
    // Sensors, published by the application from the board's HAL.
    core::Topic<msg::SensorImu> sensor_imu{"sensor_imu"};
    core::Topic<msg::SensorPositionFix> sensor_position_fix{"sensor_position_fix"};
    core::Topic<msg::SensorMag> sensor_mag{"sensor_mag"};
    core::Topic<msg::DistanceSensor> distance_sensor{"distance_sensor"};
    core::Topic<msg::TargetPositionImage> target_position_image{"target_position_image"};
    core::Topic<msg::GimbalStatus> gimbal_status{"gimbal_status"};
    // Estimation and control.
    core::Topic<msg::VehicleAttitude> vehicle_attitude{"vehicle_attitude"};
    core::Topic<msg::VehicleLocalPosition> vehicle_local_position{"vehicle_local_position"};
    core::Topic<msg::EstimatorStatus> estimator_status{"estimator_status"};
    core::Topic<msg::VehicleLandDetected> vehicle_land_detected{"vehicle_land_detected"};
    core::Topic<msg::VehicleCommand, 8> vehicle_command{"vehicle_command"};
    core::Topic<msg::VehicleStatus> vehicle_status{"vehicle_status"};
    core::Topic<msg::PositionSetpoint> position_setpoint{"position_setpoint"};
    core::Topic<msg::PositionControlStatus> position_control_status{"position_control_status"};
    core::Topic<msg::VelocitySetpoint> velocity_setpoint{"velocity_setpoint"};
    core::Topic<msg::AttitudeSetpoint> attitude_setpoint{"vehicle_attitude_setpoint"};
    core::Topic<msg::RatesSetpoint> rates_setpoint{"vehicle_rates_setpoint"};
    core::Topic<msg::ActuatorControls> actuator_controls{"actuator_controls"};
    core::Topic<msg::ActuatorOutputs> actuator_outputs{"actuator_outputs"};
    // Target chain.
    core::Topic<msg::TargetPositionNed> target_position_ned{"target_position_ned"};
    core::Topic<msg::TargetPositionNedFiltered> target_position_ned_filtered{"target_position_ned_filtered"};
    core::Topic<msg::GimbalRequest> gimbal_request{"gimbal_request"};
    core::Topic<msg::GimbalCommand> gimbal_command{"gimbal_command"};
    // Mission.
    core::Topic<msg::MissionCommand> mission_command{"mission_command"};
    core::Topic<msg::MissionStatus> mission_status{"mission_status"};
    core::Topic<msg::PhaseReport> trajectory_status{"trajectory_status"};
    core::Topic<msg::PhaseReport> sonar_landing_status{"sonar_landing_status"};
    core::Topic<msg::PhaseReport> follower_status{"follower_status"};

    // Joins every topic to the list `listener` walks.
    void add_to(core::TopicList& list) {
        core::TopicBase* all[] = {&sensor_imu, &sensor_position_fix, &sensor_mag, &distance_sensor, &target_position_image,
                                  &gimbal_status, &vehicle_attitude, &vehicle_local_position, &estimator_status,
                                  &vehicle_land_detected, &vehicle_command, &vehicle_status, &position_setpoint,
                                  &position_control_status, &velocity_setpoint, &attitude_setpoint, &rates_setpoint,
                                  &actuator_controls, &actuator_outputs, &target_position_ned,
                                  &target_position_ned_filtered, &gimbal_request, &gimbal_command, &mission_command,
                                  &mission_status, &trajectory_status, &sonar_landing_status, &follower_status};
        for (core::TopicBase* t : all) list.add(*t);
    }
};

}  // namespace modules
