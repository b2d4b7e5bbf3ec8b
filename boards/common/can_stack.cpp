#include "boards/common/can_stack.hpp"

namespace boards {

const hal::Devices& CanStack::build(hal::CanBus& bus, const can_network::CanNetworkConfig& config) {
    if (devices_) return *devices_;
    cyphal::Node& node = node_.emplace(bus, config.node);
    io_.add(node);
    hal::CanSensors sensors;
#define CAN_STACK_BUILD_SENSOR(name, Sample, topic)     \
    sensors.name = &name##_.emplace(node, config.name); \
    io_.add(*name##_);
    HAL_CAN_SENSORS(CAN_STACK_BUILD_SENSOR)
#undef CAN_STACK_BUILD_SENSOR
    gimbal::CyphalGimbal& gimbal = gimbal_.emplace(node, config.gimbal);
    nav::CyphalNav& nav = nav_.emplace(node, config.nav);
    mag::CyphalMag& mag = mag_.emplace(node, config.mag);
    esc::CyphalMotors& esc = esc_.emplace(node, config.esc);
    camera::CyphalCamera& camera = camera_.emplace(node, config.camera);
    telemetry::CyphalTelemetry& telemetry = telemetry_.emplace(node, config.telemetry);
    io_.add(gimbal);
    io_.add(esc);
    hal::Devices& d = devices_.emplace(hal::Devices{nav, nav, esc, camera, gimbal, io_, &node, &telemetry, &mag});
    d.sensors = sensors;
    return d;
}

}  // namespace boards
