#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "drivers/battery/cyphal_battery.hpp"
#include "two_nodes.hpp"

namespace {

battery::CyphalBatteryConfig from_b() {
    battery::CyphalBatteryConfig c;
    c.source_node_id = 22;  // TwoNodes' b
    return c;
}

struct BatteryRig : TwoNodes {
    battery::CyphalBattery battery{a, from_b()};
    int pub = b.advertise(1320, "reg.udral.physics.electricity.SourceTs.0.1");

    void send(const hal::BatterySample& s) {
        uint8_t buf[cyphal::kSourceTsSize];
        ASSERT_TRUE(b.publish(pub, buf, cyphal::serialize(s, buf, sizeof buf), now));
    }
};

hal::BatterySample sample(uint64_t t, float current, float voltage, float energy, float full) {
    hal::BatterySample s;
    s.timestamp_us = t;
    s.current_a = current;
    s.voltage_v = voltage;
    s.energy_j = energy;
    s.full_energy_j = full;
    return s;
}

}  // namespace

// reg.udral.physics.electricity.SourceTs.0.1: a uint56 timestamp, then current, voltage, energy
// and full energy, float32 little-endian each. The expected bytes are Python's:
//   python3 -c "import struct; print(struct.pack('<Q',0x0123456789ABCD)[:7].hex(' '),
//               struct.pack('<ffff',14.5,11.25,100000.0,201528.0).hex(' '))"
TEST(CyphalBattery, GoldenBytesOfTheSourceTs) {
    uint8_t b[cyphal::kSourceTsSize];
    ASSERT_EQ(cyphal::serialize(sample(0x0123456789ABCDull, 14.5f, 11.25f, 1e5f, 201528.f), b, sizeof b), 23u);
    const uint8_t expect[23] = {0xCD, 0xAB, 0x89, 0x67, 0x45, 0x23, 0x01,  // uint56 microseconds
                                0x00, 0x00, 0x68, 0x41,                    // 14.5 A
                                0x00, 0x00, 0x34, 0x41,                    // 11.25 V
                                0x00, 0x50, 0xC3, 0x47,                    // 1e5 J
                                0x00, 0xCE, 0x44, 0x48};                   // 201528 J
    EXPECT_EQ(std::memcmp(b, expect, sizeof b), 0);
    const hal::BatterySample back = cyphal::deserialize_source_ts(expect, sizeof expect);
    EXPECT_EQ(back.timestamp_us, 0x0123456789ABCDull);
    EXPECT_EQ(back.current_a, 14.5f);
    EXPECT_EQ(back.voltage_v, 11.25f);
    EXPECT_EQ(back.energy_j, 1e5f);
    EXPECT_EQ(back.full_energy_j, 201528.f);
    EXPECT_EQ(cyphal::serialize(back, b, 22), 0u);  // no room: nothing written
}

TEST(CyphalBattery, SampleCrossesTheBusWithItsMeasurementTime) {
    BatteryRig r;
    ASSERT_TRUE(r.battery.subscribed());
    r.run_ms(5);
    r.send(sample(1234, 15.f, 11.4f, 150000.f, 200000.f));
    r.run_ms(4);
    hal::BatterySample s;
    ASSERT_TRUE(r.battery.read(s));
    EXPECT_EQ(s.timestamp_us, 1234u);
    EXPECT_FLOAT_EQ(s.voltage_v, 11.4f);
    EXPECT_FLOAT_EQ(hal::remaining_fraction(s), 0.75f);
    EXPECT_FALSE(r.battery.read(s));  // read once
    EXPECT_EQ(r.battery.samples(), 1u);
}

TEST(CyphalBattery, UnstampedSampleTakesItsArrivalTime) {
    BatteryRig r;
    r.run_ms(5);
    r.send(sample(0, 15.f, 11.4f, 1.f, 2.f));
    r.run_ms(4);
    hal::BatterySample s;
    ASSERT_TRUE(r.battery.read(s));
    EXPECT_GE(s.timestamp_us, 5000u);
    EXPECT_LE(s.timestamp_us, r.now);
}

TEST(CyphalBattery, TruncatedTransferIsCountedAndDropped) {
    BatteryRig r;
    const uint8_t nineteen[19] = {};  // the energy's last float missing
    ASSERT_TRUE(r.b.publish(r.pub, nineteen, sizeof nineteen, r.now));
    r.run_ms(4);
    hal::BatterySample s;
    EXPECT_FALSE(r.battery.read(s));
    EXPECT_EQ(r.battery.truncated(), 1u);
    r.send(sample(9, 1.f, 12.f, 1.f, 2.f));  // the next whole one still gets through
    r.run_ms(4);
    EXPECT_TRUE(r.battery.read(s));
}

// Numbers no battery gives must not become an empty (or a full) pack for the failsafe.
TEST(CyphalBattery, ImplausibleSamplesAreCountedAndDropped) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const hal::BatterySample bad[] = {
        sample(1, nan, 11.f, 1.f, 2.f),
        sample(2, 1.f, -1.f, 1.f, 2.f),
        sample(3, 1.f, 11.f, -5.f, 2.f),
        sample(4, 1.f, 11.f, 3.f, 2.f),  // more than full
        sample(5, 1.f, 11.f, 1.f, std::numeric_limits<float>::infinity()),
    };
    BatteryRig r;
    for (const hal::BatterySample& b : bad) {
        r.send(b);
        r.run_ms(4);
    }
    hal::BatterySample s;
    EXPECT_FALSE(r.battery.read(s));
    EXPECT_EQ(r.battery.implausible(), 5u);
    EXPECT_TRUE(battery::plausible(sample(6, -2.f, 12.f, 2.f, 2.f)));  // charging, full: fine
}

TEST(CyphalBattery, OtherSourcesAreIgnored) {
    TwoNodes r;
    battery::CyphalBattery strict{r.a, battery::CyphalBatteryConfig{}};  // hears node 24 only
    int pub = r.b.advertise(1320, "battery");
    uint8_t buf[cyphal::kSourceTsSize];
    r.b.publish(pub, buf, cyphal::serialize(sample(5, 1.f, 12.f, 1.f, 2.f), buf, sizeof buf), r.now);
    r.run_ms(4);
    hal::BatterySample s;
    EXPECT_FALSE(strict.read(s));
    EXPECT_EQ(strict.ignored_sources(), 1u);
}

TEST(CyphalBattery, RemainingFractionUnknownWithoutFullEnergy) {
    EXPECT_LT(hal::remaining_fraction(sample(1, 1.f, 12.f, 5.f, 0.f)), 0.f);
    EXPECT_FLOAT_EQ(hal::remaining_fraction(sample(1, 1.f, 12.f, 5.f, 20.f)), 0.25f);
}
