#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "sim_host/can/frame_timing.hpp"
#include "sim_host/can/virtual_bus.hpp"

using simcan::FaultConfig;
using simcan::VirtualBus;

namespace {
std::function<double()> uniform_from(std::mt19937_64& g) {
    return [&g] { return std::uniform_real_distribution<double>(0.0, 1.0)(g); };
}
hal::CanFrame frame(uint32_t id, uint8_t len = 8, uint8_t fill = 0) {
    hal::CanFrame f;
    f.id = id;
    f.len = len;
    for (uint8_t i = 0; i < len; ++i) f.data[i] = static_cast<uint8_t>(fill + i);
    return f;
}
std::vector<hal::CanFrame> drain(hal::CanBus& bus) {
    std::vector<hal::CanFrame> out;
    hal::CanFrame f;
    while (bus.receive(f)) out.push_back(f);
    return out;
}
}  // namespace

TEST(FrameTiming, WorstCaseBitsHandComputed) {
    // 29-bit, 8 bytes: 54 + 64 + 13 + floor(117/4) = 160; 0 bytes: 54 + 13 + floor(53/4) = 80.
    EXPECT_EQ(simcan::worst_case_frame_bits(true, 8), 160u);
    EXPECT_EQ(simcan::worst_case_frame_bits(true, 0), 80u);
    // 11-bit, 8 bytes: 34 + 64 + 13 + floor(97/4) = 135.
    EXPECT_EQ(simcan::worst_case_frame_bits(false, 8), 135u);
}

TEST(VirtualBus, PendingFramesDeliveredInArbitrationOrder) {
    std::mt19937_64 g(1);
    VirtualBus bus(uniform_from(g));
    auto& a = bus.add_endpoint("a");
    auto& b = bus.add_endpoint("b");
    auto& c = bus.add_endpoint("c");
    auto& rx = bus.add_endpoint("rx");
    ASSERT_TRUE(a.send(frame(0x10000300)));
    ASSERT_TRUE(a.send(frame(0x10000100)));
    ASSERT_TRUE(b.send(frame(0x0C000200)));
    ASSERT_TRUE(c.send(frame(0x1C000001)));
    ASSERT_TRUE(c.send(frame(0x10000101)));
    bus.advance_to(10000);
    const auto got = drain(rx);
    ASSERT_EQ(got.size(), 5u);
    const uint32_t expected[5] = {0x0C000200, 0x10000100, 0x10000101, 0x10000300, 0x1C000001};
    for (int i = 0; i < 5; ++i) EXPECT_EQ(got[i].id, expected[i]) << i;
    // Each 8-byte frame takes 160 us from the start of the tick.
    for (int i = 0; i < 5; ++i) EXPECT_EQ(got[i].timestamp_us, 160u * (i + 1)) << i;
    EXPECT_EQ(drain(a).size(), 3u);  // a hears b's and c's frames, never its own
    EXPECT_EQ(a.counters().tx_frames, 2u);
}

TEST(VirtualBus, StandardFrameWinsOverExtendedWithSameBaseId) {
    std::mt19937_64 g(1);
    VirtualBus bus(uniform_from(g));
    auto& a = bus.add_endpoint("a");
    auto& rx = bus.add_endpoint("rx");
    hal::CanFrame ext = frame(0x123u << 18);
    hal::CanFrame std_frame = frame(0x123);
    std_frame.flags = 0;
    a.send(ext);
    a.send(std_frame);
    bus.advance_to(1000);
    const auto got = drain(rx);
    ASSERT_EQ(got.size(), 2u);
    EXPECT_FALSE(got[0].extended());
}

TEST(VirtualBus, BitTimeLimitsFramesPerTickAndOverloadDelays) {
    std::mt19937_64 g(1);
    simcan::VirtualBusConfig cfg;
    cfg.tx_queue_frames = 64;
    VirtualBus bus(uniform_from(g), cfg);
    auto& a = bus.add_endpoint("a");
    auto& rx = bus.add_endpoint("rx");
    for (int i = 0; i < 20; ++i) ASSERT_TRUE(a.send(frame(0x100 + static_cast<uint32_t>(i))));
    bus.advance_to(1000);
    // 1000 us / 160 us per frame: 6 complete, the 7th still on the wire.
    EXPECT_EQ(drain(rx).size(), 6u);
    bus.advance_to(2000);
    EXPECT_EQ(drain(rx).size(), 6u);  // 12 by 1920 us
    bus.advance_to(4000);
    EXPECT_EQ(drain(rx).size(), 8u);  // all 20 by 3200 us
    EXPECT_EQ(bus.stats().max_latency_us, 3200u);
}

TEST(VirtualBus, BusLoadMeasuredOverWindow) {
    std::mt19937_64 g(1);
    VirtualBus bus(uniform_from(g));
    auto& a = bus.add_endpoint("a");
    bus.add_endpoint("rx");
    // One 8-byte frame (160 us) every millisecond for one second: 16 % load.
    for (uint64_t t = 0; t < 1000000; t += 1000) {
        a.send(frame(0x100));
        bus.advance_to(t + 1000);
    }
    EXPECT_NEAR(bus.stats().load, 0.16, 1e-9);
    EXPECT_EQ(bus.stats().busy_ns, 1000u * 160000u);
}

TEST(VirtualBus, DropRateMatchesAndSameSeedSameOutcome) {
    auto run = [](uint64_t seed) {
        std::mt19937_64 g(seed);
        VirtualBus bus(uniform_from(g));
        FaultConfig f;
        f.drop_rate = 0.1;
        bus.set_faults(f);
        auto& a = bus.add_endpoint("a");
        auto& rx = bus.add_endpoint("rx");
        std::vector<uint8_t> received;
        for (int i = 0; i < 10000; ++i) {
            a.send(frame(0x100, 1, static_cast<uint8_t>(i)));
            bus.advance_to(static_cast<uint64_t>(i + 1) * 200);
            for (const auto& fr : drain(rx)) received.push_back(fr.data[0]);
        }
        EXPECT_EQ(bus.stats().frames_dropped + received.size(), 10000u);
        return received;
    };
    const auto r1 = run(7);
    const auto r2 = run(7);
    EXPECT_EQ(r1, r2);
    // Binomial(10000, 0.1): sd = 30; accept 5 sd.
    EXPECT_NEAR(static_cast<double>(10000 - r1.size()), 1000.0, 150.0);
    EXPECT_NE(run(8), r1);
}

TEST(VirtualBus, DetectedCorruptionCostsTimeAndIsRetransmitted) {
    std::mt19937_64 g(3);
    simcan::VirtualBusConfig cfg;
    cfg.tx_queue_frames = 256;
    VirtualBus bus(uniform_from(g), cfg);
    FaultConfig f;
    f.corrupt_rate = 0.3;
    bus.set_faults(f);
    auto& a = bus.add_endpoint("a");
    auto& rx = bus.add_endpoint("rx");
    for (int i = 0; i < 200; ++i) a.send(frame(0x100, 8, static_cast<uint8_t>(i)));
    bus.advance_to(1000000);
    const auto got = drain(rx);
    ASSERT_EQ(got.size(), 200u);  // every frame arrives, intact and in order
    for (int i = 0; i < 200; ++i) EXPECT_EQ(got[i].data[0], static_cast<uint8_t>(i));
    EXPECT_GT(bus.stats().frames_corrupted, 30u);
    EXPECT_EQ(rx.counters().error_frames, bus.stats().frames_corrupted);
    EXPECT_EQ(bus.stats().busy_ns, 200u * 160000u + bus.stats().frames_corrupted * 180000u);
}

TEST(VirtualBus, BabblingNodeStarvesOthersUntilItStops) {
    std::mt19937_64 g(1);
    VirtualBus bus(uniform_from(g));
    auto& a = bus.add_endpoint("a");
    auto& rx = bus.add_endpoint("rx");
    FaultConfig f;
    f.babbling = true;
    f.babble_id = 0;
    bus.set_faults(f);
    a.send(frame(0x10000001));
    bus.advance_to(10000);
    auto got = drain(rx);
    EXPECT_EQ(got.size(), 62u);  // 10 ms / 160 us, all babble
    for (const auto& fr : got) EXPECT_EQ(fr.id, 0u);
    bus.set_faults(FaultConfig{});
    bus.advance_to(20000);
    got = drain(rx);
    ASSERT_EQ(got.size(), 2u);  // the babble frame on the wire at 10 ms, then ours
    EXPECT_EQ(got[1].id, 0x10000001u);
}

TEST(VirtualBus, BusOffLosesQueueRefusesSendsAndRecovers) {
    std::mt19937_64 g(1);
    simcan::VirtualBusConfig cfg;
    cfg.bus_off_recovery_us = 5000;
    VirtualBus bus(uniform_from(g), cfg);
    auto& a = bus.add_endpoint("a");
    auto& rx = bus.add_endpoint("rx");
    a.send(frame(0x100));
    a.send(frame(0x101));
    bus.advance_to(1000);
    a.send(frame(0x102));
    bus.force_bus_off(a);
    EXPECT_TRUE(a.counters().bus_off);
    EXPECT_EQ(a.counters().bus_off_events, 1u);
    EXPECT_EQ(bus.stats().frames_flushed_bus_off, 1u);
    EXPECT_FALSE(a.send(frame(0x103)));
    EXPECT_EQ(a.counters().tx_dropped, 1u);
    bus.advance_to(5999);
    EXPECT_TRUE(a.counters().bus_off);
    bus.advance_to(6000);
    EXPECT_FALSE(a.counters().bus_off);
    EXPECT_TRUE(a.send(frame(0x104)));
    bus.advance_to(7000);
    const auto got = drain(rx);
    ASSERT_EQ(got.size(), 3u);
    EXPECT_EQ(got[2].id, 0x104u);
}

TEST(VirtualBus, ReceiveQueueOverrunCounted) {
    std::mt19937_64 g(1);
    simcan::VirtualBusConfig cfg;
    cfg.rx_queue_frames = 4;
    VirtualBus bus(uniform_from(g), cfg);
    auto& a = bus.add_endpoint("a");
    auto& rx = bus.add_endpoint("rx");
    for (int i = 0; i < 10; ++i) a.send(frame(0x100));
    bus.advance_to(10000);
    EXPECT_EQ(drain(rx).size(), 4u);
    EXPECT_EQ(rx.counters().rx_overruns, 6u);
}
