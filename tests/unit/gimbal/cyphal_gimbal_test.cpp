#include <gtest/gtest.h>

#include <deque>
#include <vector>

#include "drivers/cyphal/node.hpp"
#include "drivers/cyphal/rx_session.hpp"
#include "drivers/cyphal/frame_parser.hpp"
#include "drivers/gimbal/cyphal_gimbal.hpp"
#include "drivers/gimbal/gimbal_types.hpp"

namespace {
class RecordingBus : public hal::CanBus {
public:
    bool send(const hal::CanFrame& f) override {
        sent.push_back(f);
        return true;
    }
    bool receive(hal::CanFrame& f) override {
        if (inbox.empty()) return false;
        f = inbox.front();
        inbox.pop_front();
        return true;
    }
    hal::CanBusCounters counters() const override { return {}; }
    void push_status(float pitch, float yaw, uint8_t tid, uint64_t t_us, uint8_t source = 21) {
        gimbal::Angles a{};
        a.pitch_rad = pitch;
        a.yaw_rad = yaw;
        uint8_t p[8];
        gimbal::serialize(a, p, 8);
        hal::CanFrame f[2];
        const size_t n = cyphal::split_transfer(cyphal::encode_message_id(cyphal::Priority::Nominal, 1201, source), tid, p,
                                                8, t_us, f, 2);
        for (size_t i = 0; i < n; ++i) inbox.push_back(f[i]);
    }
    // Reassembles the command transfers sent on subject 1200 with an independent session.
    std::vector<gimbal::Angles> commands() const {
        std::vector<gimbal::Angles> out;
        uint8_t buf[10];
        cyphal::RxSession s;
        s.init(buf, 8, 1);
        cyphal::ErrorCounters errors;
        for (const auto& f : sent) {
            cyphal::RxFrame rx;
            cyphal::Error why;
            if (!cyphal::parse_frame(f, rx, why) || rx.id.port_id != 1200) continue;
            if (s.accept(rx, 2000000, errors)) out.push_back(gimbal::deserialize_angles(s.payload(), s.size()));
        }
        EXPECT_EQ(errors.abandoned_transfers(), 0u);
        return out;
    }
    std::vector<hal::CanFrame> sent;
    std::deque<hal::CanFrame> inbox;
};
}  // namespace

TEST(GimbalTypes, LittleEndianFloat32Pair) {
    gimbal::Angles a;
    a.pitch_rad = -1.5f;  // 0xBFC00000
    a.yaw_rad = 2.0f;     // 0x40000000
    uint8_t p[8];
    ASSERT_EQ(gimbal::serialize(a, p, 8), 8u);
    const uint8_t expected[8] = {0x00, 0x00, 0xC0, 0xBF, 0x00, 0x00, 0x00, 0x40};
    for (int i = 0; i < 8; ++i) EXPECT_EQ(p[i], expected[i]) << i;
}

TEST(CyphalGimbal, SendsCommandAtFixedRateOnlyAfterFirstCommand) {
    RecordingBus bus;
    cyphal::NodeConfig nc;
    nc.heartbeat_period_us = 100000000;  // keep heartbeats out of the count
    cyphal::Node node(bus, nc);
    gimbal::CyphalGimbal g(node, gimbal::CyphalGimbalConfig{});
    ASSERT_TRUE(g.ready());
    for (uint64_t t = 0; t < 100000; t += 4000) {  // I/O task at 250 Hz
        node.service(t);
        g.service(t);
    }
    EXPECT_TRUE(bus.commands().empty());
    g.command(-0.5f, 0.25f);
    for (uint64_t t = 100000; t < 1100000; t += 4000) {
        node.service(t);
        g.service(t);
    }
    const auto cmds = bus.commands();
    EXPECT_EQ(cmds.size(), 50u);  // 50 Hz over one second
    EXPECT_EQ(g.commands_sent(), 50u);
    ASSERT_FALSE(cmds.empty());
    EXPECT_FLOAT_EQ(cmds.back().pitch_rad, -0.5f);
    EXPECT_FLOAT_EQ(cmds.back().yaw_rad, 0.25f);
}

TEST(CyphalGimbal, StatusOnlineUntilSilentForTimeout) {
    RecordingBus bus;
    cyphal::Node node(bus, cyphal::NodeConfig{});
    gimbal::CyphalGimbal g(node, gimbal::CyphalGimbalConfig{});
    EXPECT_FALSE(g.status().online);
    bus.push_status(-0.3f, 0.1f, 0, 1000);
    node.service(1000);
    g.service(1000);
    hal::GimbalStatus s = g.status();
    EXPECT_TRUE(s.online);
    EXPECT_FLOAT_EQ(s.pitch_rad, -0.3f);
    EXPECT_FLOAT_EQ(s.yaw_rad, 0.1f);
    node.service(501000);
    g.service(501000);
    EXPECT_TRUE(g.status().online);
    node.service(501001);
    g.service(501001);
    EXPECT_FALSE(g.status().online);
    bus.push_status(0.f, 0.f, 1, 600000, 99);  // another node's status does not revive it
    node.service(600000);
    g.service(600000);
    EXPECT_FALSE(g.status().online);
}
