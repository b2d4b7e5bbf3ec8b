#include <gtest/gtest.h>

#include <map>
#include <random>
#include <vector>

#include "drivers/cyphal/node.hpp"
#include "sim_host/can/virtual_bus.hpp"

// Random payloads of every length 0..limit through a faulty virtual bus: each transfer arrives
// intact or not at all, and the counters of the bus and of the receiving node explain every loss.

namespace {
constexpr uint16_t kSubject = 1234;
constexpr size_t kLimit = cyphal::Node::kMaxPayload;

struct Received {
    std::vector<std::vector<uint8_t>> payloads;
    static void handler(void* ctx, const cyphal::Transfer& t) {
        static_cast<Received*>(ctx)->payloads.emplace_back(t.payload, t.payload + t.size);
    }
};

// Records which transfers (by the sender's frame sequence) lost their first frame on the wire.
struct StartFrameWatcher : simcan::FrameObserver {
    int sender_index = 0;
    uint32_t starts_lost = 0;
    uint32_t corrupted_delivered = 0;
    void on_frame(const hal::CanFrame& f, int sender, simcan::FrameFate fate) override {
        if (sender == sender_index && fate == simcan::FrameFate::CorruptedDelivered) ++corrupted_delivered;
        if (sender != sender_index || f.len == 0 || ((f.id >> 8) & 0x1FFF) != kSubject) return;
        const bool start = (f.data[f.len - 1] & 0x80) != 0;
        if (start && (fate == simcan::FrameFate::Dropped || fate == simcan::FrameFate::FlushedBusOff)) ++starts_lost;
    }
};

struct Outcome {
    uint32_t sent = 0;
    uint32_t delivered = 0;
    uint32_t abandoned = 0;
    uint32_t starts_lost = 0;
    uint32_t corrupted_frames = 0;
    uint32_t corrupted_accepted = 0;        // accepted payloads that were never sent
    uint32_t corrupted_accepted_multi = 0;  // ... of them longer than a single frame holds
};

Outcome run(uint64_t seed, const simcan::FaultConfig& faults, bool with_bus_off_and_babble, size_t min_len) {
    std::mt19937_64 g(seed);
    simcan::VirtualBus bus([&g] { return std::uniform_real_distribution<double>(0.0, 1.0)(g); });
    bus.set_faults(faults);
    auto& ep_tx = bus.add_endpoint("tx");
    auto& ep_rx = bus.add_endpoint("rx");
    StartFrameWatcher watcher;
    watcher.sender_index = static_cast<int>(ep_tx.index());
    bus.add_observer(watcher);

    cyphal::NodeConfig ctx;
    ctx.node_id = 10;
    ctx.tx_deadline_us = 10000000;  // never expire: losses come from the wire only
    cyphal::Node tx(ep_tx, ctx);
    cyphal::NodeConfig crx;
    crx.node_id = 11;
    cyphal::Node rx(ep_rx, crx);
    Received received;
    EXPECT_TRUE(rx.subscribe(kSubject, kLimit, "test", &Received::handler, &received));
    const int pub = tx.advertise(kSubject, "test");

    std::mt19937_64 payload_rng(seed ^ 0x5555);
    std::vector<std::vector<uint8_t>> sent;
    Outcome out;
    uint64_t t = 0;
    for (int round = 0; round < 8; ++round) {
        for (size_t len = min_len; len <= kLimit; ++len) {
            std::vector<uint8_t> p(len);
            for (auto& b : p) b = static_cast<uint8_t>(payload_rng());
            if (tx.publish(pub, p.data(), p.size(), t)) sent.push_back(p);
            t += 1000;
            if (with_bus_off_and_babble && round == 3 && len == 20) bus.force_bus_off(ep_tx);
            simcan::FaultConfig f = faults;
            f.babbling = with_bus_off_and_babble && round == 5 && len >= 30 && len < 33;
            bus.set_faults(f);
            bus.advance_to(t);
            tx.service(t);
            rx.service(t);
        }
    }
    for (int i = 0; i < 200; ++i) {  // let the queues drain
        t += 1000;
        bus.advance_to(t);
        tx.service(t);
        rx.service(t);
    }
    // Every delivered payload is one of the sent ones, in order, byte for byte.
    size_t cursor = 0;
    for (const auto& got : received.payloads) {
        const size_t before = cursor;
        while (cursor < sent.size() && sent[cursor] != got) ++cursor;
        if (cursor == sent.size()) {
            ++out.corrupted_accepted;
            if (got.size() > 7) ++out.corrupted_accepted_multi;
            cursor = before;
        } else {
            ++cursor;
        }
    }
    out.sent = static_cast<uint32_t>(sent.size());
    out.delivered = static_cast<uint32_t>(received.payloads.size());
    out.abandoned = rx.errors().abandoned_transfers();
    out.starts_lost = watcher.starts_lost;
    out.corrupted_frames = watcher.corrupted_delivered;
    EXPECT_EQ(rx.errors()[cyphal::Error::Duplicate], 0u);
    EXPECT_EQ(ep_rx.counters().rx_overruns, 0u);
    return out;
}
}  // namespace

TEST(CyphalFaultRoundTrip, DropsCorruptionBusOffBabbleAllAccounted) {
    simcan::FaultConfig f;
    f.drop_rate = 0.02;
    f.corrupt_rate = 0.05;
    const Outcome o = run(42, f, true, 0);
    EXPECT_EQ(o.corrupted_accepted, 0u);
    EXPECT_GT(o.sent, 400u);         // of 520: bus-off and babbling fill the node's queue for a while
    EXPECT_LT(o.delivered, o.sent);  // the faults did cost something
    EXPECT_GT(o.delivered, o.sent / 2);
    // Each lost transfer was either seen in part and abandoned (counted once by the node), or its
    // first frame never reached the receiver (counted by the bus).
    EXPECT_EQ(o.sent - o.delivered, o.abandoned + o.starts_lost)
        << "sent " << o.sent << " delivered " << o.delivered << " abandoned " << o.abandoned << " starts lost "
        << o.starts_lost;
}

TEST(CyphalFaultRoundTrip, NoFaultsDeliversEverything) {
    const Outcome o = run(1, simcan::FaultConfig{}, false, 0);
    EXPECT_EQ(o.delivered, o.sent);
    EXPECT_EQ(o.abandoned, 0u);
}

TEST(CyphalFaultRoundTrip, UndetectedBitFlipsNeverYieldCorruptMultiFrameTransfers) {
    simcan::FaultConfig f;
    f.undetected_corrupt_rate = 0.05;
    // Multi-frame payloads only (8..64 bytes): the transfer CRC must catch every flipped bit.
    const Outcome o = run(99, f, false, 8);
    EXPECT_EQ(o.corrupted_accepted_multi, 0u);
    // A protocol limit, not a bug: a flip that sets the end bit of a first frame, or the start bit
    // of a last frame with toggle 1, forges a valid single-frame transfer (at most 7 bytes), which
    // has no transfer CRC: Cyphal relies on the CAN CRC for single frames, and a real bus would
    // have caught the flip. Such forgeries are counted apart here.
    EXPECT_LT(o.delivered, o.sent);
    const uint32_t intact = o.delivered - o.corrupted_accepted;
    // Each flipped frame costs at most one transfer: either the node abandons it (counted), or the
    // flip hid the start bit so the transfer was never begun (bounded by the corrupted frames).
    EXPECT_LE(o.sent - intact, o.abandoned + o.starts_lost + o.corrupted_frames);
}

namespace {
struct BySource {
    std::map<uint8_t, std::vector<std::vector<uint8_t>>> payloads;
    static void handler(void* ctx, const cyphal::Transfer& t) {
        static_cast<BySource*>(ctx)->payloads[t.source_node_id].emplace_back(t.payload, t.payload + t.size);
    }
};
struct StartWatcherAll : simcan::FrameObserver {
    uint32_t starts_lost = 0;
    void on_frame(const hal::CanFrame& f, int, simcan::FrameFate fate) override {
        if (f.len == 0 || ((f.id >> 8) & 0x1FFF) != kSubject) return;
        if ((f.data[f.len - 1] & 0x80) != 0 &&
            (fate == simcan::FrameFate::Dropped || fate == simcan::FrameFate::FlushedBusOff))
            ++starts_lost;
    }
};
}  // namespace

TEST(CyphalFaultRoundTrip, TwoSourcesInterleavedOnOneSubjectWithFaults) {
    std::mt19937_64 g(77);
    simcan::VirtualBus bus([&g] { return std::uniform_real_distribution<double>(0.0, 1.0)(g); });
    simcan::FaultConfig f;
    f.drop_rate = 0.03;
    f.corrupt_rate = 0.03;
    bus.set_faults(f);
    StartWatcherAll watcher;
    bus.add_observer(watcher);
    auto& ep_a = bus.add_endpoint("a");
    auto& ep_b = bus.add_endpoint("b");
    auto& ep_rx = bus.add_endpoint("rx");
    cyphal::NodeConfig ca, cb, cr;
    ca.node_id = 10;
    cb.node_id = 12;
    cr.node_id = 11;
    ca.tx_deadline_us = cb.tx_deadline_us = 10000000;
    cyphal::Node a(ep_a, ca), b(ep_b, cb), rx(ep_rx, cr);
    BySource received;
    ASSERT_TRUE(rx.subscribe(kSubject, kLimit, "test", &BySource::handler, &received));
    const int pa = a.advertise(kSubject, "test");
    const int pb = b.advertise(kSubject, "test");
    std::mt19937_64 prng(3);
    std::map<uint8_t, std::vector<std::vector<uint8_t>>> sent;
    uint64_t t = 0;
    for (int round = 0; round < 4; ++round) {
        for (size_t len = 0; len <= kLimit; ++len) {
            std::vector<uint8_t> pa_bytes(len), pb_bytes(kLimit - len);
            for (auto& x : pa_bytes) x = static_cast<uint8_t>(prng());
            for (auto& x : pb_bytes) x = static_cast<uint8_t>(prng());
            if (a.publish(pa, pa_bytes.data(), pa_bytes.size(), t)) sent[10].push_back(pa_bytes);
            if (b.publish(pb, pb_bytes.data(), pb_bytes.size(), t)) sent[12].push_back(pb_bytes);
            t += 2000;
            bus.advance_to(t);
            a.service(t);
            b.service(t);
            rx.service(t);
        }
    }
    for (int i = 0; i < 100; ++i) {
        t += 2000;
        bus.advance_to(t);
        a.service(t);
        b.service(t);
        rx.service(t);
    }
    uint32_t total_sent = 0, total_delivered = 0;
    for (auto& kv : sent) {
        const auto& got = received.payloads[kv.first];
        size_t cursor = 0;
        for (const auto& p : got) {
            while (cursor < kv.second.size() && kv.second[cursor] != p) ++cursor;
            ASSERT_LT(cursor, kv.second.size()) << "source " << int(kv.first) << " delivered a payload it never sent";
            ++cursor;
        }
        total_sent += static_cast<uint32_t>(kv.second.size());
        total_delivered += static_cast<uint32_t>(got.size());
    }
    EXPECT_EQ(received.payloads.size(), 2u);
    EXPECT_LT(total_delivered, total_sent);
    EXPECT_EQ(total_sent - total_delivered, rx.errors().abandoned_transfers() + watcher.starts_lost);
    EXPECT_EQ(rx.errors()[cyphal::Error::NoSessionSlot], 0u);
}
