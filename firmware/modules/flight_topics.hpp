#pragma once
#include "firmware/core/topic.hpp"
#include "firmware/msg/actuator_controls.hpp"
#include "firmware/msg/actuator_outputs.hpp"
#include "firmware/msg/battery_status.hpp"
#include "firmware/msg/attitude_setpoint.hpp"
#include "firmware/msg/distance_sensor.hpp"
#include "firmware/msg/estimator_status.hpp"
#include "firmware/msg/failsafe_status.hpp"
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
#include "hal/can_sensors.hpp"

namespace modules {

// Every topic of the flight stack, created once by the application, with the names a user types
// at the console (`listener vehicle_local_position`). Each topic joins the list as it is built, so
// it is written here once.
struct FlightTopics {
    FlightTopics() = default;
    FlightTopics(const FlightTopics&) = delete;
    FlightTopics& operator=(const FlightTopics&) = delete;

    core::TopicList list;  // first: the topics below join it as they are built
    // Sensors, published by the application from the board's HAL.
    core::Topic<msg::SensorImu> sensor_imu{list, "sensor_imu"};
    core::Topic<msg::SensorPositionFix> sensor_position_fix{list, "sensor_position_fix"};
    core::Topic<msg::SensorMag> sensor_mag{list, "sensor_mag"};
    // The registered CAN sensors (hal/can_sensors.hpp): battery_status, distance_sensor, ...; each
    // sample is its topic's message (firmware/msg/ where it prints itself, else its visit_fields).
// NOLINTNEXTLINE(bugprone-macro-parentheses): topic is the member's name
#define FLIGHT_TOPICS_SENSOR_TOPIC(name, Sample, topic) core::Topic<hal::Sample> topic{list, #topic};
    HAL_CAN_SENSORS(FLIGHT_TOPICS_SENSOR_TOPIC)
#undef FLIGHT_TOPICS_SENSOR_TOPIC
    core::Topic<msg::TargetPositionImage> target_position_image{list, "target_position_image"};
    core::Topic<msg::GimbalStatus> gimbal_status{list, "gimbal_status"};
    // Estimation and control.
    core::Topic<msg::VehicleAttitude> vehicle_attitude{list, "vehicle_attitude"};
    core::Topic<msg::VehicleLocalPosition> vehicle_local_position{list, "vehicle_local_position"};
    core::Topic<msg::EstimatorStatus> estimator_status{list, "estimator_status"};
    core::Topic<msg::VehicleLandDetected> vehicle_land_detected{list, "vehicle_land_detected"};
    core::Topic<msg::VehicleCommand, 8> vehicle_command{list, "vehicle_command"};
    core::Topic<msg::VehicleStatus> vehicle_status{list, "vehicle_status"};
    core::Topic<msg::PositionSetpoint> position_setpoint{list, "position_setpoint"};
    core::Topic<msg::PositionControlStatus> position_control_status{list, "position_control_status"};
    core::Topic<msg::VelocitySetpoint> velocity_setpoint{list, "velocity_setpoint"};
    core::Topic<msg::AttitudeSetpoint> attitude_setpoint{list, "vehicle_attitude_setpoint"};
    core::Topic<msg::RatesSetpoint> rates_setpoint{list, "vehicle_rates_setpoint"};
    core::Topic<msg::ActuatorControls> actuator_controls{list, "actuator_controls"};
    core::Topic<msg::ActuatorOutputs> actuator_outputs{list, "actuator_outputs"};
    // Target chain.
    core::Topic<msg::TargetPositionNed> target_position_ned{list, "target_position_ned"};
    core::Topic<msg::TargetPositionNedFiltered> target_position_ned_filtered{list, "target_position_ned_filtered"};
    core::Topic<msg::GimbalRequest> gimbal_request{list, "gimbal_request"};
    core::Topic<msg::GimbalCommand> gimbal_command{list, "gimbal_command"};
    // Mission.
    core::Topic<msg::MissionCommand> mission_command{list, "mission_command"};
    core::Topic<msg::MissionStatus> mission_status{list, "mission_status"};
    core::Topic<msg::PhaseReport> trajectory_status{list, "trajectory_status"};
    core::Topic<msg::PhaseReport> sonar_landing_status{list, "sonar_landing_status"};
    core::Topic<msg::PhaseReport> follower_status{list, "follower_status"};
    core::Topic<msg::FailsafeStatus> failsafe_status{list, "failsafe_status"};
};

}  // namespace modules
