#pragma once
#include <cstdint>
#include <memory>

#include "hal/camera.hpp"
#include "hal/gimbal.hpp"
#include "hal/imu.hpp"
#include "hal/baro.hpp"
#include "hal/battery.hpp"
#include "hal/magnetometer.hpp"
#include "hal/motors.hpp"
#include "hal/position_fix.hpp"
#include "hal/range_finder.hpp"
#include "sim_host/world/camera_model.hpp"
#include "sim_host/world/gimbal_model.hpp"
#include "sim_host/world/imu_model.hpp"
#include "sim_host/world/baro_model.hpp"
#include "sim_host/world/battery_model.hpp"
#include "sim_host/world/magnetometer_model.hpp"
#include "sim_host/world/platform.hpp"
#include "sim_host/world/position_fix_model.hpp"
#include "sim_host/world/quadrotor.hpp"
#include "sim_host/world/rng.hpp"
#include "sim_host/world/sim_config.hpp"
#include "sim_host/world/sonar_model.hpp"
#include "sim_host/world/truck.hpp"
#include "sim_host/world/turbulence.hpp"
#include "sim_host/world/world.hpp"

namespace sim {

// The latest output of one sensor. fresh is true only right after the step that produced it;
// count says how many samples were produced so far, for readers that do not look every step.
template <typename T>
struct SensorOutput {
    T sample{};
    bool fresh = false;
    uint32_t count = 0;
};

// What the vehicle touches, as of the last step.
struct VehicleContact {
    bool ground = false;
    bool platform = false;
    bool truck_bed = false;
    bool truck_cab = false;
    bool any() const { return ground || platform || truck_bed || truck_cab; }
};

// The whole simulated world behind one object: build it from a config and a seed, command it,
// step it, read truth and sensors. Same config and seed give bit-identical runs.
class Simulation {
public:
    // Throws std::invalid_argument (with the reason from validate()) for an unusable config.
    Simulation(const SimConfig& config, uint64_t seed);

    // One physics step: gimbal servo, rotor forces, collision and integration, truck, sensors.
    void step();

    uint64_t time_us() const { return world_.time_us(); }
    double time_s() const { return world_.time_us() * 1e-6; }
    double dt() const { return world_.dt(); }

    void set_motor_command(const hal::MotorCommand& command) { quad_.set_command(command); }
    void set_gimbal_command(double pitch_rad, double yaw_rad) { gimbal_.command(pitch_rad, yaw_rad); }

    // Truth.
    VehicleState vehicle() const { return quad_.state(); }
    const Vec3& vehicle_acceleration_ned() const { return quad_.acceleration_ned(); }
    Vec3 vehicle_specific_force_frd() const;
    VehicleContact vehicle_contact() const;
    Vec3 platform_top_centre_ned() const { return platform_.top_centre_ned(); }
    double platform_height_m() const { return platform_.height_m(); }
    double platform_top_size_m() const { return platform_.top_size_m(); }
    const TruckState& truck() const { return truck_.state(); }
    double gimbal_pitch() const { return gimbal_.pitch(); }
    double gimbal_yaw() const { return gimbal_.yaw(); }

    // Sensors.
    const SensorOutput<hal::ImuSample>& imu() const { return imu_out_; }
    const SensorOutput<hal::PositionFixSample>& position_fix() const { return fix_out_; }
    const SensorOutput<hal::RangeSample>& sonar() const { return sonar_out_; }
    const SensorOutput<hal::CameraDetection>& camera() const { return camera_out_; }
    const SensorOutput<hal::MagSample>& magnetometer() const { return mag_out_; }
    const SensorOutput<hal::BatterySample>& battery() const { return battery_out_; }
    const SensorOutput<hal::BaroSample>& baro() const { return baro_out_; }
    hal::GimbalStatus gimbal_status() const { return gimbal_.status(time_us()); }
    // The turbulence's gust of the last step (NED, on top of the mean wind; zero without it).
    const Vec3& gust_ned() const { return gust_ned_; }
    uint32_t camera_captures() const { return camera_.captures(); }

    // True once the vehicle's state stopped being finite or flew off beyond 100 km (a controller
    // gone wild can make the physics explode); the run should then be ended as failed.
    bool diverged() const { return diverged_; }

    // Puts the vehicle somewhere (tests, scenario set-up), rotors at the given throttle.
    void reset_vehicle(const VehicleState& state, double throttle) {
        quad_.reset(state, throttle);
        place_truck_if_near(state.position_ned);
    }

    const SimConfig& config() const { return config_; }
    World& world() { return world_; }
    const Quadrotor& quadrotor() const { return quad_; }
    const Truck& truck_model() const { return truck_; }
    const Platform& platform() const { return platform_; }
    const SonarModel& sonar_model() const { return sonar_; }
    const CameraModel& camera_model() const { return camera_; }
    const ImuModel& imu_model() const { return imu_; }
    const MagnetometerModel& magnetometer_model() const { return mag_; }
    const BatteryModel& battery_model() const { return battery_; }
    const BaroModel& baro_model() const { return baro_; }
    const PositionFixModel& position_fix_model() const { return fix_; }
    const GimbalModel& gimbal_model() const { return gimbal_; }
    Rng& rng() { return rng_; }

private:
    static const SimConfig& checked(const SimConfig& config);
    void apply_faults(double dt);
    void place_truck_if_near(const Vec3& vehicle_ned);

    SimConfig config_;
    Rng rng_;
    World world_;
    Quadrotor quad_;
    Platform platform_;
    Truck truck_;
    ImuModel imu_;
    PositionFixModel fix_;
    SonarModel sonar_;
    CameraModel camera_;
    GimbalModel gimbal_;
    MagnetometerModel mag_;
    DrydenTurbulence turbulence_;
    BatteryModel battery_;
    BaroModel baro_;
    Vec3 gust_ned_ = Vec3::Zero();
    double truck_reach_m_ = 0;  // nearer than this, the vehicle or its sonar may touch the truck
    SensorOutput<hal::ImuSample> imu_out_;
    SensorOutput<hal::PositionFixSample> fix_out_;
    SensorOutput<hal::RangeSample> sonar_out_;
    SensorOutput<hal::CameraDetection> camera_out_;
    SensorOutput<hal::MagSample> mag_out_;
    SensorOutput<hal::BatterySample> battery_out_;
    SensorOutput<hal::BaroSample> baro_out_;
    bool diverged_ = false;
};

}  // namespace sim
