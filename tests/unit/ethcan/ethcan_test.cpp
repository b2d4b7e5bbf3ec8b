#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "drivers/ethcan/ethcan_codec.hpp"

// The expected bytes are written out by hand from the layout in ethcan_codec.hpp, not produced
// by the encoder.
namespace {
const uint8_t kDst[6] = {0x02, 0, 0, 0, 0, 0x02};
const uint8_t kSrc[6] = {0x02, 0, 0, 0, 0, 0x01};

hal::CanFrame heartbeat() {
    // The Cyphal heartbeat of can-formats.md: 107D552A#7B000000000000E3.
    hal::CanFrame f;
    f.id = 0x107D552A;
    f.len = 8;
    const uint8_t data[8] = {0x7B, 0, 0, 0, 0, 0, 0, 0xE3};
    std::memcpy(f.data, data, 8);
    return f;
}
}  // namespace

TEST(EthcanCodec, RecordBytesByHand) {
    uint8_t r[ethcan::kRecordBytes];
    ASSERT_TRUE(ethcan::encode_record(heartbeat(), r));
    // Identifier 0x107D552A with bit 31 (extended) set, little-endian: 2A 55 7D 90.
    const uint8_t expected[16] = {0x2A, 0x55, 0x7D, 0x90, 8, 0, 0, 0, 0x7B, 0, 0, 0, 0, 0, 0, 0xE3};
    EXPECT_EQ(0, std::memcmp(r, expected, sizeof r));

    hal::CanFrame base;
    base.id = 0x123;
    base.flags = 0;
    base.len = 2;
    base.data[0] = 0x11;
    base.data[1] = 0x22;
    ASSERT_TRUE(ethcan::encode_record(base, r));
    const uint8_t expected_base[16] = {0x23, 0x01, 0, 0, 2, 0, 0, 0, 0x11, 0x22, 0, 0, 0, 0, 0, 0};
    EXPECT_EQ(0, std::memcmp(r, expected_base, sizeof r));

    hal::CanFrame remote = base;
    remote.flags = hal::CanFrame::kRemoteFlag;
    ASSERT_TRUE(ethcan::encode_record(remote, r));
    EXPECT_EQ(r[3], 0x40);  // bit 30
    EXPECT_EQ(r[8], 0);     // a remote frame carries no data
}

TEST(EthcanCodec, RecordsRoundTrip) {
    uint8_t r[ethcan::kRecordBytes];
    hal::CanFrame out;
    ASSERT_TRUE(ethcan::encode_record(heartbeat(), r));
    ASSERT_TRUE(ethcan::decode_record(r, out));
    EXPECT_EQ(out.id, 0x107D552Au);
    EXPECT_TRUE(out.extended());
    EXPECT_FALSE(out.remote());
    EXPECT_EQ(out.len, 8);
    EXPECT_EQ(out.data[0], 0x7B);
    EXPECT_EQ(out.data[7], 0xE3);
}

TEST(EthcanCodec, RefusesWhatTheFormatCannotCarry) {
    uint8_t r[ethcan::kRecordBytes];
    hal::CanFrame f = heartbeat();
    f.flags |= hal::CanFrame::kErrorFlag;
    EXPECT_FALSE(ethcan::encode_record(f, r));
    f = heartbeat();
    f.len = 9;
    EXPECT_FALSE(ethcan::encode_record(f, r));
}

TEST(EthcanCodec, BadRecordsAreRejected) {
    uint8_t r[ethcan::kRecordBytes];
    hal::CanFrame out;
    ASSERT_TRUE(ethcan::encode_record(heartbeat(), r));
    r[4] = 9;  // length above 8
    EXPECT_FALSE(ethcan::decode_record(r, out));
    ASSERT_TRUE(ethcan::encode_record(heartbeat(), r));
    r[6] = 1;  // padding not zero
    EXPECT_FALSE(ethcan::decode_record(r, out));
    // An 11-bit identifier with bits above 0x7FF.
    const uint8_t wide[16] = {0x00, 0x08, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    EXPECT_FALSE(ethcan::decode_record(wide, out));
}

TEST(EthcanCodec, HeaderBytesByHand) {
    uint8_t h[ethcan::kHeaderBytes];
    ethcan::Header header;
    header.count = 3;
    header.sequence = 0x1234;
    ethcan::write_header(h, kDst, kSrc, header);
    const uint8_t expected[18] = {0x02, 0, 0, 0, 0, 0x02, 0x02, 0, 0, 0, 0, 0x01, 0x88, 0xB5, 1, 3, 0x34, 0x12};
    EXPECT_EQ(0, std::memcmp(h, expected, sizeof h));
}

TEST(EthcanCodec, HeaderParsingCountsWhatIsWrong) {
    std::vector<uint8_t> p(ethcan::kHeaderBytes + 2 * ethcan::kRecordBytes, 0);
    ethcan::Header header;
    header.count = 2;
    header.sequence = 7;
    ethcan::write_header(p.data(), kDst, kSrc, header);
    ethcan::Header parsed;
    ASSERT_EQ(ethcan::parse_header(p.data(), p.size(), parsed), ethcan::HeaderResult::Ok);
    EXPECT_EQ(parsed.count, 2);
    EXPECT_EQ(parsed.sequence, 7);
    // Padded by an Ethernet sender to 60 bytes: still fine.
    std::vector<uint8_t> padded = p;
    padded.resize(60, 0);
    EXPECT_EQ(ethcan::parse_header(padded.data(), padded.size(), parsed), ethcan::HeaderResult::Ok);
    // One record short of its count.
    EXPECT_EQ(ethcan::parse_header(p.data(), p.size() - 1, parsed), ethcan::HeaderResult::BadCount);
    EXPECT_EQ(ethcan::parse_header(p.data(), 10, parsed), ethcan::HeaderResult::TooShort);
    std::vector<uint8_t> ipv4 = p;
    ipv4[12] = 0x08;
    ipv4[13] = 0x00;
    EXPECT_EQ(ethcan::parse_header(ipv4.data(), ipv4.size(), parsed), ethcan::HeaderResult::NotOurs);
    std::vector<uint8_t> v2 = p;
    v2[14] = 2;
    EXPECT_EQ(ethcan::parse_header(v2.data(), v2.size(), parsed), ethcan::HeaderResult::BadVersion);
    std::vector<uint8_t> many = p;
    many[15] = static_cast<uint8_t>(ethcan::kMaxRecords + 1);
    many.resize(ethcan::kMaxFrameBytes + 100, 0);
    EXPECT_EQ(ethcan::parse_header(many.data(), many.size(), parsed), ethcan::HeaderResult::BadCount);
}
