// The process-wide log (levels, time stamp, counts, dropping before a sink exists), the
// fixed-buffer printers (truncation, a zero-sized buffer, a line longer than the formatter's
// buffer) and the fixed-capacity ring buffer (drops the oldest when full).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "fakes.hpp"
#include "firmware/core/log.hpp"
#include "firmware/core/printer.hpp"
#include "firmware/core/ring_buffer.hpp"

namespace {

// The log is one per process: every test leaves it detached at its default level.
struct LogTest : ::testing::Test {
    FakeClock clock;
    char buf[512];
    core::BufferPrinter out{buf, sizeof(buf)};
    void SetUp() override {
        core::Log::attach(&out, &clock);
        core::Log::set_level(core::LogLevel::Info);
    }
    void TearDown() override {
        core::Log::attach(nullptr, nullptr);
        core::Log::set_level(core::LogLevel::Info);
    }
};

}  // namespace

TEST_F(LogTest, LinesCarryMissionTimeLevelAndModule) {
    clock.now = 1500000;
    DC_LOG_INFO("est", "aligned after %d samples", 50);
    clock.now = 123456789;
    DC_LOG_WARN("can", "node %u lost", 20u);
    DC_LOG_ERROR("mission", "abort");
    EXPECT_STREQ(out.text(),
                 "[    1.500] INFO  est: aligned after 50 samples\n"
                 "[  123.457] WARN  can: node 20 lost\n"
                 "[  123.457] ERROR mission: abort\n");
}

TEST_F(LogTest, LinesBelowTheLevelAreCountedButNotPrinted) {
    const uint32_t debug = core::Log::count(core::LogLevel::Debug);
    const uint32_t info = core::Log::count(core::LogLevel::Info);
    const uint32_t warn = core::Log::count(core::LogLevel::Warn);
    DC_LOG_DEBUG("x", "hidden at Info");
    EXPECT_STREQ(out.text(), "");
    core::Log::set_level(core::LogLevel::Warn);
    EXPECT_EQ(core::Log::level(), core::LogLevel::Warn);
    DC_LOG_INFO("x", "hidden at Warn");
    DC_LOG_WARN("x", "shown");
    EXPECT_STREQ(out.text(), "[    0.000] WARN  x: shown\n");
    core::Log::set_level(core::LogLevel::Debug);
    DC_LOG_DEBUG("x", "now shown");
    EXPECT_NE(std::string(out.text()).find("DEBUG x: now shown\n"), std::string::npos);
    EXPECT_EQ(core::Log::count(core::LogLevel::Debug), debug + 2);
    EXPECT_EQ(core::Log::count(core::LogLevel::Info), info + 1);
    EXPECT_EQ(core::Log::count(core::LogLevel::Warn), warn + 1);
    // Off silences everything and is no level of a line.
    core::Log::set_level(core::LogLevel::Off);
    DC_LOG_ERROR("x", "silenced");
    EXPECT_EQ(std::string(out.text()).find("silenced"), std::string::npos);
    core::Log::write(core::LogLevel::Off, "x", "not a line");
    EXPECT_EQ(core::Log::count(core::LogLevel::Off), 0u);
}

TEST_F(LogTest, WithoutSinkLinesAreDroppedAndWithoutClockStampedZero) {
    core::Log::attach(nullptr, &clock);
    const uint32_t info = core::Log::count(core::LogLevel::Info);
    DC_LOG_INFO("x", "dropped");
    EXPECT_EQ(core::Log::count(core::LogLevel::Info), info + 1);
    EXPECT_STREQ(out.text(), "");
    clock.now = 5000000;
    core::Log::attach(&out, nullptr);
    DC_LOG_INFO("x", "no clock");
    EXPECT_STREQ(out.text(), "[    0.000] INFO  x: no clock\n");
}

TEST(BufferPrinter, CutsTheTailWhenFullAndStaysTerminated) {
    char buf[8];
    core::BufferPrinter out(buf, sizeof(buf));
    out.print("abc");
    out.printf("%d-%s", 42, "xyz");
    EXPECT_STREQ(out.text(), "abc42-x");
    EXPECT_EQ(out.length(), 7u);
    out.print("more");
    EXPECT_STREQ(out.text(), "abc42-x");
    out.clear();
    EXPECT_STREQ(out.text(), "");
    EXPECT_EQ(out.length(), 0u);
    out.print("ok");
    EXPECT_STREQ(out.text(), "ok");
}

TEST(BufferPrinter, ZeroCapacityWritesNothing) {
    char guard[2] = {'G', 'G'};
    core::BufferPrinter out(guard, 0);
    out.print("anything");
    EXPECT_EQ(out.length(), 0u);
    EXPECT_EQ(guard[0], 'G');
}

// printf formats into a 256-byte line: a longer line is cut to 255 characters, not overrun.
TEST(Printer, OneFormattedLineIsAtMost255Characters) {
    static char buf[1024];
    core::BufferPrinter out(buf, sizeof(buf));
    const std::string long_text(300, 'z');
    out.printf("%s!", long_text.c_str());
    EXPECT_EQ(out.length(), 255u);
    EXPECT_EQ(std::string(out.text()), std::string(255, 'z'));
    core::NullPrinter null;
    null.printf("%s", long_text.c_str());  // discards without complaint
}

TEST(RingBuffer, KeepsTheNewestDroppingTheOldestWhenFull) {
    core::RingBuffer<int, 3> ring;
    EXPECT_TRUE(ring.empty());
    EXPECT_TRUE(ring.push(1));
    EXPECT_TRUE(ring.push(2));
    EXPECT_TRUE(ring.push(3));
    EXPECT_TRUE(ring.full());
    EXPECT_FALSE(ring.push(4));  // 1 dropped
    ASSERT_EQ(ring.size(), 3u);
    EXPECT_EQ(ring.front(), 2);
    EXPECT_EQ(ring.back(), 4);
    EXPECT_EQ(ring[0], 2);
    EXPECT_EQ(ring[1], 3);
    EXPECT_EQ(ring[2], 4);
    ring.pop();
    EXPECT_EQ(ring.front(), 3);
    EXPECT_EQ(ring.size(), 2u);
    EXPECT_TRUE(ring.push(5));
    EXPECT_FALSE(ring.push(6));  // full again: 3 dropped
    EXPECT_EQ(ring.front(), 4);
    EXPECT_EQ(ring.back(), 6);
    ring.clear();
    EXPECT_TRUE(ring.empty());
    ring.pop();  // popping an empty ring does nothing
    EXPECT_EQ(ring.size(), 0u);
    EXPECT_TRUE(ring.push(7));
    EXPECT_EQ(ring.front(), 7);
    EXPECT_EQ(ring.back(), 7);
}

namespace {
struct CountingTap : core::LogTap {
    int lines = 0;
    char last[core::Log::kTapTextSize] = {};
    void line(core::LogLevel, const char* text) override {
        ++lines;
        std::snprintf(last, sizeof last, "%s", text);
    }
};
}  // namespace

// The ULog logger and the MAVLink link both read the log: each tap gets every line, whole,
// until it is removed; a third is refused while two are set.
TEST(Log, EveryTapGetsEveryLineUntilRemoved) {
    CountingTap a, b, c;
    ASSERT_TRUE(core::Log::add_tap(&a));
    ASSERT_TRUE(core::Log::add_tap(&b));
    EXPECT_TRUE(core::Log::add_tap(&a));  // already there: once
    EXPECT_FALSE(core::Log::add_tap(&c));
    DC_LOG_WARN("tap", "seen by %s", "both");
    DC_LOG_DEBUG("tap", "below the console's level, still tapped");
    EXPECT_EQ(a.lines, 2);
    EXPECT_EQ(b.lines, 2);
    EXPECT_STREQ(b.last, "tap: below the console's level, still tapped");
    core::Log::remove_tap(&a);
    EXPECT_FALSE(core::Log::has_tap(&a));
    EXPECT_TRUE(core::Log::add_tap(&c));
    DC_LOG_INFO("tap", "after");
    EXPECT_EQ(a.lines, 2);
    EXPECT_EQ(b.lines, 3);
    EXPECT_EQ(c.lines, 1);
    core::Log::remove_tap(&b);
    core::Log::remove_tap(&c);
}
