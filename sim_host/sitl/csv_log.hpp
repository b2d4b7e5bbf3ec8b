#pragma once
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "firmware/msg/mission_status.hpp"
#include "firmware/msg/target_position_ned_filtered.hpp"
#include "firmware/msg/vehicle_attitude.hpp"
#include "firmware/msg/vehicle_local_position.hpp"

namespace sitl {

class SitlVehicle;

// --log: one CSV row per tick with the truth and the firmware's estimates side by side (the
// columns scripts/plot_log.py reads). Numbers are printed with fixed precision, so two runs of one
// seed give byte-identical files.
class CsvLog {
public:
    ~CsvLog();
    bool open(const std::string& path, const std::vector<Eigen::Vector3d>& waypoints, std::string& error);
    void write(const SitlVehicle& v, const msg::VehicleLocalPosition* estimate, const msg::VehicleAttitude* attitude,
               const msg::TargetPositionNedFiltered* track, const msg::MissionStatus* status);

private:
    std::FILE* file_ = nullptr;
    std::vector<Eigen::Vector3d> waypoints_;
};

}  // namespace sitl
