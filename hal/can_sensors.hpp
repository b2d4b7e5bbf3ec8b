#pragma once
#include "hal/baro.hpp"
#include "hal/battery.hpp"
#include "hal/range_finder.hpp"
#include "hal/sample_source.hpp"

// The registration of the CAN sensors: one line each, read by every layer. A sensor here gets,
// with no other list to edit,
//   hal::CanSensors::<name>                a member of hal::Devices' sensors (null: absent)
//   can_network::CanNetworkConfig::<name>  its driver's configuration; CAN_<X>_NODE and
//                                          CAN_<X>_SUBJ as parameters (boards/common/network/)
//   boards::CanStack                       its driver built on the board's node
//   the SITL and HIL vehicles              its simulated node fed from sim::Simulation::<name>()
//                                          (or the direct SITL's latch)
//   modules::FlightTopics::<topic>         its topic, in `listener` and the ULog, published by
//                                          the sensor task
// What a layer needs beyond the names it finds by the sample type: the driver and its network
// defaults in drivers/can_sensors/sensor_driver.hpp's SensorDriver<Sample> (beside the driver),
// the simulated node in sim_host/can/sim_peripheral.hpp's SimPeripheral<Sample>. An X-macro and
// not a type list: each sensor stays a named member everywhere (topics_.distance_sensor,
// devices.sensors.battery, config.sonar), so the code that uses one reads as before.
//
//   X(name, Sample, topic)
#define HAL_CAN_SENSORS(X)                    \
    X(battery, BatterySample, battery_status) \
    X(sonar, RangeSample, distance_sensor)    \
    X(baro, BaroSample, sensor_baro)

namespace hal {

// How many there are: a byte a sensor.
struct CanSensorTally {
#define HAL_CAN_SENSOR_BYTE(name, Sample, topic) char name;
    HAL_CAN_SENSORS(HAL_CAN_SENSOR_BYTE)
#undef HAL_CAN_SENSOR_BYTE
};
constexpr int kCanSensorCount = static_cast<int>(sizeof(CanSensorTally));

// The registered CAN sensors a vehicle has; null where it has none (the battery failsafes then
// never fire, the sonar landing has no range, the estimator no pressure).
struct CanSensors {
#define HAL_CAN_SENSOR_MEMBER(name, Sample, topic) SampleSource<Sample>* name = nullptr;
    HAL_CAN_SENSORS(HAL_CAN_SENSOR_MEMBER)
#undef HAL_CAN_SENSOR_MEMBER
};

}  // namespace hal
