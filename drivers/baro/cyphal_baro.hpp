#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "drivers/can_sensors/cyphal_sensor.hpp"
#include "drivers/cyphal/dsdl_codec.hpp"
#include "drivers/cyphal_types/float16.hpp"
#include "hal/baro.hpp"

namespace baro {

// The barometer on the wire: reg.udral.physics.thermodynamics.PressureTempVarTs.0.1, UDRAL's
// (public regulated data types), sealed, 21 bytes, a four-frame transfer on classic CAN:
//   uavcan.time.SynchronizedTimestamp.1.0 timestamp   # uint56 microseconds, 0 = unknown
//   uavcan.si.unit.pressure.Scalar.1.0    pressure    # float32 pascal
//   uavcan.si.unit.temperature.Scalar.1.0 temperature # float32 kelvin
//   float16[3] covariance_urt                          # upper-right triangle: Pa^2, Pa K, K^2
// The cross term is not kept (no barometer here knows one).
struct BaroWire {
    using Sample = hal::BaroSample;
    static constexpr const char* kPortName = "reg.udral.physics.thermodynamics.PressureTempVarTs.0.1";
    static constexpr size_t kSize = 21;
    static constexpr can_sensors::IdParam kNode{"CAN_BARO_NODE", 25, can_sensors::kMaxNodeId, "node-ID of the barometer"};
    static constexpr can_sensors::IdParam kSubject{"CAN_BARO_SUBJ", 1330, can_sensors::kMaxSubjectId,
                                                   "subject-ID of the barometer's PressureTempVarTs"};
    static constexpr uint64_t kTimeoutUs = 200000;  // ten periods of a 50 Hz sensor

    static size_t serialize(const Sample& s, uint8_t* out, size_t capacity) {
        if (capacity < kSize) return 0;
        cyphal::DsdlWriter w(out, capacity);
        w.put_uint(s.timestamp_us & 0x00FFFFFFFFFFFFFFull, 7);
        w.put_float32(s.pressure_pa);
        w.put_float32(s.temperature_k);
        w.put_uint(cyphal::float16_from_float(s.pressure_var_pa2), 2);
        w.put_uint(0, 2);
        w.put_uint(cyphal::float16_from_float(s.temperature_var_k2), 2);
        return w.size();
    }

    static Sample deserialize(const uint8_t* data, size_t size) {
        cyphal::DsdlReader r(data, size);
        Sample s;
        s.timestamp_us = r.get_uint(7);
        s.pressure_pa = r.get_float32();
        s.temperature_k = r.get_float32();
        s.pressure_var_pa2 = cyphal::float_from_float16(static_cast<uint16_t>(r.get_uint(2)));
        r.get_uint(2);
        s.temperature_var_k2 = cyphal::float_from_float16(static_cast<uint16_t>(r.get_uint(2)));
        return s;
    }

    // What a barometer on a flying vehicle can read: 1-1200 hPa (the range of the common MEMS
    // parts) at 150-400 K, variances finite and not negative. A corrupt pressure would be a height
    // kilometres off; it is dropped, not passed on.
    static bool plausible(const Sample& s) {
        return std::isfinite(s.pressure_pa) && s.pressure_pa >= 100.f && s.pressure_pa <= 120000.f &&
               std::isfinite(s.temperature_k) && s.temperature_k >= 150.f && s.temperature_k <= 400.f &&
               std::isfinite(s.pressure_var_pa2) && s.pressure_var_pa2 >= 0.f && std::isfinite(s.temperature_var_k2) &&
               s.temperature_var_k2 >= 0.f;
    }
};

using CyphalBaro = can_sensors::CyphalSensor<BaroWire>;

}  // namespace baro

namespace can_sensors {
template <>
struct SensorDriver<hal::BaroSample> : GenericDriver<baro::BaroWire> {};
}  // namespace can_sensors
