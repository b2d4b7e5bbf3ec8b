#include <gtest/gtest.h>

#include <cmath>
#include <deque>

#include "drivers/cyphal/io_service_group.hpp"
#include "drivers/cyphal/length_scalar.hpp"
#include "drivers/cyphal/node.hpp"
#include "drivers/sonar/cyphal_sonar.hpp"

namespace {
class InboxBus : public hal::CanBus {
public:
    bool send(const hal::CanFrame&) override { return true; }
    bool receive(hal::CanFrame& f) override {
        if (inbox.empty()) return false;
        f = inbox.front();
        inbox.pop_front();
        return true;
    }
    hal::CanBusCounters counters() const override { return {}; }
    void push_range(float meter, uint8_t source, uint8_t tid, uint64_t t_us, uint16_t subject = 1100) {
        cyphal::LengthScalar m;
        m.meter = meter;
        uint8_t p[cyphal::LengthScalar::kSize];
        cyphal::serialize(m, p, sizeof p);
        hal::CanFrame f[2];
        const size_t n = cyphal::split_transfer(cyphal::encode_message_id(cyphal::Priority::Nominal, subject, source),
                                                tid, p, sizeof p, t_us, f, 2);
        for (size_t i = 0; i < n; ++i) inbox.push_back(f[i]);
    }
    std::deque<hal::CanFrame> inbox;
};

struct Rig {
    InboxBus bus;
    cyphal::Node node{bus, cyphal::NodeConfig{}};
    sonar::CyphalSonar sonar{node, sonar::CyphalSonarConfig{}};
    cyphal::IoServiceGroup<2> io;
    Rig() {
        io.add(node);
        io.add(sonar);
    }
};
}  // namespace

TEST(CyphalSonar, FreshReadingIsValidWithRangeLimits) {
    Rig r;
    ASSERT_TRUE(r.sonar.subscribed());
    hal::RangeSample s;
    r.io.service(0);
    EXPECT_FALSE(r.sonar.read(s));
    EXPECT_FALSE(s.valid);  // nothing received yet
    r.bus.push_range(2.5f, 20, 0, 1000);
    r.io.service(1000);
    EXPECT_TRUE(r.sonar.read(s));
    EXPECT_TRUE(s.valid);
    EXPECT_FLOAT_EQ(s.distance_m, 2.5f);
    EXPECT_FLOAT_EQ(s.min_range_m, 0.02f);
    EXPECT_FLOAT_EQ(s.max_range_m, 5.0f);
    EXPECT_EQ(s.timestamp_us, 1000u);
    EXPECT_FALSE(r.sonar.read(s));  // nothing newer
    EXPECT_TRUE(s.valid);
}

TEST(CyphalSonar, StaleAfterTimeoutNeverReusedAsCurrent) {
    Rig r;
    hal::RangeSample s;
    r.bus.push_range(1.0f, 20, 0, 0);
    r.io.service(0);
    r.sonar.read(s);
    EXPECT_TRUE(s.valid);
    r.io.service(200000);  // exactly the timeout: still valid
    r.sonar.read(s);
    EXPECT_TRUE(s.valid);
    r.io.service(200001);
    r.sonar.read(s);
    EXPECT_FALSE(s.valid);
    EXPECT_FLOAT_EQ(s.distance_m, 1.0f);  // the value is kept for diagnostics, flagged invalid
    r.bus.push_range(1.1f, 20, 1, 300000);
    r.io.service(300000);
    EXPECT_TRUE(r.sonar.read(s));
    EXPECT_TRUE(s.valid);
}

TEST(CyphalSonar, OutOfRangeNanAndForeignSourceAreNotValid) {
    Rig r;
    hal::RangeSample s;
    r.bus.push_range(6.0f, 20, 0, 0);
    r.io.service(0);
    EXPECT_TRUE(r.sonar.read(s));
    EXPECT_FALSE(s.valid);
    r.bus.push_range(0.01f, 20, 1, 10);
    r.io.service(10);
    r.sonar.read(s);
    EXPECT_FALSE(s.valid);
    r.bus.push_range(std::nanf(""), 20, 2, 20);
    r.io.service(20);
    r.sonar.read(s);
    EXPECT_FALSE(s.valid);
    r.bus.push_range(3.0f, 33, 0, 30);  // another node on the same subject
    r.io.service(30);
    EXPECT_FALSE(r.sonar.read(s));
    EXPECT_EQ(r.sonar.ignored_sources(), 1u);
    r.bus.push_range(5.0f, 20, 3, 40);  // the upper limit itself is usable
    r.io.service(40);
    r.sonar.read(s);
    EXPECT_TRUE(s.valid);
}
