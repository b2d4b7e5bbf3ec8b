#include "boards/fmuv3/bxcan_images.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {

using namespace fmuv3::bxcan;

// The Heartbeat example of shared/reference/can-formats.md: 107D552A#7B000000000000E3.
hal::CanFrame heartbeat_frame() {
    hal::CanFrame f;
    f.id = 0x107D552A;
    f.flags = hal::CanFrame::kExtendedFlag;
    f.len = 8;
    const uint8_t data[8] = {0x7B, 0, 0, 0, 0, 0, 0, 0xE3};
    for (int k = 0; k < 8; ++k) f.data[k] = data[k];
    return f;
}

// Hand-derived: 0x107D552A << 3 = 0x83EAA950, plus IDE (bit 2) = 0x83EAA954; bytes 0-3 little
// endian in TDLR (0x0000007B), bytes 4-7 in TDHR (0xE3000000).
TEST(BxcanImages, HeartbeatFrameEncodesToTheManualsLayout) {
    const MailboxImage m = encode(heartbeat_frame());
    EXPECT_EQ(m.ir, 0x83EAA954u);
    EXPECT_EQ(m.dtr, 8u);
    EXPECT_EQ(m.dlr, 0x0000007Bu);
    EXPECT_EQ(m.dhr, 0xE3000000u);
}

// Standard identifiers sit in bits 31-21: 0x123 << 21 = 0x24600000.
TEST(BxcanImages, StandardIdentifierSitsInTheTopElevenBits) {
    EXPECT_EQ(identifier_image(0x123, false, false), 0x24600000u);
    EXPECT_EQ(identifier_image(0x7FF, false, true), 0xFFE00002u);
}

TEST(BxcanImages, RandomFramesSurviveEncodeDecode) {
    std::mt19937 rng(1234);
    for (int i = 0; i < 2000; ++i) {
        hal::CanFrame f;
        const bool extended = rng() & 1;
        f.flags = extended ? hal::CanFrame::kExtendedFlag : 0u;
        f.id = extended ? rng() & kExtendedMask : rng() & kStandardMask;
        f.len = static_cast<uint8_t>(rng() % 9);
        for (uint8_t k = 0; k < f.len; ++k) f.data[k] = static_cast<uint8_t>(rng());
        const MailboxImage m = encode(f);
        const hal::CanFrame back = decode(m, 77);
        EXPECT_EQ(back.id, f.id);
        EXPECT_EQ(back.flags, f.flags);
        EXPECT_EQ(back.len, f.len);
        EXPECT_EQ(back.timestamp_us, 77u);
        for (uint8_t k = 0; k < f.len; ++k) EXPECT_EQ(back.data[k], f.data[k]);
    }
}

TEST(BxcanImages, OverlongDlcIsEightBytesAndRemoteFramesCarryNoData) {
    MailboxImage m{identifier_image(0x42, true, false), 15, 0x04030201, 0x08070605};
    hal::CanFrame f = decode(m, 0);
    EXPECT_EQ(f.len, 8);
    EXPECT_EQ(f.data[7], 8);
    m.ir = identifier_image(0x42, true, true);
    m.dtr = 4;
    f = decode(m, 0);
    EXPECT_TRUE(f.remote());
    EXPECT_EQ(f.len, 4);
    EXPECT_EQ(f.data[0], 0);
}

// Hand-derived filter words: accept-all-extended needs only IDE = 1 and RTR = 0:
// FR1 = 0x4, FR2 = 0x6. Subject 7509 (Heartbeat): FR1 = (7509 << 8) << 3 | IDE = 0x00EAA804,
// FR2 = ((0x1FFF << 8) | (1 << 25)) << 3 | IDE | RTR = 0x10FFF806.
TEST(BxcanImages, FilterWordsMatchHandDerivedValues) {
    EXPECT_EQ(accept_all_extended().fr1, 0x00000004u);
    EXPECT_EQ(accept_all_extended().fr2, 0x00000006u);
    EXPECT_EQ(cyphal_subject_filter(7509).fr1, 0x00EAA804u);
    EXPECT_EQ(cyphal_subject_filter(7509).fr2, 0x10FFF806u);
}

TEST(BxcanImages, SubjectFilterAcceptsItsSubjectFromAnyNodeAndPriorityOnly) {
    const FilterBank heartbeat = cyphal_subject_filter(7509);
    EXPECT_TRUE(heartbeat.accepts(encode(heartbeat_frame()).ir));
    for (uint32_t priority = 0; priority < 8; ++priority) {
        for (uint32_t node = 0; node < 128; node += 7) {
            const uint32_t id = (priority << 26) | (3u << 21) | (7509u << 8) | node;
            EXPECT_TRUE(heartbeat.accepts(identifier_image(id, true, false)));
        }
    }
    EXPECT_FALSE(heartbeat.accepts(identifier_image(0x107D562A, true, false)));               // subject 7510
    EXPECT_FALSE(heartbeat.accepts(identifier_image(0x107D552A | (1u << 25), true, false)));  // a service
    EXPECT_FALSE(heartbeat.accepts(identifier_image(0x107D552A, true, true)));                // remote frame
    EXPECT_FALSE(heartbeat.accepts(identifier_image(0x52A, false, false)));                   // standard frame
}

TEST(BxcanImages, ServiceFilterAcceptsRequestsAndResponsesToItsNodeOnly) {
    const FilterBank to_node_10 = cyphal_service_filter(10);
    const uint32_t request = (4u << 26) | (1u << 25) | (1u << 24) | (430u << 14) | (10u << 7) | 42u;
    const uint32_t response = (4u << 26) | (1u << 25) | (430u << 14) | (10u << 7) | 42u;
    EXPECT_TRUE(to_node_10.accepts(identifier_image(request, true, false)));
    EXPECT_TRUE(to_node_10.accepts(identifier_image(response, true, false)));
    EXPECT_FALSE(to_node_10.accepts(identifier_image(request ^ (1u << 7), true, false)));  // node 11
    EXPECT_FALSE(to_node_10.accepts(encode(heartbeat_frame()).ir));                        // a message
}

TEST(BxcanImages, AcceptAllExtendedTakesEveryExtendedDataFrameAndNothingElse) {
    const FilterBank all = accept_all_extended();
    std::mt19937 rng(99);
    for (int i = 0; i < 1000; ++i) {
        const uint32_t id = rng() & kExtendedMask;
        EXPECT_TRUE(all.accepts(identifier_image(id, true, false)));
        EXPECT_FALSE(all.accepts(identifier_image(id, true, true)));
        EXPECT_FALSE(all.accepts(identifier_image(id & kStandardMask, false, false)));
    }
}

}  // namespace
