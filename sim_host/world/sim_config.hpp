#pragma once
#include <cstdint>
#include <string>

#include "sim_host/world/baro_model.hpp"
#include "sim_host/world/battery_model.hpp"
#include "sim_host/world/camera_model.hpp"
#include "sim_host/world/gimbal_model.hpp"
#include "sim_host/world/imu_model.hpp"
#include "sim_host/world/magnetometer_model.hpp"
#include "sim_host/world/outcome_limits.hpp"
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

// Faults of the simulated CAN bus (all off by default): steady per-frame rates and two timed
// events, a babbling node and one endpoint going bus-off. simcan::fault_plan() turns them into
// the bus's FaultPlan; the SITL and the HIL executable apply it every tick.
struct CanFaultConfig {
    double drop_rate = 0.0;              // a frame vanishes on the wire
    double corrupt_rate = 0.0;           // hit and caught by the CAN CRC: error frame, retransmission
    double flip_rate = 0.0;              // one data bit flips undetected (the transfer CRC's job)
    double babble_start_s = -1.0;        // a phantom node floods the bus from then (< 0: never)
    double babble_duration_s = 1.0;      // ... for this long
    int bus_off_endpoint = -1;           // endpoint index (SITL: 0 flight controller, 1 sonar, 2 gimbal)
    double bus_off_at_s = 10.0;          // when it goes bus-off
    uint32_t bus_off_recovery_ms = 100;  // how long until it recovers

    bool any() const {
        return drop_rate > 0.0 || corrupt_rate > 0.0 || flip_rate > 0.0 || babble_start_s >= 0.0 || bus_off_endpoint >= 0;
    }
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
    BatteryConfig battery;
    BaroConfig baro;
    WindConfig wind;
    CanFaultConfig can;
    OutcomeLimits outcome;
};

// Whether any sensor fault (position fix, sonar, camera) is set: the SITL then reports what the
// faults did; a run without leaves its results as they were.
inline bool sensor_faults_planned(const SimConfig& c) {
    const PositionFixFaults& fix = c.position_fix.faults;
    return fix.lost.planned() || fix.degraded.planned() || fix.jump.planned() || c.sonar.faults.dropout_rate > 0.0 ||
           c.sonar.faults.spike_rate > 0.0 || c.sonar.faults.stuck.planned() || c.camera.faults.miss_rate > 0.0 ||
           c.camera.faults.false_rate > 0.0;
}

// Checks what single ranges cannot: pairs that must be ordered. Empty when the config is usable,
// else a one-line reason naming the parameters.
std::string validate(const SimConfig& config);

}  // namespace sim
