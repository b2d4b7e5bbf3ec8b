#pragma once
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "firmware/msg/mission_status.hpp"
#include "firmware/msg/sensor_imu.hpp"
#include "firmware/msg/sensor_mag.hpp"
#include "firmware/msg/sensor_position_fix.hpp"
#include "firmware/msg/target_position_ned_filtered.hpp"
#include "firmware/msg/vehicle_attitude.hpp"
#include "firmware/msg/vehicle_local_position.hpp"
#include "sim_host/sitl/estimation_score.hpp"

namespace sitl {

class SitlVehicle;

// The firmware's latest raw sensor inputs, each null until its topic has been published.
struct SensorInputs {
    const msg::SensorImu* imu = nullptr;
    const msg::SensorPositionFix* fix = nullptr;
    const msg::SensorMag* mag = nullptr;
};

// --log: one CSV row per tick with the truth and the firmware's estimates side by side (the
// columns scripts/plot_log.py reads), the referee's estimation errors, and the raw sensor inputs
// the estimator was fed. Numbers are printed with fixed precision, so two runs of one seed give
// byte-identical files; the sensor inputs and both quaternions with %.9g, which reproduces every
// float exactly, so that a replay of the estimator can start from this file. The landing on the
// truck: its bed's centre, the vehicle's speed relative to the bed, whether the bed is inside the
// camera's image (truth: pose and gimbal angles), and the follower's aborted descents.
class CsvLog {
public:
    ~CsvLog();
    bool open(const std::string& path, const std::vector<Eigen::Vector3d>& waypoints, std::string& error);
    void write(const SitlVehicle& v, const msg::VehicleLocalPosition* estimate, const msg::VehicleAttitude* attitude,
               const msg::TargetPositionNedFiltered* track, const msg::MissionStatus* status,
               const EstimationErrors& errors, const SensorInputs& sensors, int follower_aborts = -1);

private:
    std::FILE* file_ = nullptr;
    std::vector<Eigen::Vector3d> waypoints_;
};

}  // namespace sitl
