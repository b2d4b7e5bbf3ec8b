// The console's `listener`, `top` and `can` commands, typed as a user would, against topics, a
// scheduler and a CAN network status whose every figure the test sets by hand.
#include <gtest/gtest.h>

#include <string>

#include "shell_fixture.hpp"

namespace {

struct Reading {
    uint64_t timestamp_us = 0;
    int value = 0;
};

void print_fields(const Reading& r, core::Printer& out) { out.printf("  value: %d\n", r.value); }

struct Work {
    FakeClock* clock = nullptr;
    uint64_t burn_ns = 0;
    int runs = 0;
    void run() {
        ++runs;
        clock->profile += burn_ns;
    }
};

// Two nodes (one lost), one input and one output port, three error counters (one zero).
struct FakeNetwork : hal::CanNetworkStatus {
    uint8_t local_node_id() const override { return 1; }
    hal::CanBusCounters bus_counters() const override {
        hal::CanBusCounters c;
        c.tx_frames = 100;
        c.rx_frames = 250;
        c.tx_dropped = 2;
        c.rx_overruns = 3;
        c.error_frames = 4;
        c.bus_off_events = bus_off ? 1 : 0;
        c.bus_off = bus_off;
        return c;
    }
    size_t node_count() const override { return 3; }  // the third cannot be read
    bool node(size_t index, hal::CanNodeInfo& out) const override {
        if (index >= 2) return false;
        out.node_id = index == 0 ? 20 : 21;
        out.online = index == 0;
        out.health = index == 0 ? 0 : 2;
        out.mode = 0;
        out.uptime_s = index == 0 ? 12 : 7;
        out.last_seen_us = index == 0 ? 12500000 : 4250000;
        return true;
    }
    size_t port_count() const override { return 2; }
    bool port(size_t index, hal::CanPortInfo& out) const override {
        out.name = index == 0 ? "uavcan.si.sample.length.Scalar.1.0" : "uavcan.node.Heartbeat.1.0";
        out.port_id = index == 0 ? 1100 : 7509;
        out.is_output = index == 1;
        out.transfers = index == 0 ? 200 : 12;
        out.rate_hz = index == 0 ? 20.f : 1.f;
        out.errors = index == 0 ? 5 : 0;
        return true;
    }
    size_t error_counter_count() const override { return 3; }
    bool error_counter(size_t index, hal::CanErrorCounter& out) const override {
        static const char* const names[] = {"bad_crc", "timeout", "duplicate"};
        static const uint32_t counts[] = {5, 0, 9};
        out.name = names[index];
        out.count = counts[index];
        return true;
    }
    bool bus_off = false;
};

struct ShellCommands : ::testing::Test, ShellFixture {
    FakeNetwork network;
    core::Topic<Reading> sonar{"sonar_range"};
    core::Topic<Reading, 2> quiet{"quiet"};

    void SetUp() override {
        builtin.can = &network;
        ASSERT_TRUE(core::add_builtin_commands(console, builtin));
        console.set_prompt("");
        topics.add(sonar);
        topics.add(quiet);
    }
    std::string type(const std::string& line) { return type_text(line + "\n"); }
};

}  // namespace

TEST_F(ShellCommands, ListenerListsTopicsWithCountsAndRates) {
    // 20 Hz for a little over a second: 21 publications, the rate measured over the first 1 s.
    for (int k = 0; k <= 20; ++k) sonar.publish({static_cast<uint64_t>(k) * 50000u, k});
    EXPECT_EQ(type("listener"),
              "topic                             published   rate_hz\n"
              "sonar_range                              21      20.0\n"
              "quiet                                     0       0.0\n");
}

TEST_F(ShellCommands, ListenerPrintsTheLatestMessagesOldestFirst) {
    for (int k = 1; k <= 3; ++k) sonar.publish({static_cast<uint64_t>(k) * 500000u, 10 * k});
    EXPECT_EQ(type("listener sonar_range"), "sonar_range #3  timestamp 1.500000 s\n  value: 30\n");
    EXPECT_EQ(type("listener sonar_range 2"),
              "sonar_range #2  timestamp 1.000000 s\n  value: 20\n"
              "sonar_range #3  timestamp 1.500000 s\n  value: 30\n");
    EXPECT_EQ(console.errors(), 0u);
}

TEST_F(ShellCommands, ListenerSaysWhenAskedForMoreThanATopicKeeps) {
    for (int k = 1; k <= 3; ++k) quiet.publish({static_cast<uint64_t>(k) * 1000000u, k});
    EXPECT_EQ(type("listener quiet 5"),
              "(quiet keeps its last 2 messages)\n"
              "quiet #2  timestamp 2.000000 s\n  value: 2\n"
              "quiet #3  timestamp 3.000000 s\n  value: 3\n");
}

TEST_F(ShellCommands, ListenerRefusesBadCountsAndNamesNeverPublishedTopics) {
    EXPECT_EQ(type("listener quiet"), "quiet: never published\n");
    EXPECT_EQ(console.errors(), 0u);
    for (const char* n : {"0", "-2", "two", "1.5"}) {
        EXPECT_EQ(type(std::string("listener quiet ") + n),
                  std::string("listener: N must be a positive integer, not '") + n + "'\n");
    }
    EXPECT_EQ(type("listener nothing"), "listener: unknown topic 'nothing' (type 'listener' for the list)\n");
    EXPECT_EQ(console.errors(), 5u);
}

// One task at 50 Hz burning 1 ms a run, for one second of mission time: 50 runs, 50 ms busy,
// 5 % of the time; a 400 us budget makes every run an overrun.
TEST_F(ShellCommands, TopPrintsPerTaskFiguresAndTheLoadAndResetClearsThem) {
    Work work;
    work.clock = &clock;
    work.burn_ns = 1000000;
    const core::TaskDef tasks[] = {DC_TASK("sonar", work, &Work::run, 50, 400)};
    ASSERT_TRUE(scheduler.set_tasks(tasks, 1));
    for (int k = 0; k < 250; ++k) {
        scheduler.tick();
        clock.now += 4000;
    }
    EXPECT_EQ(work.runs, 50);
    EXPECT_EQ(type("top"),
              "task              rate  target   mean_us    max_us budget_us overruns  slips\n"
              "sonar             50.0      50    1000.0    1000.0       400       50      0\n"
              "250 ticks at 250 Hz over 1.0 s; CPU time in tasks 5.0 % of mission time\n");
    EXPECT_EQ(type("top reset"), "task statistics reset\n");
    EXPECT_EQ(scheduler.stats(0).runs, 0u);
    EXPECT_EQ(scheduler.stats(0).overruns, 0u);
    EXPECT_EQ(type("top"),
              "task              rate  target   mean_us    max_us budget_us overruns  slips\n"
              "sonar              0.0      50       0.0       0.0       400        0      0\n"
              "250 ticks at 250 Hz over 0.0 s; CPU time in tasks 0.0 % of mission time\n");
    EXPECT_EQ(console.errors(), 0u);
}

TEST_F(ShellCommands, CanPrintsBusCountersNodesPortsAndNonZeroErrors) {
    EXPECT_EQ(type("can"),
              "local node 1; tx 100 rx 250 tx_dropped 2 rx_overruns 3 error_frames 4 bus_off 0\n"
              "node  status  health mode     uptime_s  last_seen_s\n"
              "20    online  0      0              12       12.500\n"
              "21    LOST    2      0               7        4.250\n"
              "port                                 dir     id  transfers  rate_hz  errors\n"
              "uavcan.si.sample.length.Scalar.1.0   in    1100        200     20.0       5\n"
              "uavcan.node.Heartbeat.1.0            out   7509         12      1.0       0\n"
              "  bad_crc: 5\n"
              "  duplicate: 9\n");
    network.bus_off = true;
    const std::string out = type("can");
    EXPECT_EQ(out.substr(0, out.find('\n')),
              "local node 1; tx 100 rx 250 tx_dropped 2 rx_overruns 3 error_frames 4 bus_off 1 (BUS OFF)");
    EXPECT_EQ(console.errors(), 0u);
}

TEST_F(ShellCommands, CanWithoutANetworkIsAnError) {
    builtin.can = nullptr;
    EXPECT_EQ(type("can"), "can: this board has no CAN network\n");
    EXPECT_EQ(console.errors(), 1u);
}

// The table is checked against the base rate: a task faster than it is refused, one at it runs
// every tick without a slip.
TEST_F(ShellCommands, TasksFasterThanTheBaseRateAreRefused) {
    Work work;
    work.clock = &clock;
    core::Scheduler slow_base(clock, 100);
    const core::TaskDef fast[] = {DC_TASK("fast", work, &Work::run, 250, 400)};
    EXPECT_FALSE(slow_base.set_tasks(fast, 1));
    EXPECT_EQ(slow_base.task_count(), 0u);
    const core::TaskDef slow[] = {DC_TASK("slow", work, &Work::run, 100, 400)};
    ASSERT_TRUE(slow_base.set_tasks(slow, 1));
    for (int k = 0; k < 100; ++k) {
        slow_base.tick();
        clock.now += 10000;  // one 100 Hz period
    }
    EXPECT_EQ(work.runs, 100);
    EXPECT_EQ(slow_base.stats(0).slips, 0u);
    core::Scheduler no_rate(clock, 0);  // no rate at all is taken as 1 Hz rather than a division by 0
    EXPECT_EQ(no_rate.base_rate_hz(), 1u);
}
