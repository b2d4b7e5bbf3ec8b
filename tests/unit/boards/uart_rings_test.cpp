// The boards' UART rings over board-given storage and how a write enters the transmit ring in
// each mode (console text, a resumable byte stream, whole MAVLink frames): expected bytes and
// counts written out by hand.
#include <gtest/gtest.h>

#include <string>

#include "boards/common/byte_ring.hpp"
#include "boards/common/uart_transmit.hpp"

namespace {

using boards::ByteRing;
using boards::UartMode;

std::string drain(ByteRing& ring) {
    std::string out;
    uint8_t c;
    while (ring.pop(c)) out += static_cast<char>(c);
    return out;
}

const uint8_t* bytes(const char* text) { return reinterpret_cast<const uint8_t*>(text); }

TEST(ByteRing, CapacityIsTheStorageFillsThenRefusesAndCounts) {
    uint8_t storage[8];
    ByteRing ring(storage);
    EXPECT_EQ(ring.capacity(), 8u);
    EXPECT_EQ(ring.free(), 8u);
    for (uint8_t k = 0; k < 8; ++k) EXPECT_TRUE(ring.push(k));
    EXPECT_FALSE(ring.push(99));
    EXPECT_EQ(ring.overruns(), 1u);
    EXPECT_EQ(ring.free(), 0u);
    uint8_t v = 0;
    for (uint8_t k = 0; k < 8; ++k) {
        ASSERT_TRUE(ring.pop(v));
        EXPECT_EQ(v, k);
    }
    EXPECT_FALSE(ring.pop(v));
    EXPECT_EQ(ring.high_water(), 8u);
}

// Two rings never share bytes: each is its own board-given array.
TEST(ByteRing, EachRingUsesOnlyItsOwnStorage) {
    uint8_t a_storage[4] = {}, b_storage[16] = {};
    ByteRing a(a_storage), b(b_storage);
    for (int k = 0; k < 20; ++k) b.push(0xBB);
    a.push(0xAA);
    EXPECT_EQ(a_storage[0], 0xAA);
    EXPECT_EQ(a_storage[1], 0x00);
    EXPECT_EQ(b.size(), 16u);
    EXPECT_EQ(b.overruns(), 4u);
    EXPECT_EQ(a.overruns(), 0u);
}

// The high-water mark is the most held at once, not the total through the ring.
TEST(ByteRing, HighWaterIsTheMostHeldAtOnce) {
    uint8_t storage[64];
    ByteRing ring(storage);
    uint8_t v;
    for (int round = 0; round < 100; ++round) {
        for (int k = 0; k < 5; ++k) ring.push(1);
        for (int k = 0; k < 5; ++k) ring.pop(v);
    }
    for (int k = 0; k < 9; ++k) ring.push(1);
    EXPECT_EQ(ring.high_water(), 9u);
}

TEST(UartTransmit, ConsoleSendsNewlineAsCrLfBothOrNeither) {
    uint8_t storage[8];
    ByteRing ring(storage);
    // "ab\ncd\n": a, b, CR, LF, c, d = 6 bytes; the last LF needs 2 and only 2 are left.
    EXPECT_EQ(boards::queue_transmit(ring, UartMode::Console, bytes("ab\ncd\nef"), 8), 6u);
    EXPECT_EQ(ring.size(), 8u);
    EXPECT_EQ(drain(ring), "ab\r\ncd\r\n");
    // With one byte left, a newline is not half sent.
    for (int k = 0; k < 7; ++k) ring.push('x');
    EXPECT_EQ(boards::queue_transmit(ring, UartMode::Console, bytes("\n"), 1), 0u);
    EXPECT_EQ(drain(ring), "xxxxxxx");
}

TEST(UartTransmit, BytesTakesWhatFitsUntranslated) {
    uint8_t storage[4];
    ByteRing ring(storage);
    EXPECT_EQ(boards::queue_transmit(ring, UartMode::Bytes, bytes("T1\n23"), 5), 4u);
    EXPECT_EQ(drain(ring), "T1\n2");
    EXPECT_EQ(ring.overruns(), 1u);  // the byte that did not fit was tried once
}

TEST(UartTransmit, FramesGoInWholeOrNotAtAll) {
    uint8_t storage[16];
    ByteRing ring(storage);
    EXPECT_EQ(boards::queue_transmit(ring, UartMode::Frames, bytes("0123456789"), 10), 10u);
    // 6 bytes left: a 7-byte frame is refused entire, a 6-byte one fits exactly.
    EXPECT_EQ(boards::queue_transmit(ring, UartMode::Frames, bytes("abcdefg"), 7), 0u);
    EXPECT_EQ(ring.size(), 10u);
    EXPECT_EQ(ring.overruns(), 0u);
    EXPECT_EQ(boards::queue_transmit(ring, UartMode::Frames, bytes("ABCDEF"), 6), 6u);
    EXPECT_EQ(drain(ring), "0123456789ABCDEF");
    // No newline translation on a binary link.
    EXPECT_EQ(boards::queue_transmit(ring, UartMode::Frames, bytes("\n\n"), 2), 2u);
    EXPECT_EQ(drain(ring), "\n\n");
}

}  // namespace
