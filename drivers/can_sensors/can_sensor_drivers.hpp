#pragma once

// The driver of every registered CAN sensor (hal/can_sensors.hpp), each with its
// can_sensors::SensorDriver<Sample>: one include a sensor.
#include "drivers/baro/cyphal_baro.hpp"
#include "drivers/battery/cyphal_battery.hpp"
#include "drivers/sonar/cyphal_sonar.hpp"
#include "hal/can_sensors.hpp"

namespace can_sensors {

// The driver and its configuration, by sample type.
template <class Sample>
using DriverOf = typename SensorDriver<Sample>::Type;
template <class Sample>
using ConfigOf = typename SensorDriver<Sample>::Config;

}  // namespace can_sensors
