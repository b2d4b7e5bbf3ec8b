#pragma once
#include <cstdint>

#include "hal/sample_source.hpp"

namespace hal {

// A barometer as UDRAL's pressure-temperature sample carries it: static pressure, the sensor's
// temperature and their variances, in SI units. Height comes from the pressure through an
// atmosphere model; that is the estimator's business, not the sensor's.
struct BaroSample {
    uint64_t timestamp_us = 0;       // measurement time
    float pressure_pa = 0.f;         // static pressure
    float temperature_k = 0.f;       // of the sensor (the air's, near enough, once it settled)
    float pressure_var_pa2 = 0.f;    // 0: not given
    float temperature_var_k2 = 0.f;  // 0: not given
};

using Barometer = SampleSource<BaroSample>;

// The fields in order, for the ULog logger and `listener` (firmware/core/ulog_fields.hpp,
// firmware/core/field_printer.hpp): a plain visitor, so the HAL stays free of the firmware.
template <class V>
void visit_fields(const BaroSample& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("pressure_pa", m.pressure_pa);
    v("temperature_k", m.temperature_k);
    v("pressure_var_pa2", m.pressure_var_pa2);
    v("temperature_var_k2", m.temperature_var_k2);
}

}  // namespace hal
