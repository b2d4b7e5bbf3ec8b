#include "boards/common/can_stack.hpp"

namespace boards {

const hal::Devices& CanStack::build(hal::CanBus& bus, const can_network::CanNetworkConfig& config) {
    if (devices_) return *devices_;
    cyphal::Node& node = node_.emplace(bus, config.node);
    sonar::CyphalSonar& sonar = sonar_.emplace(node, config.sonar);
    gimbal::CyphalGimbal& gimbal = gimbal_.emplace(node, config.gimbal);
    nav::CyphalNav& nav = nav_.emplace(node, config.nav);
    mag::CyphalMag& mag = mag_.emplace(node, config.mag);
    battery::CyphalBattery& battery = battery_.emplace(node, config.battery);
    esc::CyphalMotors& esc = esc_.emplace(node, config.esc);
    camera::CyphalCamera& camera = camera_.emplace(node, config.camera);
    telemetry::CyphalTelemetry& telemetry = telemetry_.emplace(node, config.telemetry);
    io_.add(node);
    io_.add(sonar);
    io_.add(gimbal);
    io_.add(esc);
    return devices_.emplace(hal::Devices{nav, nav, esc, camera, sonar, gimbal, io_, &node, &telemetry, &mag, &battery});
}

}  // namespace boards
