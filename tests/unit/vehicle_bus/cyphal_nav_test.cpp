#include <gtest/gtest.h>

#include "drivers/cyphal_types/local_fix.hpp"
#include "drivers/cyphal_types/vector3_sample.hpp"
#include "drivers/nav/cyphal_nav.hpp"
#include "two_nodes.hpp"

namespace {

struct NavRig : TwoNodes {
    nav::CyphalNav nav{a, nav::CyphalNavConfig{}};
    int gyro_pub = b.advertise(1300, "gyro");
    int accel_pub = b.advertise(1301, "accel");
    int fix_pub = b.advertise(1302, "fix");

    void send_vector(int pub, uint64_t stamp, float x, float y, float z) {
        cyphal::Vector3Sample s;
        s.timestamp_us = stamp;
        s.value[0] = x;
        s.value[1] = y;
        s.value[2] = z;
        uint8_t buf[cyphal::Vector3Sample::kSize];
        ASSERT_TRUE(b.publish(pub, buf, cyphal::serialize(s, buf, sizeof buf), now));
    }
};

}  // namespace

TEST(CyphalNav, GyroAndAccelOfOneSampleMakeOneImuSample) {
    NavRig r;
    ASSERT_TRUE(r.nav.subscribed());
    r.send_vector(r.gyro_pub, 4000, 0.1f, -0.2f, 0.3f);
    r.run_ms(2);
    hal::ImuSample s;
    EXPECT_FALSE(r.nav.read(s));  // half a sample is not a sample
    r.send_vector(r.accel_pub, 4000, 0.f, 0.f, -9.81f);
    r.run_ms(2);
    ASSERT_TRUE(r.nav.read(s));
    EXPECT_FLOAT_EQ(s.gyro_rad_s[1], -0.2f);
    EXPECT_FLOAT_EQ(s.accel_m_s2[2], -9.81f);
    EXPECT_FALSE(r.nav.read(s));  // read once
    EXPECT_EQ(r.nav.imu_samples(), 1u);
}

TEST(CyphalNav, MismatchedHalvesAreCountedNotMerged) {
    NavRig r;
    r.send_vector(r.gyro_pub, 4000, 1, 1, 1);
    r.send_vector(r.accel_pub, 8000, 2, 2, 2);
    r.run_ms(3);
    hal::ImuSample s;
    EXPECT_FALSE(r.nav.read(s));
    EXPECT_EQ(r.nav.unpaired_halves(), 1u);
    r.send_vector(r.gyro_pub, 8000, 3, 3, 3);  // the accel's twin arrives late: still paired
    r.run_ms(3);
    ASSERT_TRUE(r.nav.read(s));
    EXPECT_FLOAT_EQ(s.gyro_rad_s[0], 3.f);
    EXPECT_FLOAT_EQ(s.accel_m_s2[0], 2.f);
}

TEST(CyphalNav, PositionFixRoundTrip) {
    NavRig r;
    cyphal::LocalFix f;
    f.position_m[0] = 35.f;
    f.position_m[1] = 60.f;
    f.position_m[2] = -8.f;
    f.velocity_m_s[0] = 0.5f;
    f.position_std_m = 0.05f;
    f.valid = true;
    uint8_t buf[cyphal::kLocalFixSize];
    ASSERT_TRUE(r.b.publish(r.fix_pub, buf, cyphal::serialize(f, buf, sizeof buf), r.now));
    r.run_ms(3);
    hal::PositionFixSample s;
    ASSERT_TRUE(r.nav.read(s));
    EXPECT_TRUE(s.valid);
    EXPECT_FLOAT_EQ(s.position_m[1], 60.f);
    EXPECT_FLOAT_EQ(s.velocity_m_s[0], 0.5f);
    EXPECT_NEAR(s.position_std_m, 0.05f, 1e-4f);
}

// A fix keeps the time it was measured, however late it arrives; one without a timestamp
// (0: unknown) gets its arrival time.
TEST(CyphalNav, PositionFixCarriesItsMeasurementTime) {
    NavRig r;
    r.run_ms(150);
    cyphal::LocalFix f;
    f.timestamp_us = 50000;  // measured 100 ms before it is sent
    f.valid = true;
    uint8_t buf[cyphal::kLocalFixSize];
    ASSERT_TRUE(r.b.publish(r.fix_pub, buf, cyphal::serialize(f, buf, sizeof buf), r.now));
    r.run_ms(3);
    hal::PositionFixSample s;
    ASSERT_TRUE(r.nav.read(s));
    EXPECT_EQ(s.timestamp_us, 50000u);
    f.timestamp_us = 0;
    ASSERT_TRUE(r.b.publish(r.fix_pub, buf, cyphal::serialize(f, buf, sizeof buf), r.now));
    r.run_ms(3);
    ASSERT_TRUE(r.nav.read(s));
    EXPECT_GE(s.timestamp_us, 150000u);
}

TEST(CyphalNav, OtherSourcesAreIgnored) {
    TwoNodes r;
    nav::CyphalNavConfig c;
    c.source_node_id = 99;  // the publisher is node 22
    nav::CyphalNav strict{r.a, c};
    ASSERT_TRUE(strict.subscribed());
    int gyro = r.b.advertise(1300, "gyro");
    int accel = r.b.advertise(1301, "accel");
    cyphal::Vector3Sample v;
    uint8_t buf[cyphal::Vector3Sample::kSize];
    size_t n = cyphal::serialize(v, buf, sizeof buf);
    r.b.publish(gyro, buf, n, r.now);
    r.b.publish(accel, buf, n, r.now);
    r.run_ms(3);
    hal::ImuSample s;
    EXPECT_FALSE(strict.read(s));
    EXPECT_EQ(strict.ignored_sources(), 2u);
}
