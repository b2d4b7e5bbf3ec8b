#include "boards/common/lockstep_clock.hpp"

#include <gtest/gtest.h>

#include <deque>

namespace {

using boards::LockstepClock;

class FixedClock : public hal::Clock {
public:
    uint64_t now_us() const override { return 0; }
    uint64_t profile_ns() const override { return 123; }
};

// uavcan.time.SynchronizedTimestamp.1.0: uint56 microseconds, little-endian.
void time_payload(uint64_t t_us, uint8_t out[7]) {
    for (int k = 0; k < 7; ++k) out[k] = static_cast<uint8_t>(t_us >> (8 * k));
}

TEST(LockstepClock, OneStepPerTimeMessageInOrder) {
    FixedClock profile;
    LockstepClock clock(profile);
    EXPECT_EQ(clock.now_us(), 0u);
    EXPECT_FALSE(clock.take_step());
    uint8_t p[7];
    for (uint64_t t : {4000ull, 8000ull, 12000ull}) {
        time_payload(t, p);
        clock.on_time_message(p, 7);
    }
    EXPECT_EQ(clock.now_us(), 0u) << "time moves only when the main loop takes a step";
    for (uint64_t t : {4000ull, 8000ull, 12000ull}) {
        ASSERT_TRUE(clock.take_step());
        EXPECT_EQ(clock.now_us(), t);
    }
    EXPECT_FALSE(clock.take_step());
    EXPECT_EQ(clock.now_us(), 12000u);
    EXPECT_EQ(clock.steps(), 3u);
    EXPECT_EQ(clock.profile_ns(), 123u) << "profiling keeps real time";
}

// 0x00A1B2C3D4E5F6 us in 7 little-endian bytes F6 E5 D4 C3 B2 A1 00.
TEST(LockstepClock, DecodesFiftySixBitLittleEndian) {
    FixedClock profile;
    LockstepClock clock(profile);
    const uint8_t p[7] = {0xF6, 0xE5, 0xD4, 0xC3, 0xB2, 0xA1, 0x00};
    clock.on_time_message(p, 7);
    ASSERT_TRUE(clock.take_step());
    EXPECT_EQ(clock.now_us(), 0x00A1B2C3D4E5F6ull);
}

TEST(LockstepClock, BackwardsRepeatedAndShortMessagesAreCountedAndDropped) {
    FixedClock profile;
    LockstepClock clock(profile);
    uint8_t p[7];
    time_payload(8000, p);
    clock.on_time_message(p, 7);
    clock.on_time_message(p, 7);  // repeated
    time_payload(4000, p);
    clock.on_time_message(p, 7);  // backwards
    clock.on_time_message(p, 6);  // truncated
    EXPECT_EQ(clock.rejected(), 3u);
    ASSERT_TRUE(clock.take_step());
    EXPECT_EQ(clock.now_us(), 8000u);
    EXPECT_FALSE(clock.take_step());
}

TEST(LockstepClock, PendingStepsBeyondTheQueueAreCountedAsOverruns) {
    FixedClock profile;
    LockstepClock clock(profile);
    uint8_t p[7];
    const uint32_t n = LockstepClock::kPendingSteps + 3;
    for (uint32_t k = 1; k <= n; ++k) {
        time_payload(k * 4000ull, p);
        clock.on_time_message(p, 7);
    }
    EXPECT_EQ(clock.overruns(), 3u);
    uint32_t taken = 0;
    while (clock.take_step()) ++taken;
    EXPECT_EQ(taken, LockstepClock::kPendingSteps);
}

// End to end through the real Cyphal node: a time frame on the bus becomes a step.
class QueueBus : public hal::CanBus {
public:
    bool send(const hal::CanFrame& frame) override {
        sent.push_back(frame);
        return true;
    }
    std::deque<hal::CanFrame> sent;
    bool receive(hal::CanFrame& frame) override {
        if (rx.empty()) return false;
        frame = rx.front();
        rx.pop_front();
        return true;
    }
    hal::CanBusCounters counters() const override { return {}; }
    std::deque<hal::CanFrame> rx;
};

TEST(LockstepClock, TimeFrameFromTheBusBecomesAStepAnsweredByStepDone) {
    QueueBus bus;
    cyphal::Node node(bus, cyphal::NodeConfig{});
    FixedClock profile;
    LockstepClock clock(profile);
    ASSERT_TRUE(clock.attach(node, 1500, 1501));
    // Subject 1500 from node 22, priority 4: (4 << 26) | (3 << 21) | (1500 << 8) | 22; payload
    // 7 bytes of time then the tail byte: single frame (start, end, toggle) with transfer-ID 0.
    hal::CanFrame f;
    f.id = (4u << 26) | (3u << 21) | (1500u << 8) | 22u;
    f.len = 8;
    time_payload(2500000, f.data);
    f.data[7] = 0xE0;
    bus.rx.push_back(f);
    node.service(0);
    ASSERT_TRUE(clock.take_step());
    EXPECT_EQ(clock.now_us(), 2500000u);

    // Step done: subject 1501 from this node (default node-ID 1), the same 7-byte time, one frame.
    bus.sent.clear();
    clock.step_done();
    node.service(2500000);
    bool found = false;
    for (const hal::CanFrame& s : bus.sent) {
        if (((s.id >> 8) & 0x1FFF) != 1501) continue;
        found = true;
        EXPECT_EQ(s.id & 0x7F, 1u);
        ASSERT_EQ(s.len, 8);
        uint64_t t = 0;
        for (int k = 0; k < 7; ++k) t |= static_cast<uint64_t>(s.data[k]) << (8 * k);
        EXPECT_EQ(t, 2500000u);
        EXPECT_EQ(s.data[7] & 0xE0, 0xE0) << "single-frame transfer";
    }
    EXPECT_TRUE(found) << "no step-done frame on subject 1501";
}

}  // namespace
