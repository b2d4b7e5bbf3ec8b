#include "firmware/core/scheduler.hpp"

#include <gtest/gtest.h>

#include <string>

#include "fakes.hpp"

namespace {

struct Counter {
    int calls = 0;
    FakeClock* clock = nullptr;
    uint64_t burn_ns = 0;  // simulated execution time, advanced on the profiling clock
    void run() {
        ++calls;
        clock->profile += burn_ns;
    }
};

struct SchedulerTest : ::testing::Test {
    FakeClock clock;
    core::Scheduler scheduler{clock, 250};
    Counter fast, mid, slow, odd;

    void SetUp() override {
        for (Counter* c : {&fast, &mid, &slow, &odd}) c->clock = &clock;
    }
    void run_ticks(int n) {
        for (int k = 0; k < n; ++k) {
            scheduler.tick();
            clock.now += 4000;  // one 250 Hz period
        }
    }
};

}  // namespace

TEST_F(SchedulerTest, ExactCallCountsPerRate) {
    const core::TaskDef tasks[] = {
        DC_TASK("control", fast, &Counter::run, 250, 1000),
        DC_TASK("sonar", mid, &Counter::run, 50, 1000),
        DC_TASK("mission", slow, &Counter::run, 1, 1000),
        DC_TASK("gps", odd, &Counter::run, 20, 1000),  // 12.5 ticks a period
    };
    ASSERT_TRUE(scheduler.set_tasks(tasks, 4));
    run_ticks(2500);  // 10 s of mission time
    EXPECT_EQ(fast.calls, 2500);
    EXPECT_EQ(mid.calls, 500);
    EXPECT_EQ(slow.calls, 10);
    EXPECT_EQ(odd.calls, 200);  // exact on average although the period is not whole ticks
    EXPECT_EQ(scheduler.stats(0).slips, 0u);
    EXPECT_EQ(scheduler.stats(3).overruns, 0u);
}

TEST_F(SchedulerTest, OverrunIsCountedAndTimed) {
    fast.burn_ns = 300000;  // 300 us
    mid.burn_ns = 2000000;  // 2 ms, budget 1 ms
    const core::TaskDef tasks[] = {
        DC_TASK("control", fast, &Counter::run, 250, 400),
        DC_TASK("heavy", mid, &Counter::run, 50, 1000),
    };
    ASSERT_TRUE(scheduler.set_tasks(tasks, 2));
    run_ticks(100);
    EXPECT_EQ(scheduler.stats(0).overruns, 0u);
    EXPECT_EQ(scheduler.stats(1).overruns, 20u);
    EXPECT_EQ(scheduler.stats(1).runs, 20u);
    EXPECT_EQ(scheduler.stats(0).mean_ns(), 300000u);
    EXPECT_EQ(scheduler.stats(1).max_ns, 2000000u);
    EXPECT_EQ(scheduler.stats(1).min_ns, 2000000u);
}

TEST_F(SchedulerTest, MeanMinMaxOfVaryingRuns) {
    const core::TaskDef tasks[] = {DC_TASK("control", fast, &Counter::run, 250, 1000)};
    ASSERT_TRUE(scheduler.set_tasks(tasks, 1));
    const uint64_t durations[] = {100, 300, 200};
    for (uint64_t d : durations) {
        fast.burn_ns = d;
        run_ticks(1);
    }
    EXPECT_EQ(scheduler.stats(0).min_ns, 100u);
    EXPECT_EQ(scheduler.stats(0).max_ns, 300u);
    EXPECT_EQ(scheduler.stats(0).mean_ns(), 200u);
    EXPECT_EQ(scheduler.stats(0).last_ns, 200u);
}

TEST_F(SchedulerTest, LateTickCountsSlipAndDoesNotBurst) {
    const core::TaskDef tasks[] = {
        DC_TASK("control", fast, &Counter::run, 250, 1000),
        DC_TASK("sonar", mid, &Counter::run, 50, 1000),
    };
    ASSERT_TRUE(scheduler.set_tasks(tasks, 2));
    run_ticks(10);
    clock.now += 40000;  // the board stalled for 10 periods
    run_ticks(1);
    EXPECT_EQ(scheduler.stats(0).slips, 1u);
    EXPECT_EQ(scheduler.stats(1).slips, 1u);
    EXPECT_EQ(fast.calls, 11);  // ran once, not eleven times
    run_ticks(100);
    EXPECT_EQ(scheduler.stats(0).slips, 1u);
}

// The boundary: a tick exactly one base period late is a slip; one a microsecond less late is not.
TEST_F(SchedulerTest, ExactlyOnePeriodLateIsASlip) {
    const core::TaskDef tasks[] = {DC_TASK("control", fast, &Counter::run, 250, 1000)};
    ASSERT_TRUE(scheduler.set_tasks(tasks, 1));
    run_ticks(10);      // the task is due now
    clock.now += 3999;  // a stall 1 us short of a period: late, not a slip
    run_ticks(1);       // ran 3999 us late; due again 4000 us after its old due time
    EXPECT_EQ(scheduler.stats(0).slips, 0u);
    clock.now += 1;  // now 3999 + 1 us past that due time: exactly one period late
    run_ticks(1);
    EXPECT_EQ(scheduler.stats(0).slips, 1u);
    EXPECT_EQ(fast.calls, 12);
}

TEST_F(SchedulerTest, RejectsBadTables) {
    const core::TaskDef zero_rate[] = {DC_TASK("x", fast, &Counter::run, 0, 1)};
    const core::TaskDef too_fast[] = {DC_TASK("x", fast, &Counter::run, 500, 1)};
    EXPECT_FALSE(scheduler.set_tasks(zero_rate, 1));
    EXPECT_FALSE(scheduler.set_tasks(too_fast, 1));
}

TEST_F(SchedulerTest, TopListsEveryTask) {
    mid.burn_ns = 2000000;
    const core::TaskDef tasks[] = {
        DC_TASK("control", fast, &Counter::run, 250, 400),
        DC_TASK("heavy", mid, &Counter::run, 50, 1000),
    };
    ASSERT_TRUE(scheduler.set_tasks(tasks, 2));
    run_ticks(250);
    char buf[1024];
    core::BufferPrinter out(buf, sizeof(buf));
    scheduler.print_top(out);
    std::string text = out.text();
    EXPECT_NE(text.find("control"), std::string::npos);
    // heavy: 50 runs/s measured, mean 2000 us, 50 overruns.
    EXPECT_NE(text.find("heavy             50.0      50    2000.0    2000.0      1000       50"), std::string::npos)
        << text;
}
