#pragma once
#include <cstdint>

namespace cyphal {

// IEEE 754 binary16, as DSDL's float16 carries it. Conversion rounds to nearest, ties to even;
// values beyond the largest half (65504) become infinity, NaN stays NaN.
uint16_t float16_from_float(float value);
float float_from_float16(uint16_t half);

}  // namespace cyphal
