#pragma once
#include <cstdint>

#include "firmware/mavlink/messages.hpp"
#include "firmware/msg/distance_sensor.hpp"
#include "firmware/msg/estimator_status.hpp"
#include "firmware/msg/failsafe_status.hpp"
#include "firmware/msg/gimbal_status.hpp"
#include "firmware/msg/mission_status.hpp"
#include "firmware/msg/target_position_ned_filtered.hpp"
#include "firmware/msg/vehicle_attitude.hpp"
#include "firmware/msg/vehicle_local_position.hpp"
#include "firmware/msg/vehicle_status.hpp"

namespace mavlink_link {

// The vehicle's topics as MAVLink messages: pure functions, so each mapping is tested on its own.

// MAV_TYPE, MAV_AUTOPILOT, MAV_MODE_FLAG and MAV_STATE values (common.xml / minimal.xml).
constexpr uint8_t kMavTypeQuadrotor = 2;
constexpr uint8_t kMavAutopilotGeneric = 0;
constexpr uint8_t kModeFlagCustom = 1;
constexpr uint8_t kModeFlagAuto = 4;
constexpr uint8_t kModeFlagGuided = 8;
constexpr uint8_t kModeFlagStabilize = 16;
constexpr uint8_t kModeFlagArmed = 128;
constexpr uint8_t kStateStandby = 3;
constexpr uint8_t kStateActive = 4;
constexpr uint8_t kStateCritical = 5;

// custom_mode: the control module's mode in bits 0-7, the mission's phase in bits 8-15, so a
// ground station shows both ("takeoff" of "waypoints") without a mode table of its own.
mavlink::Heartbeat heartbeat(const msg::VehicleStatus& vs, const msg::MissionStatus& ms, const msg::FailsafeStatus& fs);

// MAV_SYS_STATUS_SENSOR bits for what this vehicle has, health from the estimator and the
// failsafe's raised conditions (a condition raised is a sensor unhealthy now, before its hold-off).
namespace sensor {
constexpr uint32_t kGyro = 1, kAccel = 2, kGps = 32, kLaser = 256, kRateControl = 1024, kAttitude = 2048,
                   kYaw = 4096, kAltitude = 8192, kPosition = 16384, kMotors = 32768, kAhrs = 0x200000;
}
mavlink::SysStatus sys_status(const msg::EstimatorStatus& es, bool estimator_seen, const msg::FailsafeStatus& fs,
                              uint16_t load_permille);

mavlink::Attitude attitude(const msg::VehicleAttitude& a, uint32_t time_boot_ms);
mavlink::LocalPositionNed local_position(const msg::VehicleLocalPosition& p, uint32_t time_boot_ms);

// Where the local NED origin is on the Earth (parameters): the local position becomes latitude
// and longitude on a spherical Earth, fine over the few hundred metres of a flight.
struct Home {
    double lat_deg = 0;
    double lon_deg = 0;
    float alt_m = 0;  // above mean sea level
};
mavlink::GlobalPositionInt global_position(const msg::VehicleLocalPosition& p, const msg::VehicleAttitude& a,
                                           const Home& home, uint32_t time_boot_ms);

mavlink::DistanceSensor distance_sensor(const msg::DistanceSensor& d, uint32_t time_boot_ms);
// Yaw about the vehicle's z, then pitch, as a quaternion in the vehicle frame (no earth-frame yaw
// flag); an offline gimbal reports a communication error.
mavlink::GimbalDeviceAttitudeStatus gimbal_status(const msg::GimbalStatus& g, uint32_t time_boot_ms);
// The tracked truck in local NED, with its distance from the vehicle.
mavlink::LandingTarget landing_target(const msg::TargetPositionNedFiltered& t, const msg::VehicleLocalPosition& p,
                                      uint64_t time_us);

// Yaw, pitch, roll (ZYX) of a quaternion w, x, y, z.
void euler_from_quaternion(const float q[4], float& roll, float& pitch, float& yaw);

}  // namespace mavlink_link
