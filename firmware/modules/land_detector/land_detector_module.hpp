#pragma once
#include <cstdint>

#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/modules/land_detector/land_logic.hpp"
#include "firmware/modules/param_cache.hpp"
#include "firmware/msg/actuator_controls.hpp"
#include "firmware/msg/vehicle_land_detected.hpp"
#include "firmware/msg/vehicle_local_position.hpp"
#include "firmware/msg/vehicle_status.hpp"
#include "hal/clock.hpp"

namespace land_detector {

// The land detector task: vehicle_status (armed), actuator_controls (collective thrust) and
// vehicle_local_position (vertical speed and acceleration) -> vehicle_land_detected.
class LandDetectorModule {
public:
    static constexpr uint16_t kRateHz = 50;

    LandDetectorModule(const core::Topic<msg::VehicleStatus>& status, const core::Topic<msg::ActuatorControls>& controls,
                       const core::Topic<msg::VehicleLocalPosition>& position,
                       core::Topic<msg::VehicleLandDetected>& out, core::ParamRegistry& params,
                       const hal::Clock& clock);
    bool init();
    void update();

private:
    core::Subscription<msg::VehicleStatus> status_;
    core::Subscription<msg::ActuatorControls> controls_;
    core::Subscription<msg::VehicleLocalPosition> position_;
    core::Topic<msg::VehicleLandDetected>& out_;
    core::ParamRegistry& registry_;
    const hal::Clock& clock_;
    modules::ParamTable table_;
    core::ParamHandle handles_[4];
    LandLogic logic_;
};

}  // namespace land_detector
