#include "boards/common/can_stack.hpp"

namespace boards {

void CanStack::build(hal::CanBus& bus, const can_network::CanNetworkConfig& config) {
    if (built()) return;
    cyphal::Node& node = node_.emplace(bus, config.node);
    sonar::CyphalSonar& sonar = sonar_.emplace(node, config.sonar);
    gimbal::CyphalGimbal& gimbal = gimbal_driver_.emplace(node, config.gimbal);
    nav::CyphalNav& nav = nav_.emplace(node, config.nav);
    mag::CyphalMag& mag = mag_.emplace(node, config.mag);
    esc::CyphalMotors& esc = esc_.emplace(node, config.esc);
    camera::CyphalCamera& camera = camera_driver_.emplace(node, config.camera);
    telemetry::CyphalTelemetry& telemetry = telemetry_driver_.emplace(node, config.telemetry);
    io_.add(node);
    io_.add(sonar);
    io_.add(gimbal);
    io_.add(esc);
    range_finder_.attach(sonar);
    gimbal_.attach(gimbal);
    imu_.attach(nav);
    position_fix_.attach(nav);
    magnetometer_.attach(mag);
    motors_.attach(esc);
    camera_.attach(camera);
    telemetry_.attach(telemetry);
    status_.attach(node);
}

}  // namespace boards
