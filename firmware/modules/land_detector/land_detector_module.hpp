#pragma once
#include <cstdint>

#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/modules/land_detector/land_logic.hpp"
#include "firmware/core/param_set.hpp"
#include "firmware/msg/actuator_controls.hpp"
#include "firmware/msg/distance_sensor.hpp"
#include "firmware/msg/vehicle_land_detected.hpp"
#include "firmware/msg/vehicle_local_position.hpp"
#include "firmware/msg/vehicle_status.hpp"
#include "hal/clock.hpp"
#include "firmware/modules/module_context.hpp"

namespace land_detector {

// The land detector task: vehicle_status (armed), actuator_controls (collective thrust) and
// vehicle_local_position (vertical speed and acceleration), and in Descend distance_sensor (the
// ground under the skids) -> vehicle_land_detected.
class LandDetectorModule {
public:
    // Every parameter of the module, named as the table in the .cpp names it.
    struct Params {
        core::FloatParam low_thr;    // LND_LOW_THR
        core::FloatParam vz_max;     // LND_VZ_MAX
        core::FloatParam az_max;     // LND_AZ_MAX
        core::FloatParam trig_time;  // LND_TRIG_TIME
        core::FloatParam gnd_range;  // LND_GND_RNG
    };

    static constexpr uint16_t kRateHz = 50;

    explicit LandDetectorModule(const modules::ModuleContext& context);
    bool init();
    void update();

private:
    core::Subscription<msg::VehicleStatus> status_;
    core::Subscription<msg::ActuatorControls> controls_;
    core::Subscription<msg::VehicleLocalPosition> position_;
    core::Subscription<msg::DistanceSensor> sonar_;
    core::Topic<msg::VehicleLandDetected>& out_;
    core::ParamRegistry& registry_;
    const hal::Clock& clock_;
    core::ParamBinding params_;
    Params p_;
    LandLogic logic_;
    float ground_range_m_ = 0.f;  // LND_GND_RNG
    msg::LastEcho echo_;
};

}  // namespace land_detector
