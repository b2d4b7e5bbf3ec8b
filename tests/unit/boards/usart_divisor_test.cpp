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

// TELEM1 is USART2, on APB1 (42 MHz), at 57600: 42e6 / (16 x 57600) = 45.573: mantissa 45 (0x2D),
// fraction round(0.573 x 16) = round(9.17) = 9, so BRR = 0x2D9, and the line runs at
// 42e6 / (16 x 45.5625) = 57613 baud (0.02 % fast).
TEST(UsartDivisor, Telem1Usart2At57600From42MHz) {
    constexpr uint32_t brr = fmuv3::Usart::brr(42000000, 57600);
    EXPECT_EQ(brr, 0x2D9u);
    const double actual = 42e6 / (16.0 * ((brr >> 4) + (brr & 0xF) / 16.0));
    EXPECT_NEAR(actual, 57600.0, 57600.0 * 0.001);
}

}  // namespace
