#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "drivers/baro/cyphal_baro.hpp"
#include "two_nodes.hpp"

namespace {

hal::BaroSample baro_sample(uint64_t t, float pressure, float temperature, float p_var, float t_var) {
    hal::BaroSample s;
    s.timestamp_us = t;
    s.pressure_pa = pressure;
    s.temperature_k = temperature;
    s.pressure_var_pa2 = p_var;
    s.temperature_var_k2 = t_var;
    return s;
}

struct BaroRig : TwoNodes {
    can_sensors::SensorConfig<baro::BaroWire> config() {
        can_sensors::SensorConfig<baro::BaroWire> c;
        c.source_node_id = 22;  // TwoNodes' b
        return c;
    }
    baro::CyphalBaro baro{a, config()};
    int pub = b.advertise(1330, baro::BaroWire::kPortName);

    void send(const hal::BaroSample& s) {
        uint8_t buf[baro::BaroWire::kSize];
        ASSERT_TRUE(b.publish(pub, buf, baro::BaroWire::serialize(s, buf, sizeof buf), now));
    }
    void send_raw(const uint8_t* bytes, size_t n) { ASSERT_TRUE(b.publish(pub, bytes, n, now)); }
    void run(int ms) {
        run_ms(ms);
        baro.service(now);
    }
};

}  // namespace

// reg.udral.physics.thermodynamics.PressureTempVarTs.0.1: a uint56 timestamp, float32 pressure
// and temperature, then float16[3] covariance (pressure, cross, temperature). The expected bytes
// are Python's:
//   python3 -c "import struct; b = struct.pack('<Q',0x0123456789ABCD)[:7] +
//               struct.pack('<ff',95461.25,301.5) + struct.pack('<eee',2.25,0.0,0.0025);
//               print(len(b), b.hex(' '))"
TEST(CyphalBaro, GoldenBytesOfThePressureTempVarTs) {
    uint8_t b[baro::BaroWire::kSize];
    ASSERT_EQ(baro::BaroWire::serialize(baro_sample(0x0123456789ABCDull, 95461.25f, 301.5f, 2.25f, 0.0025f), b, sizeof b), 21u);
    const uint8_t expect[21] = {0xCD, 0xAB, 0x89, 0x67, 0x45, 0x23, 0x01,  // uint56 microseconds
                                0xA0, 0x72, 0xBA, 0x47,                    // 95461.25 Pa
                                0x00, 0xC0, 0x96, 0x43,                    // 301.5 K
                                0x80, 0x40, 0x00, 0x00, 0x1F, 0x19};       // 2.25 Pa^2, 0, 0.0025 K^2
    EXPECT_EQ(std::memcmp(b, expect, sizeof b), 0);
    const hal::BaroSample back = baro::BaroWire::deserialize(expect, sizeof expect);
    EXPECT_EQ(back.timestamp_us, 0x0123456789ABCDull);
    EXPECT_EQ(back.pressure_pa, 95461.25f);
    EXPECT_EQ(back.temperature_k, 301.5f);
    EXPECT_EQ(back.pressure_var_pa2, 2.25f);
    EXPECT_EQ(back.temperature_var_k2, 0.0025005340576171875f);  // binary16's nearest, as Python gives it
    EXPECT_EQ(baro::BaroWire::serialize(back, b, 20), 0u);       // no room: nothing written
}

TEST(CyphalBaro, ASampleCrossesTheBusWithItsMeasurementTime) {
    BaroRig r;
    ASSERT_TRUE(r.baro.subscribed());
    EXPECT_TRUE(r.baro.stale());  // nothing yet
    r.now = 5000;
    r.send(baro_sample(4321, 101000.f, 290.f, 1.f, 0.01f));
    r.run(3);
    hal::BaroSample s;
    ASSERT_TRUE(r.baro.read(s));
    EXPECT_EQ(s.timestamp_us, 4321u);
    EXPECT_EQ(s.pressure_pa, 101000.f);
    EXPECT_FALSE(r.baro.read(s));  // each sample once
    EXPECT_FALSE(r.baro.stale());
    EXPECT_EQ(r.baro.samples(), 1u);
}

TEST(CyphalBaro, MalformedAndImplausibleSamplesAreCountedAndDropped) {
    BaroRig r;
    const uint8_t short_one[20] = {};
    r.send_raw(short_one, sizeof short_one);
    r.run(3);
    r.send(baro_sample(1, std::numeric_limits<float>::quiet_NaN(), 290.f, 1.f, 0.f));
    r.run(3);
    r.send(baro_sample(2, 150000.f, 290.f, 1.f, 0.f));  // past 1200 hPa: no barometer reads that
    r.run(3);
    r.send(baro_sample(3, 101000.f, 20.f, 1.f, 0.f));  // 20 K
    r.run(3);
    r.send(baro_sample(4, 101000.f, 290.f, -1.f, 0.f));  // a negative variance
    r.run(3);
    hal::BaroSample s;
    EXPECT_FALSE(r.baro.read(s));
    EXPECT_EQ(r.baro.truncated(), 1u);
    EXPECT_EQ(r.baro.implausible(), 4u);
    EXPECT_EQ(r.baro.samples(), 0u);
    r.send(baro_sample(5, 101000.f, 290.f, 1.f, 0.f));  // and a good one still gets through
    r.run(3);
    EXPECT_TRUE(r.baro.read(s));
}

TEST(CyphalBaro, AnotherNodesSampleIsIgnored) {
    TwoNodes n;
    can_sensors::SensorConfig<baro::BaroWire> c;
    c.source_node_id = 23;  // not b (22)
    baro::CyphalBaro strict{n.a, c};
    const int pub = n.b.advertise(c.subject_id, baro::BaroWire::kPortName);
    uint8_t buf[baro::BaroWire::kSize];
    ASSERT_TRUE(n.b.publish(pub, buf, baro::BaroWire::serialize(baro_sample(1, 101000.f, 290.f, 1.f, 0.f), buf, sizeof buf), n.now));
    n.run_ms(3);
    hal::BaroSample s;
    EXPECT_FALSE(strict.read(s));
    EXPECT_EQ(strict.ignored_sources(), 1u);
}

// A sample left unread past the timeout (200 ms) is not handed over as current.
TEST(CyphalBaro, AnUnreadSampleGoesStaleAfterTheTimeout) {
    BaroRig r;
    r.send(baro_sample(0, 101000.f, 290.f, 1.f, 0.f));
    r.run(3);
    EXPECT_FALSE(r.baro.stale());
    r.run(150);
    EXPECT_FALSE(r.baro.stale());  // 153 ms after it arrived
    r.run(60);
    EXPECT_TRUE(r.baro.stale());
    hal::BaroSample s;
    EXPECT_FALSE(r.baro.read(s));
    EXPECT_EQ(r.baro.stale_dropped(), 1u);
}
