#pragma once
#include <string>

#include "sim_host/world/camera_model.hpp"
#include "sim_host/world/gimbal_model.hpp"
#include "sim_host/world/imu_model.hpp"
#include "sim_host/world/magnetometer_model.hpp"
#include "sim_host/world/platform.hpp"
#include "sim_host/world/position_fix_model.hpp"
#include "sim_host/world/quadrotor.hpp"
#include "sim_host/world/sonar_model.hpp"
#include "sim_host/world/truck.hpp"
#include "sim_host/world/wind.hpp"
#include "sim_host/world/world.hpp"

namespace sim {

// Where the vehicle is at time 0.
struct VehicleStart {
    double north_m = 0.0;
    double east_m = 0.0;
    double altitude_m = 0.0;  // of the airframe's underside above the ground; 0 = standing on it
    double yaw_rad = 0.0;
    double throttle = 0.0;  // rotors already spinning at this throttle's steady speed
};

// Everything the simulator can be told. Every field has a SIM_ parameter (sim_params.hpp).
struct SimConfig {
    WorldConfig world;
    QuadrotorConfig vehicle;
    VehicleStart start;
    PlatformConfig platform;
    TruckConfig truck;
    ImuConfig imu;
    PositionFixConfig position_fix;
    SonarConfig sonar;
    CameraConfig camera;
    GimbalConfig gimbal;
    MagnetometerConfig magnetometer;
    WindConfig wind;
};

// Checks what single ranges cannot: pairs that must be ordered. Empty when the config is usable,
// else a one-line reason naming the parameters.
std::string validate(const SimConfig& config);

}  // namespace sim
