#include <gtest/gtest.h>

#include <cstring>

#include "drivers/mag/cyphal_mag.hpp"
#include "two_nodes.hpp"

namespace {

struct MagRig : TwoNodes {
    mag::CyphalMag mag{a, mag::CyphalMagConfig{}};  // hears node 22 (b) on subject 1303
    int pub = b.advertise(1303, "uavcan.si.sample.magnetic_field_strength.Vector3.1.0");

    void send(const hal::MagSample& s) {
        uint8_t buf[cyphal::Vector3Sample::kSize];
        ASSERT_TRUE(b.publish(pub, buf, cyphal::serialize(mag::to_message(s), buf, sizeof buf), now));
    }
};

hal::MagSample sample(uint64_t t, float x, float y, float z) {
    hal::MagSample s;
    s.timestamp_us = t;
    s.field_gauss[0] = x;
    s.field_gauss[1] = y;
    s.field_gauss[2] = z;
    return s;
}

}  // namespace

// uavcan.si.sample.magnetic_field_strength.Vector3.1.0 is a uint56 timestamp then float32[3] in
// tesla, little-endian. 0.25, -0.5 and 0.125 gauss are 2.5e-5, -5e-5 and 1.25e-5 tesla. The
// expected bytes are Python's, computed independently of this code:
//   python3 -c "import struct; print(struct.pack('<Q',0x0123456789ABCD)[:7].hex(' '),
//               struct.pack('<fff',2.5e-5,-5e-5,1.25e-5).hex(' '))"
//   -> cd ab 89 67 45 23 01  17 b7 d1 37 17 b7 51 b8 17 b7 51 37
TEST(CyphalMag, GoldenBytesOfTheVector3InTesla) {
    uint8_t b[19];
    ASSERT_EQ(cyphal::serialize(mag::to_message(sample(0x0123456789ABCDull, 0.25f, -0.5f, 0.125f)), b, sizeof b), 19u);
    const uint8_t expect[19] = {0xCD, 0xAB, 0x89, 0x67, 0x45, 0x23, 0x01,  // uint56 microseconds
                                0x17, 0xB7, 0xD1, 0x37,                    // 2.5e-5 T
                                0x17, 0xB7, 0x51, 0xB8,                    // -5e-5 T
                                0x17, 0xB7, 0x51, 0x37};                   // 1.25e-5 T
    EXPECT_EQ(std::memcmp(b, expect, sizeof b), 0);
    const hal::MagSample back = mag::from_message(cyphal::deserialize_vector3_sample(expect, sizeof expect));
    EXPECT_EQ(back.timestamp_us, 0x0123456789ABCDull);
    EXPECT_FLOAT_EQ(back.field_gauss[0], 0.25f);
    EXPECT_FLOAT_EQ(back.field_gauss[1], -0.5f);
    EXPECT_FLOAT_EQ(back.field_gauss[2], 0.125f);
}

TEST(CyphalMag, SampleCrossesTheBusWithItsMeasurementTime) {
    MagRig r;
    ASSERT_TRUE(r.mag.subscribed());
    r.run_ms(5);
    r.send(sample(1234, 0.21f, -0.017f, 0.452f));  // measured well before it is sent
    r.run_ms(3);
    hal::MagSample s;
    ASSERT_TRUE(r.mag.read(s));
    EXPECT_EQ(s.timestamp_us, 1234u);
    EXPECT_FLOAT_EQ(s.field_gauss[0], 0.21f);
    EXPECT_FLOAT_EQ(s.field_gauss[1], -0.017f);
    EXPECT_FLOAT_EQ(s.field_gauss[2], 0.452f);
    EXPECT_FALSE(r.mag.read(s));  // read once
    EXPECT_EQ(r.mag.samples(), 1u);
}

TEST(CyphalMag, UnstampedSampleTakesItsArrivalTime) {
    MagRig r;
    r.run_ms(5);
    r.send(sample(0, 0.1f, 0.f, 0.4f));  // SynchronizedTimestamp 0: unknown
    r.run_ms(3);
    hal::MagSample s;
    ASSERT_TRUE(r.mag.read(s));
    EXPECT_GE(s.timestamp_us, 5000u);
    EXPECT_LE(s.timestamp_us, r.now);
}

TEST(CyphalMag, TruncatedTransferIsCountedAndDropped) {
    MagRig r;
    const uint8_t twelve[12] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};  // a timestamp and one float and a bit
    ASSERT_TRUE(r.b.publish(r.pub, twelve, sizeof twelve, r.now));
    r.run_ms(3);
    hal::MagSample s;
    EXPECT_FALSE(r.mag.read(s));
    EXPECT_EQ(r.mag.truncated(), 1u);
    EXPECT_EQ(r.mag.samples(), 0u);
    r.send(sample(9, 0.3f, 0.f, 0.f));  // the next whole one still gets through
    r.run_ms(3);
    ASSERT_TRUE(r.mag.read(s));
    EXPECT_FLOAT_EQ(s.field_gauss[0], 0.3f);
}

TEST(CyphalMag, NewerSampleReplacesAnUnreadOne) {
    MagRig r;
    r.send(sample(10, 0.1f, 0.f, 0.f));
    r.run_ms(3);
    r.send(sample(20, 0.2f, 0.f, 0.f));
    r.run_ms(3);
    hal::MagSample s;
    ASSERT_TRUE(r.mag.read(s));
    EXPECT_EQ(s.timestamp_us, 20u);
    EXPECT_EQ(r.mag.overwritten(), 1u);
}

TEST(CyphalMag, OtherSourcesAreIgnored) {
    TwoNodes r;
    mag::CyphalMagConfig c;
    c.source_node_id = 99;  // the publisher is node 22
    mag::CyphalMag strict{r.a, c};
    int pub = r.b.advertise(c.subject_id, "mag");
    uint8_t buf[cyphal::Vector3Sample::kSize];
    r.b.publish(pub, buf, cyphal::serialize(mag::to_message(sample(5, 1, 1, 1)), buf, sizeof buf), r.now);
    r.run_ms(3);
    hal::MagSample s;
    EXPECT_FALSE(strict.read(s));
    EXPECT_EQ(strict.ignored_sources(), 1u);
}
