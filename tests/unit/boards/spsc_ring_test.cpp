#include "boards/common/spsc_ring.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace {

using boards::SpscRing;

TEST(SpscRing, FillsToCapacityThenRefusesAndCounts) {
    SpscRing<int, 4> ring;
    EXPECT_TRUE(ring.empty());
    for (int k = 0; k < 4; ++k) EXPECT_TRUE(ring.push(k));
    EXPECT_EQ(ring.size(), 4u);
    EXPECT_FALSE(ring.push(99));
    EXPECT_FALSE(ring.push(100));
    EXPECT_EQ(ring.overruns(), 2u);
    int v = -1;
    for (int k = 0; k < 4; ++k) {
        ASSERT_TRUE(ring.pop(v));
        EXPECT_EQ(v, k);  // first in, first out; the refused items never appear
    }
    EXPECT_FALSE(ring.pop(v));
    EXPECT_EQ(v, 3) << "pop on empty leaves the output alone";
}

// The indices run freely and wrap at 2^32; order and count must hold across many wraps of the
// storage.
TEST(SpscRing, KeepsOrderAcrossManyStorageWraps) {
    SpscRing<uint32_t, 8> ring;
    uint32_t next_in = 0, next_out = 0;
    for (int round = 0; round < 10000; ++round) {
        const int n = 1 + round % 8;
        for (int k = 0; k < n; ++k) ASSERT_TRUE(ring.push(next_in++));
        for (int k = 0; k < n; ++k) {
            uint32_t v;
            ASSERT_TRUE(ring.pop(v));
            ASSERT_EQ(v, next_out++);
        }
    }
    EXPECT_EQ(ring.overruns(), 0u);
}

// A producer thread standing in for the interrupt handler, the test thread for the main loop:
// every value arrives exactly once and in order, and pushes refused while full are exactly the
// ones counted as overruns.
TEST(SpscRing, ProducerAndConsumerThreadsSeeEveryAcceptedItemOnceInOrder) {
    SpscRing<uint32_t, 64> ring;
    constexpr uint32_t kItems = 50000;
    uint32_t refused = 0;
    std::thread producer([&] {
        for (uint32_t k = 0; k < kItems; ++k) {
            while (!ring.push(k)) ++refused;  // retry until accepted, counting refusals
        }
    });
    uint32_t expected = 0;
    while (expected < kItems) {
        uint32_t v;
        if (ring.pop(v)) {
            ASSERT_EQ(v, expected);
            ++expected;
        }
    }
    producer.join();
    EXPECT_TRUE(ring.empty());
    EXPECT_EQ(ring.overruns(), refused);
}

}  // namespace
