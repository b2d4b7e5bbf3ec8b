// Bad input is counted under its reason and dropped, and the parser stays in step: the good
// frame after each bad one still parses.
#include <gtest/gtest.h>

#include "firmware/mavlink/crc_x25.hpp"
#include "tests/unit/mavlink/golden.hpp"

using namespace mavlink;
using namespace mavlink_test;

namespace {

std::vector<uint8_t> concat(std::vector<uint8_t> a, const std::vector<uint8_t>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

}  // namespace

TEST(MavlinkParserErrors, BadCrcDroppedNextFrameParses) {
    std::vector<uint8_t> bad = golden_bytes("attitude");
    bad[14] ^= 0x40;
    Parser parser;
    EXPECT_EQ(feed(parser, concat(bad, golden_bytes("heartbeat"))), 1);
    EXPECT_EQ(parser.counters().bad_crc, 1u);
    EXPECT_EQ(parser.frame().msgid, kHeartbeat);
}

TEST(MavlinkParserErrors, WrongCrcExtraIsABadCrc) {
    // The checksum over the right bytes but without CRC_EXTRA: a sender with another layout.
    std::vector<uint8_t> f = golden_bytes("heartbeat");
    uint16_t crc = crc_accumulate(f.data() + 1, f.size() - 3, kCrcInit);
    f[f.size() - 2] = static_cast<uint8_t>(crc);
    f[f.size() - 1] = static_cast<uint8_t>(crc >> 8);
    Parser parser;
    EXPECT_EQ(feed(parser, f), 0);
    EXPECT_EQ(parser.counters().bad_crc, 1u);
}

TEST(MavlinkParserErrors, UnknownMessageSkippedByItsLength) {
    // msgid 9999 with a payload holding what looks like start bytes: skipped whole, not rescanned.
    std::vector<uint8_t> unknown = {0xFD, 4, 0, 0, 0, 1, 1, 0x0F, 0x27, 0x00, 0xFD, 0xFE, 0xFD, 0xFE, 0x12, 0x34};
    Parser parser;
    EXPECT_EQ(feed(parser, concat(unknown, golden_bytes("heartbeat"))), 1);
    EXPECT_EQ(parser.counters().unknown_msg, 1u);
    EXPECT_EQ(parser.counters().frames, 1u);
    EXPECT_EQ(parser.counters().noise_bytes, 0u);
}

TEST(MavlinkParserErrors, OverlongPayloadCounted) {
    // A HEARTBEAT claiming 20 bytes (it has 9): skipped by its length.
    std::vector<uint8_t> f = {0xFD, 20, 0, 0, 0, 1, 1, 0, 0, 0};
    f.resize(f.size() + 20 + 2, 0xAA);
    Parser parser;
    EXPECT_EQ(feed(parser, concat(f, golden_bytes("attitude"))), 1);
    EXPECT_EQ(parser.counters().overlong, 1u);
    EXPECT_EQ(parser.frame().msgid, kAttitude);
}

TEST(MavlinkParserErrors, ShortV1FrameIsTruncated) {
    // A v1 COMMAND_LONG of 10 bytes: MAVLink 1 never truncates, so it is damaged.
    std::vector<uint8_t> f = {0xFE, 10, 0, 255, 190, 76};
    f.resize(f.size() + 10 + 2, 0);
    Parser parser;
    EXPECT_EQ(feed(parser, concat(f, golden_bytes("heartbeat"))), 1);
    EXPECT_EQ(parser.counters().truncated, 1u);
}

TEST(MavlinkParserErrors, DatagramEndingMidFrameIsTruncated) {
    std::vector<uint8_t> f = golden_bytes("attitude");
    f.resize(f.size() - 5);
    Parser parser;
    EXPECT_EQ(feed(parser, f), 0);
    parser.end_of_datagram();
    EXPECT_EQ(parser.counters().truncated, 1u);
    EXPECT_EQ(feed(parser, golden_bytes("heartbeat")), 1);
    parser.end_of_datagram();  // between frames: nothing cut off
    EXPECT_EQ(parser.counters().truncated, 1u);
}

TEST(MavlinkParserErrors, UnknownIncompatFlagResynchronises) {
    std::vector<uint8_t> f = golden_bytes("heartbeat");
    f[2] = 0x02;
    Parser parser;
    EXPECT_EQ(feed(parser, concat(f, golden_bytes("heartbeat"))), 1);
    EXPECT_EQ(parser.counters().bad_flags, 1u);
}

TEST(MavlinkParserErrors, NoiseBetweenFramesCounted) {
    std::vector<uint8_t> noise = {0x00, 0x11, 0x22};
    Parser parser;
    EXPECT_EQ(feed(parser, concat(concat(noise, golden_bytes("heartbeat")), noise)), 1);
    EXPECT_EQ(parser.counters().noise_bytes, 6u);
}

TEST(MavlinkParserErrors, EveryCutAndEveryFlipOfEveryGoldenIsSurvived) {
    // Each golden frame cut at each length, then each byte flipped: never accepted damaged
    // (a flip of the sequence or an ID changes what the CRC covers, so it is a bad CRC too), and
    // the next good frame always parses.
    for (const Golden& g : kGolden) {
        const std::vector<uint8_t> good = from_hex(g.hex);
        for (size_t cut = 1; cut < good.size(); ++cut) {
            Parser parser;
            std::vector<uint8_t> part(good.begin(), good.begin() + static_cast<long>(cut));
            EXPECT_EQ(feed(parser, part), 0) << g.name << " cut " << cut;
            parser.end_of_datagram();
            EXPECT_EQ(feed(parser, good), 1) << g.name << " cut " << cut;
        }
        // The signature (a signed frame's last 13 bytes) is outside the checksum: the signing
        // check's business (signing_test.cpp), not the parser's.
        const bool is_signed = good[0] == kStartV2 && (good[2] & kIncompatSigned) != 0;
        const size_t covered = good.size() - (is_signed ? kSignatureLen : 0);
        for (size_t at = 1; at < covered; ++at) {
            Parser parser;
            std::vector<uint8_t> bad = good;
            bad[at] ^= 0x01;
            feed(parser, bad);
            parser.end_of_datagram();
            EXPECT_EQ(parser.counters().frames, 0u) << g.name << " flip " << at;
            EXPECT_EQ(feed(parser, good), 1) << g.name << " flip " << at;
        }
    }
}
