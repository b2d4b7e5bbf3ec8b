#include <gtest/gtest.h>

#include "drivers/cyphal/crc16.hpp"
#include "drivers/cyphal/heartbeat.hpp"
#include "drivers/cyphal/length_scalar.hpp"
#include "drivers/cyphal/transfer.hpp"

using namespace cyphal;

TEST(CyphalHeartbeat, GoldenFrameFromCanFormats) {
    // 107D552A#7B000000000000E3: node 42, priority 4, uptime 123, transfer-ID 3.
    Heartbeat hb;
    hb.uptime_s = 123;
    uint8_t payload[Heartbeat::kSize];
    ASSERT_EQ(serialize(hb, payload, sizeof payload), 7u);
    hal::CanFrame frames[2];
    ASSERT_EQ(split_transfer(encode_message_id(Priority::Nominal, 7509, 42), 3, payload, 7, 0, frames, 2), 1u);
    EXPECT_EQ(frames[0].id, 0x107D552Au);
    EXPECT_TRUE(frames[0].extended());
    const uint8_t expected[8] = {0x7B, 0, 0, 0, 0, 0, 0, 0xE3};
    ASSERT_EQ(frames[0].len, 8);
    for (int i = 0; i < 8; ++i) {
        EXPECT_EQ(frames[0].data[i], expected[i]) << i;
    }
}

TEST(CyphalHeartbeat, FieldLayoutLittleEndianOneBytePerNestedType) {
    Heartbeat hb;
    hb.uptime_s = 0x12345678;
    hb.health = Health::Caution;
    hb.mode = Mode::Maintenance;
    hb.vendor_specific_status_code = 0xA5;
    uint8_t p[7];
    serialize(hb, p, sizeof p);
    const uint8_t expected[7] = {0x78, 0x56, 0x34, 0x12, 2, 2, 0xA5};
    for (int i = 0; i < 7; ++i) {
        EXPECT_EQ(p[i], expected[i]) << i;
    }
    const Heartbeat back = deserialize_heartbeat(p, 7);
    EXPECT_EQ(back.uptime_s, hb.uptime_s);
    EXPECT_EQ(back.health, Health::Caution);
    EXPECT_EQ(back.mode, Mode::Maintenance);
    EXPECT_EQ(back.vendor_specific_status_code, 0xA5);
}

TEST(CyphalHeartbeat, ShortPayloadIsZeroExtendedAndPaddingBitsIgnored) {
    const uint8_t p[5] = {1, 0, 0, 0, 0xFF};  // health byte with padding bits set, rest missing
    const Heartbeat hb = deserialize_heartbeat(p, sizeof p);
    EXPECT_EQ(hb.uptime_s, 1u);
    EXPECT_EQ(hb.health, Health::Warning);  // only the low two bits
    EXPECT_EQ(hb.mode, Mode::Operational);
    EXPECT_EQ(hb.vendor_specific_status_code, 0);
}

TEST(CyphalLengthScalar, ElevenBytesTwoFramesWithCrc) {
    LengthScalar m;
    m.timestamp_us = 0x0001020304050607ull;
    m.meter = 1.5f;  // IEEE 754: 0x3FC00000
    uint8_t p[LengthScalar::kSize];
    ASSERT_EQ(serialize(m, p, sizeof p), 11u);
    const uint8_t expected[11] = {0x07, 0x06, 0x05, 0x04, 0x03, 0x02, 0x01, 0x00, 0x00, 0xC0, 0x3F};
    for (int i = 0; i < 11; ++i) {
        EXPECT_EQ(p[i], expected[i]) << i;
    }
    hal::CanFrame f[3];
    ASSERT_EQ(split_transfer(encode_message_id(Priority::Nominal, 1100, 20), 5, p, 11, 0, f, 3), 2u);
    ASSERT_EQ(f[0].len, 8);
    EXPECT_EQ(f[0].data[7], 0xA5);  // start, toggle 1, transfer-ID 5
    ASSERT_EQ(f[1].len, 7);         // 4 payload + 2 CRC + tail
    EXPECT_EQ(f[1].data[6], 0x45);  // end, toggle 0, transfer-ID 5
    const uint16_t crc = crc16_ccitt_false(p, 11);
    EXPECT_EQ(f[1].data[4], crc >> 8);
    EXPECT_EQ(f[1].data[5], crc & 0xFF);
    const LengthScalar back = deserialize_length_scalar(p, 11);
    EXPECT_EQ(back.timestamp_us, m.timestamp_us);
    EXPECT_EQ(back.meter, 1.5f);
}

TEST(CyphalTransfer, FrameCountsAndLengthsForEveryPayloadSize) {
    uint8_t payload[64];
    for (int i = 0; i < 64; ++i) payload[i] = static_cast<uint8_t>(i * 7 + 1);
    for (size_t size = 0; size <= 64; ++size) {
        hal::CanFrame f[16];
        const size_t n = split_transfer(0x10644401u, 31, payload, size, 0, f, 16);
        // Hand count: up to 7 bytes in one frame; otherwise ceil((size + 2) / 7) frames.
        const size_t expected = size <= 7 ? 1 : (size + 2 + 6) / 7;
        ASSERT_EQ(n, expected) << size;
        size_t carried = 0;
        for (size_t i = 0; i < n; ++i) {
            const TailByte t = decode_tail(f[i].data[f[i].len - 1]);
            EXPECT_EQ(t.start, i == 0);
            EXPECT_EQ(t.end, i + 1 == n);
            EXPECT_EQ(t.toggle, i % 2 == 0);
            EXPECT_EQ(t.transfer_id, 31);
            if (i + 1 < n) {
                EXPECT_EQ(f[i].len, 8);
            }
            carried += f[i].len - 1u;
        }
        EXPECT_EQ(carried, n == 1 ? size : size + 2);
    }
    hal::CanFrame few[2];
    EXPECT_EQ(split_transfer(0, 0, payload, 20, 0, few, 2), 0u);  // needs 4 frames
}
