#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "drivers/cyphal_types/actuator_setpoint.hpp"
#include "drivers/cyphal_types/detection.hpp"
#include "drivers/cyphal_types/float16.hpp"
#include "drivers/cyphal_types/local_fix.hpp"
#include "drivers/cyphal_types/target_estimate.hpp"
#include "drivers/cyphal_types/vector3_sample.hpp"

using cyphal::float16_from_float;
using cyphal::float_from_float16;

TEST(Float16, GoldenValuesOfTheStandard) {
    EXPECT_EQ(float16_from_float(1.0f), 0x3C00);
    EXPECT_EQ(float16_from_float(-2.0f), 0xC000);
    EXPECT_EQ(float16_from_float(0.5f), 0x3800);
    EXPECT_EQ(float16_from_float(65504.0f), 0x7BFF);               // largest half
    EXPECT_EQ(float16_from_float(65520.0f), 0x7C00);               // rounds past it: infinity
    EXPECT_EQ(float16_from_float(std::ldexp(1.0f, -24)), 0x0001);  // smallest subnormal
    EXPECT_EQ(float16_from_float(std::ldexp(1.0f, -14)), 0x0400);  // smallest normal
    EXPECT_EQ(float16_from_float(0.1f), 0x2E66);
    EXPECT_EQ(float16_from_float(1.0f / 3.0f), 0x3555);
    EXPECT_EQ(float16_from_float(-0.0f), 0x8000);
    EXPECT_EQ(float16_from_float(INFINITY), 0x7C00);
    EXPECT_EQ(float16_from_float(std::ldexp(1.0f, -26)), 0x0000);  // underflow to zero
    uint16_t nan = float16_from_float(NAN);
    EXPECT_EQ(nan & 0x7C00, 0x7C00);
    EXPECT_NE(nan & 0x03FF, 0);
}

TEST(Float16, TiesRoundToEven) {
    EXPECT_EQ(float16_from_float(1.0f + std::ldexp(1.0f, -11)), 0x3C00);      // halfway, even below
    EXPECT_EQ(float16_from_float(1.0f + 3 * std::ldexp(1.0f, -11)), 0x3C02);  // halfway, even above
    EXPECT_EQ(float16_from_float(1.0f + std::ldexp(1.0f, -11) + std::ldexp(1.0f, -20)), 0x3C01);
}

// Every half that is a number survives half -> float -> half unchanged; the float it becomes is
// the exact value the bit pattern stands for.
TEST(Float16, ExhaustiveRoundTrip) {
    for (uint32_t h = 0; h <= 0xFFFF; ++h) {
        uint16_t half = static_cast<uint16_t>(h);
        float f = float_from_float16(half);
        if ((half & 0x7C00) == 0x7C00 && (half & 0x03FF) != 0) {
            EXPECT_TRUE(std::isnan(f));
            continue;
        }
        ASSERT_EQ(float16_from_float(f), half) << std::hex << h;
        int e = (half >> 10) & 0x1F;
        int m = half & 0x3FF;
        double expect = e == 0 ? std::ldexp(m, -24) : e == 31 ? INFINITY
                                                              : std::ldexp(1024 + m, e - 25);
        if (half & 0x8000) expect = -expect;
        ASSERT_EQ(static_cast<double>(f), expect) << std::hex << h;
    }
}

TEST(Vector3Sample, BytesAsTheDefinitionLaysThemOut) {
    cyphal::Vector3Sample s;
    s.timestamp_us = 0xAB02030405060708ull;  // the top byte does not fit in uint56
    s.value[0] = 1.0f;
    s.value[1] = -2.0f;
    s.value[2] = 0.0f;
    uint8_t b[19];
    ASSERT_EQ(cyphal::serialize(s, b, sizeof b), 19u);
    const uint8_t expect[19] = {0x08, 0x07, 0x06, 0x05, 0x04, 0x03, 0x02,  // uint56, little-endian
                                0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x00, 0xC0, 0, 0, 0, 0};
    EXPECT_EQ(std::memcmp(b, expect, 19), 0);
    cyphal::Vector3Sample back = cyphal::deserialize_vector3_sample(b, sizeof b);
    EXPECT_EQ(back.timestamp_us, 0x02030405060708ull);
    EXPECT_EQ(back.value[1], -2.0f);
    EXPECT_EQ(cyphal::serialize(s, b, 18), 0u);  // refuses a short buffer
}

TEST(LocalFix, RoundTripAndImplicitZeroExtension) {
    cyphal::LocalFix f;
    f.timestamp_us = 123456789;
    f.position_m[0] = 35.5f;
    f.position_m[2] = -8.25f;
    f.velocity_m_s[1] = 1.5f;
    f.position_std_m = 0.05f;
    f.velocity_std_m_s = 0.1f;
    f.valid = true;
    uint8_t b[cyphal::kLocalFixSize];
    ASSERT_EQ(cyphal::serialize(f, b, sizeof b), 36u);
    EXPECT_EQ(b[35], 1);  // the bool, last byte
    cyphal::LocalFix g = cyphal::deserialize_local_fix(b, sizeof b);
    EXPECT_EQ(g.position_m[0], 35.5f);
    EXPECT_EQ(g.position_m[2], -8.25f);
    EXPECT_EQ(g.velocity_m_s[1], 1.5f);
    EXPECT_NEAR(g.position_std_m, 0.05f, 0.05f / 1024);  // float16 precision
    EXPECT_TRUE(g.valid);
    // A truncated transfer reads as zeros past its end, so "valid" is false: never trusted.
    cyphal::LocalFix t = cyphal::deserialize_local_fix(b, 20);
    EXPECT_FALSE(t.valid);
    EXPECT_EQ(t.velocity_m_s[1], 0.f);
}

TEST(ActuatorSetpoint, Float16PairsAndReadiness) {
    cyphal::ActuatorSetpoint4 sp;
    sp.value[0] = 0.5f;
    sp.value[1] = 1.0f;
    uint8_t b[8];
    ASSERT_EQ(cyphal::serialize(sp, b, sizeof b), 8u);
    EXPECT_EQ(b[0], 0x00);
    EXPECT_EQ(b[1], 0x38);  // 0.5 = 0x3800
    EXPECT_EQ(b[3], 0x3C);  // 1.0 = 0x3C00
    cyphal::ActuatorSetpoint4 back = cyphal::deserialize_actuator_setpoint4(b, 8);
    EXPECT_EQ(back.value[0], 0.5f);
    uint8_t r[1];
    cyphal::serialize(cyphal::Readiness::Engaged, r, 1);
    EXPECT_EQ(r[0], 3);
    EXPECT_EQ(cyphal::deserialize_readiness(r, 1), cyphal::Readiness::Engaged);
    uint8_t reserved = 1;
    EXPECT_EQ(cyphal::deserialize_readiness(&reserved, 1), cyphal::Readiness::Sleep);
    EXPECT_EQ(cyphal::deserialize_readiness(nullptr, 0), cyphal::Readiness::Sleep);
}

// Golden bytes from Python's struct module ('<fff', '<eee', '<ff' after a 7-byte little-endian
// uint56), independent of the codec under test.
TEST(Detection, BytesAsTheDefinitionLaysThemOut) {
    cyphal::Detection d;
    d.timestamp_us = 0x0102030405060708ull;
    d.u_px = 320.5f;
    d.v_px = -12.25f;
    d.distance_m = 42.0f;
    d.var_u_px2 = 16.0f;
    d.var_v_px2 = 0.5f;
    d.var_distance_m2 = 17.64f;
    d.gimbal_pitch_rad = -1.25f;
    d.gimbal_yaw_rad = 3.0f;
    uint8_t b[cyphal::kDetectionSize];
    ASSERT_EQ(cyphal::serialize(d, b, sizeof b), 33u);
    const uint8_t expect[33] = {0x08, 0x07, 0x06, 0x05, 0x04, 0x03, 0x02, 0x00, 0x40, 0xA0, 0x43,
                                0x00, 0x00, 0x44, 0xC1, 0x00, 0x00, 0x28, 0x42, 0x00, 0x4C, 0x00,
                                0x38, 0x69, 0x4C, 0x00, 0x00, 0xA0, 0xBF, 0x00, 0x00, 0x40, 0x40};
    EXPECT_EQ(std::memcmp(b, expect, sizeof expect), 0);
    cyphal::Detection back = cyphal::deserialize_detection(b, sizeof b);
    EXPECT_EQ(back.timestamp_us, 0x02030405060708ull);
    EXPECT_EQ(back.u_px, 320.5f);
    EXPECT_EQ(back.v_px, -12.25f);
    EXPECT_EQ(back.distance_m, 42.0f);
    EXPECT_EQ(back.var_u_px2, 16.0f);
    EXPECT_EQ(back.var_distance_m2, 17.640625f);  // the nearest half to 17.64
    EXPECT_EQ(back.gimbal_pitch_rad, -1.25f);
    EXPECT_EQ(back.gimbal_yaw_rad, 3.0f);
    EXPECT_EQ(cyphal::serialize(d, b, 32), 0u);  // refuses a short buffer
}

// Golden bytes from Python's struct module (7-byte uint56, '<fff', '<fff', '<eee', bool byte).
TEST(TargetEstimate, BytesAsTheDefinitionLaysThemOut) {
    cyphal::TargetEstimate e;
    e.timestamp_us = 123456789;
    e.position_m[0] = 12.5f;
    e.position_m[1] = -40.25f;
    e.position_m[2] = -1.5f;
    e.velocity_m_s[0] = 3.0f;
    e.velocity_m_s[1] = -0.5f;
    e.var_position_m2[0] = 0.25f;
    e.var_position_m2[1] = 4.0f;
    e.var_position_m2[2] = 1.0f;
    e.valid = true;
    uint8_t b[cyphal::TargetEstimate::kSize];
    ASSERT_EQ(cyphal::serialize(e, b, sizeof b), 38u);
    const uint8_t expect[38] = {0x15, 0xCD, 0x5B, 0x07, 0x00, 0x00, 0x00, 0x00, 0x00, 0x48, 0x41, 0x00, 0x00,
                                0x21, 0xC2, 0x00, 0x00, 0xC0, 0xBF, 0x00, 0x00, 0x40, 0x40, 0x00, 0x00, 0x00,
                                0xBF, 0x00, 0x00, 0x00, 0x00, 0x00, 0x34, 0x00, 0x44, 0x00, 0x3C, 0x01};
    EXPECT_EQ(std::memcmp(b, expect, sizeof expect), 0);
    cyphal::TargetEstimate back = cyphal::deserialize_target_estimate(b, sizeof b);
    EXPECT_EQ(back.timestamp_us, 123456789u);
    EXPECT_EQ(back.position_m[1], -40.25f);
    EXPECT_EQ(back.velocity_m_s[1], -0.5f);
    EXPECT_EQ(back.var_position_m2[1], 4.0f);
    EXPECT_TRUE(back.valid);
    EXPECT_FALSE(cyphal::deserialize_target_estimate(b, 37).valid);  // truncated: never trusted
}
