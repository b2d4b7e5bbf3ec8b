#pragma once

#include "drivers/cyphal/node.hpp"
#include "drivers/gimbal/cyphal_gimbal.hpp"
#include "drivers/sonar/cyphal_sonar.hpp"
#include "firmware/core/params.hpp"

namespace can_network {

// The flight controller's side of the CAN network, as its parameters describe it. Every main()
// (a board's, the SITL's) reads this once at start, before building the drivers, which is why a
// change of these parameters takes effect at the next start.
struct CanNetworkConfig {
    cyphal::NodeConfig node;
    sonar::CyphalSonarConfig sonar;
    gimbal::CyphalGimbalConfig gimbal;
};

// registry must hold kCyphalParams (drivers/cyphal/cyphal_params.hpp).
CanNetworkConfig read_can_network_config(const core::ParamRegistry& registry);

}  // namespace can_network
