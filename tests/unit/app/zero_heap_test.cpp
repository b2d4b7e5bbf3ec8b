#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "fake_board.hpp"
#include "firmware/app/flight_app.hpp"

// The firmware allocates nothing once started: 10 000 ticks of the full task table, with console
// traffic, under a counting allocator.
TEST(ZeroHeap, NoAllocationAcrossTenThousandTicks) {
    FakeBoard fb;
    app::FlightApp flight(fb.platform);
    ASSERT_TRUE(flight.init());
    ASSERT_TRUE(flight.start(fb.devices));
    fb.serial.input = "param show\nlistener\ntop\nparam set SYS_LOG_LEVEL 2\nbogus command\n";
    fb.serial.output.reserve(1 << 20);  // the fake's own capture buffer must not count

    // Proves the counter works before trusting a zero from it.
    // (Direct calls: a new-expression may legally be optimised away.)
    alloc_counter::start();
    void* volatile probe = ::operator new(16);
    ::operator delete(probe);
    ASSERT_EQ(alloc_counter::stop(), 1u);

    alloc_counter::start();
    for (int k = 0; k < 10000; ++k) {
        flight.tick();
        fb.advance_us(4000);
    }
    size_t allocations = alloc_counter::stop();
    EXPECT_EQ(allocations, 0u);
    EXPECT_GT(fb.serial.output.size(), 100u);
    EXPECT_EQ(flight.scheduler().stats(0).runs, 10000u);
}

// The same with the ULog logger writing every topic, parameter and log line into its ring,
// drained each tick as the SITL does.
TEST(ZeroHeap, NoAllocationWithTheLoggerRunning) {
    FakeBoard fb;
    app::FlightApp flight(fb.platform);
    ASSERT_TRUE(flight.init());
    ASSERT_TRUE(flight.start(fb.devices));
    fb.serial.input = "param set SYS_LOG_LEVEL 2\nlistener\n";
    fb.serial.output.reserve(1 << 20);
    static core::ByteRing<65536> ring;
    static uint8_t drained[65536];
    ASSERT_TRUE(flight.logger().start(ring, flight.board_name()));

    size_t bytes = 0;
    alloc_counter::start();
    for (int k = 0; k < 10000; ++k) {
        flight.tick();
        bytes += ring.read(drained, sizeof(drained));
        fb.advance_us(4000);
    }
    size_t allocations = alloc_counter::stop();
    flight.logger().stop();
    EXPECT_EQ(allocations, 0u);
    EXPECT_GT(flight.logger().written(), 0u);
    EXPECT_GT(bytes, 5000u);  // every format and parameter at least
    EXPECT_EQ(flight.logger().dropped(), 0u);
}
