#include "firmware/core/crc32.hpp"

#include <gtest/gtest.h>

TEST(Crc32, CheckValueOfTheStandard) {
    const char* text = "123456789";
    EXPECT_EQ(core::crc32(reinterpret_cast<const uint8_t*>(text), 9), 0xCBF43926u);
}

TEST(Crc32, IncrementalEqualsOneShot) {
    const uint8_t data[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
    uint32_t once = core::crc32(data, sizeof(data));
    uint32_t split = core::crc32(data + 4, 6, core::crc32(data, 4));
    EXPECT_EQ(once, split);
}
