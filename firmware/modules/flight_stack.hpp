#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/core/console.hpp"
#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/modules/control/control_module.hpp"
#include "firmware/modules/detection/detection_module.hpp"
#include "firmware/modules/estimator/estimator_module.hpp"
#include "firmware/modules/failsafe/failsafe_module.hpp"
#include "firmware/modules/flight_topics.hpp"
#include "firmware/modules/following/following_module.hpp"
#include "firmware/modules/gimbal/gimbal_module.hpp"
#include "firmware/modules/land_detector/land_detector_module.hpp"
#include "firmware/modules/mavlink/mavlink_module.hpp"
#include "firmware/modules/mission/dronecourse_command.hpp"
#include "firmware/modules/mission/mission_module.hpp"
#include "firmware/modules/module_context.hpp"
#include "firmware/modules/position_control/position_control_module.hpp"
#include "firmware/modules/position_control/trajectory_module.hpp"
#include "firmware/modules/sonar_landing/sonar_landing_module.hpp"
#include "firmware/modules/tracking/tracking_module.hpp"
#include "hal/board.hpp"

namespace modules {

// The flight stack as one object the application creates once: every topic, every module, the
// bridge between the board's HAL and the sensor/actuator topics, and the `dronecourse` command.
//   FlightStack stack(clock, params);
//   stack.init()                      -> adds every module's parameters
//   stack.attach(devices)             -> the devices, once the parameters have chosen them
//   console.add(stack.dronecourse().console_command())
// Its modules' rows of the schedule are in firmware/app/task_table.cpp.
class FlightStack {
public:
    FlightStack(const hal::Clock& clock, core::ParamRegistry& params);
    FlightStack(const FlightStack&) = delete;
    FlightStack& operator=(const FlightStack&) = delete;

    bool init();
    void attach(const hal::Devices& devices) {
        devices_ = &devices;
        failsafe.attach(devices.can_status);
        mavlink.attach(devices.mavlink, devices.mavlink_datagrams);
    }

    FlightTopics& topics() { return topics_; }
    mission::DronecourseCommand& dronecourse() { return dronecourse_; }

    // The HAL side, as tasks: sensors -> topics before estimation, topics -> motors and gimbal
    // after control.
    void read_sensors();
    void write_outputs();
    // The tracked target to the board's downlink (if it has one), 10 Hz while there is a track
    // and once more when it is lost.
    void send_telemetry();

    uint32_t sensor_rejects() const { return sensor_rejects_; }

private:
    const hal::Clock& clock_;
    const hal::Devices* devices_ = nullptr;  // before attach() no task runs
    FlightTopics topics_;                    // before the modules: they keep references to it

public:
    estimator::EstimatorModule estimator;
    control::ControlModule control;
    land_detector::LandDetectorModule land_detector;
    position_control::PositionControlModule position_control;
    position_control::TrajectoryModule trajectory;
    sonar_landing::SonarLandingModule sonar_landing;
    detection::DetectionModule detection;
    tracking::TrackingModule tracking;
    gimbal::GimbalModule gimbal;
    following::FollowingModule following;
    mission::MissionModule mission;
    failsafe::FailsafeModule failsafe;
    mavlink_link::MavlinkModule mavlink;

private:
    mission::DronecourseCommand dronecourse_;
    uint32_t sensor_rejects_ = 0;
    bool telemetry_had_track_ = false;
};

}  // namespace modules
