// The Cyphal node at its limits and on its error paths: port tables that are full or asked for
// invalid ports, anonymous transfers, transfers abandoned by timeout counted on their port, a
// quiet source's reassembly slot taken over, a full node table, the heartbeat's health, mode and
// vendor code, a late service() that keeps the heartbeat grid, and queries past the tables.
#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "drivers/cyphal/heartbeat.hpp"
#include "drivers/cyphal/io_service_group.hpp"
#include "drivers/cyphal/node.hpp"
#include "fake_can_bus.hpp"

using namespace cyphal;

namespace {

constexpr uint32_t kAnonymous = 1u << 24;

struct TransferRecorder {
    std::vector<Transfer> transfers;
    std::vector<std::vector<uint8_t>> payloads;
    static void handler(void* ctx, const Transfer& t) {
        auto* self = static_cast<TransferRecorder*>(ctx);
        self->transfers.push_back(t);
        self->payloads.emplace_back(t.payload, t.payload + t.size);
    }
};

hal::CanFrame single_frame(uint32_t can_id, uint8_t transfer_id, const std::vector<uint8_t>& payload,
                           uint64_t t_us) {
    hal::CanFrame f[1];
    EXPECT_EQ(split_transfer(can_id, transfer_id, payload.data(), payload.size(), t_us, f, 1), 1u);
    return f[0];
}

hal::CanFrame heartbeat_from(uint8_t node_id, uint64_t t_us) {
    Heartbeat hb;
    uint8_t p[Heartbeat::kSize];
    serialize(hb, p, sizeof p);
    return single_frame(encode_message_id(Priority::Nominal, Heartbeat::kFixedSubjectId, node_id), 0,
                        std::vector<uint8_t>(p, p + sizeof p), t_us);
}

uint32_t error_count(const Node& node, const char* name) {
    for (size_t i = 0; i < node.error_counter_count(); ++i) {
        hal::CanErrorCounter c;
        if (node.error_counter(i, c) && std::strcmp(c.name, name) == 0) return c.count;
    }
    ADD_FAILURE() << "no counter " << name;
    return 0;
}

void nothing(void*, const Transfer&) {}

}  // namespace

// The node's own heartbeat takes one row of each table.
TEST(CyphalNodeLimits, SubscriptionTableRefusesInvalidPortsAndOverflow) {
    FakeCanBus bus;
    Node node(bus, NodeConfig{});
    EXPECT_FALSE(node.subscribe(kMaxSubjectId + 1, 8, "too high", &nothing, nullptr));
    EXPECT_FALSE(node.subscribe(100, 8, "no handler", nullptr, nullptr));
    EXPECT_FALSE(node.subscribe(Heartbeat::kFixedSubjectId, 8, "taken", &nothing, nullptr));
    EXPECT_TRUE(node.subscribe(kMaxSubjectId, 8, nullptr, &nothing, nullptr));  // highest ID; no name
    for (uint16_t id = 1; id < Node::kMaxSubscriptions - 1; ++id) {
        EXPECT_TRUE(node.subscribe(id, 8, "port", &nothing, nullptr)) << id;
    }
    EXPECT_FALSE(node.subscribe(500, 8, "one too many", &nothing, nullptr));
    hal::CanPortInfo info;
    ASSERT_TRUE(node.port(1, info));
    EXPECT_EQ(info.port_id, kMaxSubjectId);
    EXPECT_STREQ(info.name, "");
    EXPECT_EQ(node.port_count(), Node::kMaxSubscriptions + 1);  // and the heartbeat publication
}

TEST(CyphalNodeLimits, PublicationTableRefusesInvalidSubjectsAndOverflow) {
    FakeCanBus bus;
    Node node(bus, NodeConfig{});
    EXPECT_EQ(node.advertise(kMaxSubjectId + 1, "too high"), -1);
    for (size_t k = 1; k < Node::kMaxPublications; ++k) {
        EXPECT_EQ(node.advertise(static_cast<uint16_t>(k), k == 1 ? nullptr : "out"), static_cast<int>(k));
    }
    EXPECT_EQ(node.advertise(200, "one too many"), -1);
    const uint8_t p[1] = {0};
    EXPECT_FALSE(node.publish(-1, p, 1, 0));
    EXPECT_FALSE(node.publish(static_cast<int>(Node::kMaxPublications), p, 1, 0));
    EXPECT_TRUE(bus.sent.empty());
    hal::CanPortInfo info;
    ASSERT_TRUE(node.port(node.port_count() - Node::kMaxPublications + 1, info));  // the unnamed one
    EXPECT_TRUE(info.is_output);
    EXPECT_EQ(info.port_id, 1);
    EXPECT_STREQ(info.name, "");
}

// Anonymous messages have no session: each single frame is a transfer from kAnonymousSource,
// one larger than the port's extent is counted on the port and dropped.
TEST(CyphalNodeLimits, AnonymousTransfersAreDeliveredOrCountedOversize) {
    FakeCanBus bus;
    Node node(bus, NodeConfig{});
    TransferRecorder rec;
    ASSERT_TRUE(node.subscribe(1100, 4, "range", &TransferRecorder::handler, &rec));
    const uint32_t id = encode_message_id(Priority::High, 1100, 99) | kAnonymous;
    bus.inbox.push_back(single_frame(id, 7, {1, 2, 3}, 500));
    bus.inbox.push_back(single_frame(id, 8, {1, 2, 3, 4, 5}, 600));
    node.service(1000);
    ASSERT_EQ(rec.transfers.size(), 1u);
    EXPECT_EQ(rec.transfers[0].source_node_id, kAnonymousSource);
    EXPECT_EQ(rec.transfers[0].transfer_id, 7);
    EXPECT_EQ(rec.transfers[0].priority, Priority::High);
    EXPECT_EQ(rec.transfers[0].timestamp_us, 500u);
    EXPECT_EQ(rec.payloads[0], (std::vector<uint8_t>{1, 2, 3}));
    EXPECT_EQ(node.errors()[Error::Oversize], 1u);
    hal::CanPortInfo info;
    ASSERT_TRUE(node.port(1, info));
    EXPECT_EQ(info.transfers, 1u);
    EXPECT_EQ(info.errors, 1u);
    EXPECT_EQ(node.transfers_received(), 1u);
}

TEST(CyphalNodeLimits, AnonymousHeartbeatDoesNotEnterTheNodeTable) {
    FakeCanBus bus;
    Node node(bus, NodeConfig{});
    hal::CanFrame f = heartbeat_from(50, 100);
    f.id |= kAnonymous;
    bus.inbox.push_back(f);
    node.service(200);
    EXPECT_EQ(node.node_count(), 0u);
    EXPECT_EQ(node.transfers_received(), 1u);  // received, just not a node
}

// A transfer whose last frame never comes is abandoned by service() once the transfer-ID
// timeout has passed, and the port shows the error.
TEST(CyphalNodeLimits, UnfinishedTransferTimesOutOnItsPort) {
    FakeCanBus bus;
    NodeConfig cfg;
    cfg.transfer_id_timeout_us = 100000;
    Node node(bus, cfg);
    TransferRecorder rec;
    ASSERT_TRUE(node.subscribe(1100, 20, "range", &TransferRecorder::handler, &rec));
    uint8_t p[20] = {};
    hal::CanFrame f[4];
    ASSERT_EQ(split_transfer(encode_message_id(Priority::Nominal, 1100, 20), 0, p, 20, 1000, f, 4), 4u);
    bus.inbox.push_back(f[0]);
    bus.inbox.push_back(f[1]);
    node.service(1000);
    node.service(101000);  // exactly the timeout: still waiting
    EXPECT_EQ(node.errors()[Error::Timeout], 0u);
    node.service(101001);
    EXPECT_EQ(node.errors()[Error::Timeout], 1u);
    EXPECT_EQ(error_count(node, "timeout"), 1u);
    hal::CanPortInfo info;
    ASSERT_TRUE(node.port(1, info));
    EXPECT_EQ(info.errors, 1u);
    EXPECT_EQ(info.transfers, 0u);
    // The rest of the transfer arriving now starts nothing: its first frame is gone.
    bus.inbox.push_back(f[2]);
    bus.inbox.push_back(f[3]);
    node.service(101002);
    EXPECT_TRUE(rec.transfers.empty());
    EXPECT_EQ(node.errors()[Error::MissedStart], 2u);
}

// With every slot held by a source, a new source gets a slot once one of them has been quiet
// for longer than the transfer-ID timeout: the quietest one.
TEST(CyphalNodeLimits, QuietSourceGivesItsSlotToANewOne) {
    FakeCanBus bus;
    NodeConfig cfg;
    cfg.transfer_id_timeout_us = 1000000;
    Node node(bus, cfg);
    TransferRecorder rec;
    ASSERT_TRUE(node.subscribe(1100, 8, "range", &TransferRecorder::handler, &rec));
    const auto from = [](uint8_t src, uint8_t tid, uint64_t t) {
        return single_frame(encode_message_id(Priority::Nominal, 1100, src), tid, {src}, t);
    };
    for (uint8_t k = 0; k < Node::kSessionsPerSubscription; ++k) {
        bus.inbox.push_back(from(static_cast<uint8_t>(30 + k), 0, 1000 + k));
    }
    node.service(2000);
    ASSERT_EQ(rec.transfers.size(), Node::kSessionsPerSubscription);
    // Sources 31..33 stay active; 30 falls silent.
    for (uint8_t k = 1; k < Node::kSessionsPerSubscription; ++k) {
        bus.inbox.push_back(from(static_cast<uint8_t>(30 + k), 1, 900000));
    }
    node.service(900000);
    bus.inbox.push_back(from(40, 0, 1002000));
    node.service(1002000);  // 30 quiet for just over 1 s, 31..33 for 0.1 s
    ASSERT_EQ(rec.transfers.size(), 2 * Node::kSessionsPerSubscription);
    EXPECT_EQ(rec.transfers.back().source_node_id, 40);
    EXPECT_EQ(node.errors()[Error::NoSessionSlot], 0u);
    // Now 30 has no slot any more, and nobody else has been quiet long enough.
    bus.inbox.push_back(from(30, 1, 1003000));
    node.service(1003000);
    EXPECT_EQ(node.errors()[Error::NoSessionSlot], 1u);
    hal::CanPortInfo info;
    ASSERT_TRUE(node.port(1, info));
    EXPECT_EQ(info.errors, 1u);
}

// 17 nodes one after the other (each heartbeat 2 ms after the last, past a 1 ms transfer-ID
// timeout, so the four reassembly slots are reused): 16 rows, the 17th counted.
TEST(CyphalNodeLimits, NodeTableHoldsSixteenNodesAndCountsTheRest) {
    FakeCanBus bus;
    NodeConfig cfg;
    cfg.transfer_id_timeout_us = 1000;
    Node node(bus, cfg);
    uint64_t t = 0;
    for (uint8_t id = 2; id < 2 + Node::kMaxNodes + 1; ++id) {
        t += 2000;
        bus.inbox.push_back(heartbeat_from(id, t));
        node.service(t);
    }
    EXPECT_EQ(node.errors()[Error::NoSessionSlot], 0u);
    EXPECT_EQ(node.node_count(), Node::kMaxNodes);
    EXPECT_EQ(node.online_node_count(), Node::kMaxNodes);
    EXPECT_EQ(node.errors()[Error::NodeTableFull], 1u);
    hal::CanNodeInfo info;
    EXPECT_TRUE(node.find_node(static_cast<uint8_t>(1 + Node::kMaxNodes), info));
    EXPECT_FALSE(node.find_node(static_cast<uint8_t>(2 + Node::kMaxNodes), info));
    EXPECT_FALSE(node.node(Node::kMaxNodes, info));
    // A known node's next heartbeat updates its row and takes no new one.
    t += 2000;
    bus.inbox.push_back(heartbeat_from(2, t));
    node.service(t);
    EXPECT_EQ(node.errors()[Error::NodeTableFull], 1u);
    EXPECT_EQ(node.node_count(), Node::kMaxNodes);
    ASSERT_TRUE(node.find_node(2, info));
    EXPECT_EQ(info.last_seen_us, t);
}

// Hand-derived heartbeat: uptime 3 s (uint32 LE), health WARNING = 3, mode MAINTENANCE = 2,
// vendor code 0x5A, then the tail byte (single frame, toggle 1, transfer-ID 3).
TEST(CyphalNodeLimits, HeartbeatCarriesHealthModeAndVendorStatus) {
    FakeCanBus bus;
    NodeConfig cfg;
    cfg.node_id = 9;
    Node node(bus, cfg);
    node.set_health(Health::Warning);
    node.set_mode(Mode::Maintenance);
    node.set_vendor_status(0x5A);
    for (uint64_t t = 0; t <= 3000000; t += 500000) node.service(t);
    ASSERT_EQ(bus.sent.size(), 4u);
    const hal::CanFrame& f = bus.sent[3];
    EXPECT_EQ(f.id, encode_message_id(Priority::Nominal, 7509, 9));
    ASSERT_EQ(f.len, 8);
    const uint8_t expected[8] = {3, 0, 0, 0, 3, 2, 0x5A, 0xE3};
    EXPECT_EQ(std::vector<uint8_t>(f.data, f.data + 8), std::vector<uint8_t>(expected, expected + 8));
    hal::CanPortInfo out;
    ASSERT_TRUE(node.port(node.port_count() - 1, out));
    EXPECT_EQ(out.transfers, 4u);
    EXPECT_EQ(node.transfers_sent(), 4u);
    EXPECT_EQ(node.node_id(), 9);
}

// service() 3.5 s late sends one heartbeat, not the three it missed, and the next one a period
// after the late one.
TEST(CyphalNodeLimits, LateServiceSendsOneHeartbeatAndRestartsTheGrid) {
    FakeCanBus bus;
    Node node(bus, NodeConfig{});
    node.service(0);
    ASSERT_EQ(bus.sent.size(), 1u);
    node.service(3500000);
    EXPECT_EQ(bus.sent.size(), 2u);
    node.service(4400000);
    EXPECT_EQ(bus.sent.size(), 2u);
    node.service(4500000);
    EXPECT_EQ(bus.sent.size(), 3u);
}

TEST(CyphalNodeLimits, QueriesPastTheTablesAreRefused) {
    FakeCanBus bus;
    Node node(bus, NodeConfig{});
    hal::CanNodeInfo n;
    hal::CanPortInfo p;
    hal::CanErrorCounter e;
    EXPECT_FALSE(node.node(0, n));
    EXPECT_FALSE(node.find_node(20, n));
    EXPECT_FALSE(node.port(node.port_count(), p));
    EXPECT_FALSE(node.error_counter(kErrorCount, e));
    ASSERT_TRUE(node.error_counter(kErrorCount - 1, e));
    EXPECT_STREQ(e.name, "tx_too_large");
}

// Frames with a reserved identifier bit belong to a later protocol version: counted, dropped.
TEST(CyphalNodeLimits, ReservedBitAndErrorFramesAreCountedByName) {
    FakeCanBus bus;
    Node node(bus, NodeConfig{});
    TransferRecorder rec;
    ASSERT_TRUE(node.subscribe(1100, 8, "range", &TransferRecorder::handler, &rec));
    hal::CanFrame f = single_frame(encode_message_id(Priority::Nominal, 1100, 20), 0, {1}, 10);
    f.id |= 1u << 23;
    bus.inbox.push_back(f);
    hal::CanFrame err{};
    err.flags = hal::CanFrame::kErrorFlag;
    bus.inbox.push_back(err);
    node.service(100);
    EXPECT_TRUE(rec.transfers.empty());
    EXPECT_EQ(error_count(node, "reserved_bit"), 1u);
    EXPECT_EQ(error_count(node, "error_frame"), 1u);
}

// Every error has its own name for the console (and the unknown value none).
TEST(CyphalNames, EveryErrorHealthAndModeHasADistinctName) {
    std::set<std::string> names;
    for (size_t i = 0; i < kErrorCount; ++i) {
        const std::string name = error_name(static_cast<Error>(i));
        EXPECT_NE(name, "?") << i;
        EXPECT_EQ(name.find_first_not_of("abcdefghijklmnopqrstuvwxyz_"), std::string::npos) << name;
        names.insert(name);
    }
    EXPECT_EQ(names.size(), kErrorCount);
    EXPECT_STREQ(error_name(Error::Count), "?");
    EXPECT_STREQ(error_name(Error::BadCrc), "bad_crc");
    EXPECT_STREQ(health_name(Health::Nominal), "NOMINAL");
    EXPECT_STREQ(health_name(Health::Advisory), "ADVISORY");
    EXPECT_STREQ(health_name(Health::Caution), "CAUTION");
    EXPECT_STREQ(health_name(Health::Warning), "WARNING");
    EXPECT_STREQ(health_name(static_cast<Health>(4)), "?");
    EXPECT_STREQ(mode_name(Mode::Operational), "OPERATIONAL");
    EXPECT_STREQ(mode_name(Mode::Initialization), "INITIALIZATION");
    EXPECT_STREQ(mode_name(Mode::Maintenance), "MAINTENANCE");
    EXPECT_STREQ(mode_name(Mode::SoftwareUpdate), "SOFTWARE_UPDATE");
    EXPECT_STREQ(mode_name(static_cast<Mode>(5)), "RESERVED");
}

// Buffers too small for a message or a transfer produce nothing rather than a partial result.
TEST(CyphalBuffers, TooSmallBuffersProduceNothing) {
    Heartbeat hb;
    uint8_t p[Heartbeat::kSize] = {};
    EXPECT_EQ(serialize(hb, p, Heartbeat::kSize - 1), 0u);
    EXPECT_EQ(serialize(hb, p, Heartbeat::kSize), Heartbeat::kSize);
    hal::CanFrame frames[2];
    uint8_t payload[20] = {};
    EXPECT_EQ(split_transfer(0, 0, payload, 20, 0, frames, 2), 0u);  // needs 4 frames
    EXPECT_EQ(split_transfer(0, 0, payload, 7, 0, frames, 1), 1u);
    EXPECT_EQ(split_transfer(0, 0, payload, 8, 0, frames, 1), 0u);  // 8 bytes + CRC: 2 frames
}

// The I/O services run in the order they were added; the group refuses more than it holds.
TEST(CyphalIoServiceGroup, RunsServicesInOrderUpToItsCapacity) {
    struct Probe : hal::IoService {
        std::vector<int>* log = nullptr;
        int id = 0;
        uint64_t last = 0;
        void service(uint64_t now_us) override {
            log->push_back(id);
            last = now_us;
        }
    };
    std::vector<int> log;
    Probe a, b, c;
    a.log = b.log = c.log = &log;
    a.id = 1;
    b.id = 2;
    c.id = 3;
    IoServiceGroup<2> group;
    EXPECT_TRUE(group.add(b));
    EXPECT_TRUE(group.add(a));
    EXPECT_FALSE(group.add(c));
    EXPECT_EQ(group.size(), 2u);
    group.service(1234);
    EXPECT_EQ(log, (std::vector<int>{2, 1}));
    EXPECT_EQ(a.last, 1234u);
    EXPECT_EQ(c.last, 0u);
}
