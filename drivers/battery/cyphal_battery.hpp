#pragma once
#include <cstdint>

#include "drivers/can_sensors/cyphal_sensor.hpp"
#include "drivers/cyphal_types/source_ts.hpp"
#include "hal/battery.hpp"

namespace battery {

// The battery monitor on the wire: the energy source a UDRAL battery publishes
// (reg.udral.physics.electricity.SourceTs.0.1, drivers/cyphal_types/source_ts.hpp). A sample
// whose numbers cannot be a battery's (not finite, a negative voltage or energy, more energy than
// when full) is dropped: the failsafe acts on the energy left, and a corrupt one must not look
// like a full or an empty pack.
struct BatteryWire {
    using Sample = hal::BatterySample;
    static constexpr const char* kPortName = "reg.udral.physics.electricity.SourceTs.0.1";
    static constexpr size_t kSize = cyphal::kSourceTsSize;
    static constexpr can_sensors::IdParam kNode{"CAN_BAT_NODE", 24, can_sensors::kMaxNodeId, "node-ID of the battery monitor"};
    static constexpr can_sensors::IdParam kSubject{"CAN_BAT_SUBJ", 1320, can_sensors::kMaxSubjectId,
                                                   "subject-ID of the battery's electricity.SourceTs"};
    static constexpr uint64_t kTimeoutUs = 1000000;  // ten periods of the 10 Hz monitor

    static size_t serialize(const Sample& s, uint8_t* out, size_t capacity) { return cyphal::serialize(s, out, capacity); }
    static Sample deserialize(const uint8_t* data, size_t size) { return cyphal::deserialize_source_ts(data, size); }
    static bool plausible(const Sample& s);
};

// hal::Battery over Cyphal: the generic sensor driver (drivers/can_sensors/cyphal_sensor.hpp).
using CyphalBatteryConfig = can_sensors::SensorConfig<BatteryWire>;
using CyphalBattery = can_sensors::CyphalSensor<BatteryWire>;

// Whether the numbers can be a battery's (see BatteryWire).
inline bool plausible(const hal::BatterySample& s) { return BatteryWire::plausible(s); }

}  // namespace battery

namespace can_sensors {
template <>
struct SensorDriver<hal::BatterySample> : GenericDriver<battery::BatteryWire> {};
}  // namespace can_sensors
