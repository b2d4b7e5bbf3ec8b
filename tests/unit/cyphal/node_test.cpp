#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "drivers/cyphal/heartbeat.hpp"
#include "drivers/cyphal/node.hpp"
#include "fake_can_bus.hpp"

using namespace cyphal;

namespace {
hal::CanFrame heartbeat_frame(uint8_t node_id, uint32_t uptime, uint8_t tid, uint64_t t_us, Health health = Health::Nominal) {
    Heartbeat hb;
    hb.uptime_s = uptime;
    hb.health = health;
    uint8_t p[7];
    serialize(hb, p, 7);
    hal::CanFrame f[1];
    split_transfer(encode_message_id(Priority::Nominal, 7509, node_id), tid, p, 7, t_us, f, 1);
    return f[0];
}

struct Recorder {
    std::vector<std::vector<uint8_t>> payloads;
    std::vector<uint8_t> sources;
    static void handler(void* ctx, const Transfer& t) {
        auto* self = static_cast<Recorder*>(ctx);
        self->payloads.emplace_back(t.payload, t.payload + t.size);
        self->sources.push_back(t.source_node_id);
    }
};
}  // namespace

TEST(CyphalNode, SendsHeartbeatAtOneHertzWithUptimeAndTransferId) {
    FakeCanBus bus;
    NodeConfig cfg;
    cfg.node_id = 42;
    Node node(bus, cfg);
    for (uint64_t t = 0; t <= 3500000; t += 10000) node.service(t);
    ASSERT_EQ(bus.sent.size(), 4u);  // t = 0, 1, 2, 3 s
    for (size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(bus.sent[i].id, 0x107D552Au);
        EXPECT_EQ(bus.sent[i].len, 8);
        EXPECT_EQ(bus.sent[i].data[0], i);          // uptime in seconds
        EXPECT_EQ(bus.sent[i].data[7], 0xE0u | i);  // single frame, transfer-ID counts per port
    }
}

TEST(CyphalNode, NodeTableFromHeartbeatsLostAfterThreeSeconds) {
    FakeCanBus bus;
    Node node(bus, NodeConfig{});
    bus.inbox.push_back(heartbeat_frame(20, 5, 0, 1000, Health::Advisory));
    node.service(1000);
    hal::CanNodeInfo info;
    ASSERT_EQ(node.node_count(), 1u);
    ASSERT_TRUE(node.node(0, info));
    EXPECT_EQ(info.node_id, 20);
    EXPECT_EQ(info.uptime_s, 5u);
    EXPECT_EQ(info.health, 1);
    EXPECT_TRUE(info.online);
    node.service(1000 + 3000000);  // exactly 3 s: still there
    ASSERT_TRUE(node.find_node(20, info));
    EXPECT_TRUE(info.online);
    node.service(1000 + 3000001);
    ASSERT_TRUE(node.find_node(20, info));
    EXPECT_FALSE(info.online);
    EXPECT_EQ(node.online_node_count(), 0u);
    bus.inbox.push_back(heartbeat_frame(20, 9, 1, 4000000));
    node.service(4000000);
    ASSERT_TRUE(node.find_node(20, info));
    EXPECT_TRUE(info.online);
    EXPECT_EQ(node.node_count(), 1u);
}

TEST(CyphalNode, DispatchesSubscribedTransfersAndCountsTheRest) {
    FakeCanBus bus;
    Node node(bus, NodeConfig{});
    Recorder rec;
    ASSERT_TRUE(node.subscribe(1100, 11, "range", &Recorder::handler, &rec));
    EXPECT_FALSE(node.subscribe(1100, 11, "again", &Recorder::handler, &rec));
    EXPECT_FALSE(node.subscribe(1101, Node::kMaxPayload + 1, "too big", &Recorder::handler, &rec));
    uint8_t p[11] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
    hal::CanFrame f[2];
    split_transfer(encode_message_id(Priority::Nominal, 1100, 20), 0, p, 11, 10, f, 2);
    bus.inbox.push_back(f[0]);
    bus.inbox.push_back(f[1]);
    split_transfer(encode_message_id(Priority::Nominal, 1300, 20), 0, p, 3, 10, f, 2);
    bus.inbox.push_back(f[0]);
    hal::CanFrame std_frame{};
    std_frame.flags = 0;
    std_frame.len = 2;
    bus.inbox.push_back(std_frame);
    hal::CanFrame svc{};
    svc.id = encode_service_id(Priority::Nominal, true, 430, 1, 20);
    svc.len = 1;
    svc.data[0] = 0xE0;
    bus.inbox.push_back(svc);
    node.service(100);
    ASSERT_EQ(rec.payloads.size(), 1u);
    EXPECT_EQ(rec.payloads[0], std::vector<uint8_t>(p, p + 11));
    EXPECT_EQ(rec.sources[0], 20);
    EXPECT_EQ(node.errors()[Error::NoSubscriber], 1u);
    EXPECT_EQ(node.errors()[Error::NotExtended], 1u);
    EXPECT_EQ(node.errors()[Error::ServiceIgnored], 1u);
    // The console sees the error counters by name.
    bool found = false;
    for (size_t i = 0; i < node.error_counter_count(); ++i) {
        hal::CanErrorCounter c;
        ASSERT_TRUE(node.error_counter(i, c));
        if (std::strcmp(c.name, "no_subscriber") == 0) {
            found = true;
            EXPECT_EQ(c.count, 1u);
        }
    }
    EXPECT_TRUE(found);
}

TEST(CyphalNode, SeparateSessionsPerSourceInterleaved) {
    FakeCanBus bus;
    Node node(bus, NodeConfig{});
    Recorder rec;
    node.subscribe(1100, 64, "range", &Recorder::handler, &rec);
    uint8_t a[20], b[20];
    for (int i = 0; i < 20; ++i) {
        a[i] = static_cast<uint8_t>(i);
        b[i] = static_cast<uint8_t>(100 + i);
    }
    hal::CanFrame fa[4], fb[4];
    ASSERT_EQ(split_transfer(encode_message_id(Priority::Nominal, 1100, 20), 0, a, 20, 0, fa, 4), 4u);
    ASSERT_EQ(split_transfer(encode_message_id(Priority::Nominal, 1100, 21), 0, b, 20, 0, fb, 4), 4u);
    for (int i = 0; i < 4; ++i) {
        bus.inbox.push_back(fa[i]);
        bus.inbox.push_back(fb[i]);
    }
    node.service(10);
    ASSERT_EQ(rec.payloads.size(), 2u);
    EXPECT_EQ(rec.payloads[0], std::vector<uint8_t>(a, a + 20));
    EXPECT_EQ(rec.payloads[1], std::vector<uint8_t>(b, b + 20));
    EXPECT_EQ(node.errors().abandoned_transfers(), 0u);
}

TEST(CyphalNode, SessionSlotsAreFiniteAndCounted) {
    FakeCanBus bus;
    Node node(bus, NodeConfig{});
    Recorder rec;
    node.subscribe(1100, 64, "range", &Recorder::handler, &rec);
    uint8_t p[3] = {1, 2, 3};
    for (uint8_t src = 30; src < 30 + Node::kSessionsPerSubscription + 2; ++src) {
        hal::CanFrame f[1];
        split_transfer(encode_message_id(Priority::Nominal, 1100, src), 0, p, 3, 0, f, 1);
        bus.inbox.push_back(f[0]);
    }
    node.service(0);
    EXPECT_EQ(rec.payloads.size(), Node::kSessionsPerSubscription);
    EXPECT_EQ(node.errors()[Error::NoSessionSlot], 2u);
}

TEST(CyphalNode, PublishIsAllOrNothingAndHeldWhileBusRefuses) {
    FakeCanBus bus;
    NodeConfig cfg;
    cfg.node_id = 5;
    cfg.tx_deadline_us = 1000000;
    Node node(bus, cfg);
    const int pub = node.advertise(1200, "cmd");
    ASSERT_GE(pub, 0);
    uint8_t p[8] = {};
    bus.refuse_sends = true;
    node.service(0);  // heartbeat queued, not sent
    size_t accepted = 0;
    while (node.publish(pub, p, 8, 0)) ++accepted;
    // 48-frame queue, 1 taken by the heartbeat, 2 frames per 8-byte transfer.
    EXPECT_EQ(accepted, (Node::kTxQueueFrames - 1) / 2);
    EXPECT_EQ(node.errors()[Error::TxQueueFull], 1u);
    bus.refuse_sends = false;
    node.service(100);
    EXPECT_EQ(bus.sent.size(), 1 + 2 * accepted);
    uint8_t big[Node::kMaxPayload + 1] = {};
    EXPECT_FALSE(node.publish(pub, big, sizeof big, 200));
    EXPECT_EQ(node.errors()[Error::TxTooLarge], 1u);
}

TEST(CyphalNode, QueuedFramesExpireAfterDeadline) {
    FakeCanBus bus;
    NodeConfig cfg;
    cfg.tx_deadline_us = 1000;
    Node node(bus, cfg);
    bus.refuse_sends = true;
    node.service(0);
    bus.refuse_sends = false;
    node.service(5000);  // the first heartbeat is stale now; the t=5 ms one is not due yet
    EXPECT_EQ(node.errors()[Error::TxExpired], 1u);
    EXPECT_TRUE(bus.sent.empty());
}

TEST(CyphalNode, PortRatesAndNetworkStatus) {
    FakeCanBus bus;
    NodeConfig cfg;
    cfg.node_id = 3;
    Node node(bus, cfg);
    Recorder rec;
    node.subscribe(1100, 11, "uavcan.si.sample.length.Scalar.1.0", &Recorder::handler, &rec);
    uint8_t p[3] = {};
    uint8_t tid = 0;
    for (uint64_t t = 0; t <= 2000000; t += 50000) {  // 20 Hz for 2 s
        hal::CanFrame f[1];
        split_transfer(encode_message_id(Priority::Nominal, 1100, 20), tid++, p, 3, t, f, 1);
        bus.inbox.push_back(f[0]);
        node.service(t);
    }
    EXPECT_EQ(node.local_node_id(), 3);
    ASSERT_EQ(node.port_count(), 3u);  // heartbeat in, range in, heartbeat out
    hal::CanPortInfo info;
    ASSERT_TRUE(node.port(1, info));
    EXPECT_EQ(info.port_id, 1100);
    EXPECT_FALSE(info.is_output);
    EXPECT_EQ(info.transfers, 41u);
    EXPECT_NEAR(info.rate_hz, 20.f, 0.01f);
    ASSERT_TRUE(node.port(2, info));
    EXPECT_TRUE(info.is_output);
    EXPECT_EQ(info.port_id, 7509);
    EXPECT_NEAR(info.rate_hz, 1.f, 0.01f);
    EXPECT_FALSE(node.port(3, info));
}

TEST(CyphalNode, FramesFromAnotherNodeWithOurIdAreCountedAndDropped) {
    FakeCanBus bus;
    NodeConfig cfg;
    cfg.node_id = 20;
    Node node(bus, cfg);
    bus.inbox.push_back(heartbeat_frame(20, 1, 0, 0));
    node.service(0);
    EXPECT_EQ(node.errors()[Error::NodeIdConflict], 1u);
    EXPECT_EQ(node.node_count(), 0u);
}

TEST(CyphalNode, TransmitQueueSendsMostUrgentFirstKeepingTransferOrder) {
    FakeCanBus bus;
    NodeConfig cfg;
    cfg.node_id = 7;
    cfg.heartbeat_period_us = 100000000;
    Node node(bus, cfg);
    const int slow = node.advertise(1000, "slow", Priority::Slow);
    const int fast = node.advertise(2000, "fast", Priority::Fast);
    bus.refuse_sends = true;
    node.service(0);  // heartbeat (nominal) queued
    uint8_t p[20];
    for (int i = 0; i < 20; ++i) p[i] = static_cast<uint8_t>(i);
    ASSERT_TRUE(node.publish(slow, p, 20, 0));  // 4 frames
    ASSERT_TRUE(node.publish(fast, p, 20, 0));  // 4 frames, queued later
    bus.refuse_sends = false;
    node.service(10);
    ASSERT_EQ(bus.sent.size(), 9u);
    // Fast (priority 2) frames, then the nominal heartbeat, then slow (6); each in order.
    for (size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(bus.sent[i].id, encode_message_id(Priority::Fast, 2000, 7)) << i;
        EXPECT_EQ(decode_tail(bus.sent[i].data[bus.sent[i].len - 1]).start, i == 0);
        EXPECT_EQ(decode_tail(bus.sent[i].data[bus.sent[i].len - 1]).end, i == 3);
    }
    EXPECT_EQ(bus.sent[4].id, encode_message_id(Priority::Nominal, 7509, 7));
    for (size_t i = 5; i < 9; ++i) {
        EXPECT_EQ(bus.sent[i].id, encode_message_id(Priority::Slow, 1000, 7)) << i;
        EXPECT_EQ(decode_tail(bus.sent[i].data[bus.sent[i].len - 1]).start, i == 5);
    }
    EXPECT_EQ(bus.sent[5].data[0], 0);
    EXPECT_EQ(bus.sent[6].data[0], 7);
}

TEST(CyphalNode, FrameTimesOnAnotherClockAreReplacedByServiceTime) {
    FakeCanBus bus;
    Node node(bus, NodeConfig{});
    // A SocketCAN-style epoch timestamp, far ahead of mission time, then an unstamped frame.
    bus.inbox.push_back(heartbeat_frame(20, 1, 0, 1767225600000000ull));
    bus.inbox.push_back(heartbeat_frame(21, 1, 0, 0));
    node.service(5000000);
    hal::CanNodeInfo info;
    ASSERT_TRUE(node.find_node(20, info));
    EXPECT_EQ(info.last_seen_us, 5000000u);
    ASSERT_TRUE(node.find_node(21, info));
    EXPECT_EQ(info.last_seen_us, 5000000u);
    node.service(8000001);  // 3 s of silence on the service clock: both lost
    EXPECT_EQ(node.online_node_count(), 0u);
}

// The transfer-ID wraps modulo 32 (Cyphal/CAN): 70 transfers on one subject carry 0..31, 0..31,
// 0..5, and a receiving node takes every one of them, the 0 after 31 included (it is not the
// last ID seen, so not a duplicate), all within the transfer-ID timeout.
TEST(CyphalNode, TransferIdWrapsModulo32AndEveryTransferIsReceived) {
    FakeCanBus tx_bus, rx_bus;
    NodeConfig tx_cfg;
    tx_cfg.node_id = 20;
    Node tx(tx_bus, tx_cfg);
    Node rx(rx_bus, NodeConfig{});
    Recorder rec;
    ASSERT_TRUE(rx.subscribe(1100, 11, "range", &Recorder::handler, &rec));
    const int pub = tx.advertise(1100, "range");
    ASSERT_GE(pub, 0);
    std::vector<uint8_t> tids;
    for (int k = 0; k < 70; ++k) {
        const uint64_t t = 1000 + static_cast<uint64_t>(k) * 1000;  // 1 ms apart: 70 ms in all
        uint8_t p[11] = {static_cast<uint8_t>(k)};
        ASSERT_TRUE(tx.publish(pub, p, sizeof p, t));
        for (const hal::CanFrame& f : tx_bus.sent) {
            if (f.id != 0x107D5514u) {  // not a heartbeat of the sender
                rx_bus.inbox.push_back(f);
                tids.push_back(f.data[f.len - 1] & 0x1F);
            }
        }
        tx_bus.sent.clear();
        rx.service(t);
    }
    ASSERT_EQ(tids.size(), 140u);  // 11 bytes + CRC: two frames a transfer
    for (size_t i = 0; i < tids.size(); ++i) EXPECT_EQ(tids[i], (i / 2) % 32) << "frame " << i;
    ASSERT_EQ(rec.payloads.size(), 70u);
    for (int k = 0; k < 70; ++k) EXPECT_EQ(rec.payloads[k][0], k);
    EXPECT_EQ(rx.errors()[Error::Duplicate], 0u);
}
