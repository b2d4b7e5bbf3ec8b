#pragma once
#include <cstdint>

namespace can_sensors {

// A node- or subject-ID parameter of a registered CAN sensor (CAN_<X>_NODE, CAN_<X>_SUBJ):
// its name, default, upper bound (the lower is 0) and description.
struct IdParam {
    const char* name;
    uint16_t default_value;
    uint16_t max_value;
    const char* description;
};

constexpr uint16_t kMaxNodeId = 127;
constexpr uint16_t kMaxSubjectId = 6143;  // the unregulated range

// What the layers above need to know of a registered sensor's driver (hal/can_sensors.hpp),
// specialised beside each driver for its sample type:
//   using Type = ...;              // hal::SampleSource<Sample> and hal::IoService, built as
//                                  // Type(cyphal::Node&, const Config&)
//   using Config = ...;            // with source_node_id and subject_id members
//   static constexpr IdParam kNode, kSubject;
// A sensor whose driver is the generic one (cyphal_sensor.hpp) derives it from GenericDriver.
template <class Sample>
struct SensorDriver;

}  // namespace can_sensors
