#include <gtest/gtest.h>

#include <cstring>

#include "drivers/cyphal/can_id.hpp"
#include "drivers/cyphal/crc16.hpp"

using namespace cyphal;

TEST(CyphalCrc, CheckValueOf123456789) {
    const char* text = "123456789";
    EXPECT_EQ(crc16_ccitt_false(reinterpret_cast<const uint8_t*>(text), std::strlen(text)), 0x29B1);
}

TEST(CyphalCrc, ResidueOverPayloadAndBigEndianCrcIsZero) {
    uint8_t buf[11] = {'1', '2', '3', '4', '5', '6', '7', '8', '9', 0x29, 0xB1};
    EXPECT_EQ(crc16_ccitt_false(buf, sizeof buf), 0);
}

TEST(CyphalCrc, ContinuationEqualsOneRun) {
    const uint8_t data[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
    EXPECT_EQ(crc16_ccitt_false(data + 4, 6, crc16_ccitt_false(data, 4)), crc16_ccitt_false(data, 10));
}

TEST(CyphalCrc, EqualsTheBitwiseDefinitionOnEveryByteAndLength) {
    // The polynomial division a bit at a time, as the CRC is defined, against the table's.
    auto bitwise = [](const uint8_t* p, size_t n, uint16_t crc) {
        for (size_t i = 0; i < n; ++i) {
            crc = static_cast<uint16_t>(crc ^ (p[i] << 8));
            for (int bit = 0; bit < 8; ++bit)
                crc = static_cast<uint16_t>((crc & 0x8000u) != 0 ? (crc << 1) ^ 0x1021u : crc << 1);
        }
        return crc;
    };
    uint8_t buf[300];
    uint32_t x = 12345;
    for (uint8_t& b : buf) b = static_cast<uint8_t>((x = x * 1103515245u + 12345u) >> 16);
    for (int v = 0; v < 256; ++v) {  // every byte value alone, from two starting registers
        const uint8_t one = static_cast<uint8_t>(v);
        EXPECT_EQ(crc16_ccitt_false(&one, 1), bitwise(&one, 1, 0xFFFF)) << v;
        EXPECT_EQ(crc16_ccitt_false(&one, 1, 0x1234), bitwise(&one, 1, 0x1234)) << v;
    }
    for (size_t n = 0; n <= sizeof buf; ++n) EXPECT_EQ(crc16_ccitt_false(buf, n), bitwise(buf, n, 0xFFFF)) << n;
}

TEST(CyphalCanId, HeartbeatIdentifierFromNode42) {
    // 4<<26 | 3<<21 (reserved ones) | 7509<<8 | 42, by hand: 0x10000000+0x600000+0x1D5500+0x2A.
    EXPECT_EQ(encode_message_id(Priority::Nominal, 7509, 42), 0x107D552Au);
}

TEST(CyphalCanId, ServiceRequestIdentifierHandDerived) {
    // GetInfo (430) request from 1 to 42 at nominal priority:
    // 4<<26 | 1<<25 | 1<<24 | 430<<14 | 42<<7 | 1 = 0x10000000+0x2000000+0x1000000+0x6B8000+0x1500+1.
    EXPECT_EQ(encode_service_id(Priority::Nominal, true, 430, 42, 1), 0x136B9501u);
    CanId id;
    ASSERT_EQ(decode_id(0x136B9501u, id), IdDecodeResult::Ok);
    EXPECT_EQ(id.kind, FrameKind::Request);
    EXPECT_EQ(id.port_id, 430);
    EXPECT_EQ(id.destination_node_id, 42);
    EXPECT_EQ(id.source_node_id, 1);
    EXPECT_EQ(id.priority, Priority::Nominal);
    ASSERT_EQ(decode_id(encode_service_id(Priority::Slow, false, 511, 127, 0), id), IdDecodeResult::Ok);
    EXPECT_EQ(id.kind, FrameKind::Response);
    EXPECT_EQ(id.port_id, 511);
    EXPECT_EQ(id.destination_node_id, 127);
    EXPECT_EQ(id.priority, Priority::Slow);
}

TEST(CyphalCanId, MessageRoundTripOverAllFields) {
    for (uint8_t p = 0; p < 8; ++p) {
        for (uint16_t subject : {0, 1, 1100, 7509, 8191}) {
            for (uint8_t src : {0, 1, 42, 127}) {
                CanId id;
                ASSERT_EQ(decode_id(encode_message_id(static_cast<Priority>(p), subject, src), id), IdDecodeResult::Ok);
                EXPECT_EQ(id.kind, FrameKind::Message);
                EXPECT_FALSE(id.anonymous);
                EXPECT_EQ(static_cast<uint8_t>(id.priority), p);
                EXPECT_EQ(id.port_id, subject);
                EXPECT_EQ(id.source_node_id, src);
            }
        }
    }
}

TEST(CyphalCanId, ReservedBitsAreRefused) {
    CanId id;
    EXPECT_EQ(decode_id(0x107D552Au | (1u << 23), id), IdDecodeResult::ReservedBitSet);
    EXPECT_EQ(decode_id(0x107D552Au | (1u << 7), id), IdDecodeResult::ReservedBitSet);
    // Bits 22-21 are sent as 1 but a receiver must not care about them.
    EXPECT_EQ(decode_id(0x107D552Au & ~(3u << 21), id), IdDecodeResult::Ok);
    EXPECT_EQ(id.port_id, 7509);
    // Anonymous flag.
    ASSERT_EQ(decode_id(0x107D552Au | (1u << 24), id), IdDecodeResult::Ok);
    EXPECT_TRUE(id.anonymous);
}

TEST(CyphalTail, GoldenBytesAndRoundTrip) {
    EXPECT_EQ(encode_tail({true, true, true, 3}), 0xE3);     // single frame, transfer-ID 3
    EXPECT_EQ(encode_tail({true, false, true, 31}), 0xBF);   // first of several
    EXPECT_EQ(encode_tail({false, false, false, 0}), 0x00);  // middle, toggle 0
    EXPECT_EQ(encode_tail({false, true, true, 7}), 0x67);    // last, toggle 1
    for (int b = 0; b < 256; ++b) {
        EXPECT_EQ(encode_tail(decode_tail(static_cast<uint8_t>(b))), b);
    }
}
