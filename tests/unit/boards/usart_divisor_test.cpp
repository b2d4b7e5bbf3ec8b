#include "boards/fmuv3/usart.hpp"

#include <gtest/gtest.h>

namespace {

// RM0090 30.3.4, oversampling by 16: USARTDIV = 42 MHz / (16 x 115200) = 22.786; mantissa 22,
// fraction round(0.786 x 16) = 13, so BRR = 22 << 4 | 13 = 0x16D, and the line runs at
// 42e6 / (16 x 22.8125) = 115068 baud (0.11 % slow).
TEST(UsartDivisor, Console115200From42MHz) {
    constexpr uint32_t brr = fmuv3::Usart::brr(42000000, 115200);
    EXPECT_EQ(brr, 0x16Du);
    EXPECT_EQ(brr >> 4, 22u);
    EXPECT_EQ(brr & 0xF, 13u);
    const double actual = 42e6 / (16.0 * ((brr >> 4) + (brr & 0xF) / 16.0));
    EXPECT_NEAR(actual, 115200.0, 115200.0 * 0.002);
}

// 84 MHz (APB2 USARTs) at 57600: 84e6 / (16 x 57600) = 91.146: mantissa 91, fraction 2.33 -> 2,
// BRR = 91 << 4 | 2 = 0x5B2.
TEST(UsartDivisor, Telemetry57600From84MHz) { EXPECT_EQ(fmuv3::Usart::brr(84000000, 57600), 0x5B2u); }

}  // namespace
