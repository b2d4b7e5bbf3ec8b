// The batch's worker processes: the table row a worker sends reads back to the same row (every
// double to its bit, strings of any bytes), anything else is refused; the parent reports runs in
// their order whatever order the workers finish in, and says so when a worker dies or a run
// cannot be set up.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <unistd.h>

#include "sim_host/sitl/batch_workers.hpp"

namespace {

sitl::RunResult sample_row() {
    sitl::RunResult r;
    r.seed = 18446744073709551ull;
    r.success = false;
    r.failure_reason = "landed 3: beside the road\nsecond line: 12 (x)";
    r.outcome = "crash";
    r.phases = {{"takeoff", true, true, 0, 1, ""}, {"target following", true, false, 2, 3, ""}};
    r.platform_touchdown_error_m = 0.1;  // not a short binary fraction: the hexadecimal keeps every bit
    r.truck_touchdown_offset_m = NAN;
    r.tracking_rms_m = 1.0 / 3.0;
    r.tracking_rms_near_m = 5e-324;  // the smallest subnormal
    r.first_detection_to_touchdown_s = -0.0;
    r.final_descent_in_view_fraction = 1e308;
    r.sim_time_s = 121.9;
    r.aborted_descents = -1;
    return r;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(BatchRow, ReadsBackToTheSameRow) {
    const sitl::RunResult r = sample_row();
    sitl::RunResult back;
    ASSERT_TRUE(sitl::decode_table_row(sitl::encode_table_row(r), back));
    EXPECT_EQ(back.seed, r.seed);
    EXPECT_EQ(back.success, r.success);
    EXPECT_EQ(back.failure_reason, r.failure_reason);
    EXPECT_EQ(back.outcome, r.outcome);
    ASSERT_EQ(back.phases.size(), 2u);
    EXPECT_EQ(back.phases[1].name, "target following");
    EXPECT_TRUE(back.phases[0].success);
    EXPECT_FALSE(back.phases[1].success);
    EXPECT_TRUE(same_bits(back.platform_touchdown_error_m, 0.1));
    EXPECT_TRUE(std::isnan(back.truck_touchdown_offset_m));
    EXPECT_TRUE(same_bits(back.tracking_rms_m, 1.0 / 3.0));
    EXPECT_TRUE(same_bits(back.tracking_rms_near_m, 5e-324));
    EXPECT_TRUE(same_bits(back.first_detection_to_touchdown_s, -0.0));
    EXPECT_TRUE(same_bits(back.final_descent_in_view_fraction, 1e308));
    EXPECT_TRUE(same_bits(back.sim_time_s, 121.9));
    EXPECT_EQ(back.aborted_descents, -1);
    // The table printed from the row read back is the one printed from the run itself.
    EXPECT_EQ(sitl::format_batch_table({back}), sitl::format_batch_table({r}));
}

TEST(BatchRow, RefusesWhatAWorkerDidNotWrite) {
    const std::string good = sitl::encode_table_row(sample_row());
    sitl::RunResult out;
    // Every cut of a good row, and the row with something after it.
    for (size_t n = 0; n < good.size(); ++n) EXPECT_FALSE(sitl::decode_table_row(good.substr(0, n), out)) << n;
    EXPECT_FALSE(sitl::decode_table_row(good + "1 ", out));
    EXPECT_FALSE(sitl::decode_table_row("x", out));
    EXPECT_FALSE(sitl::decode_table_row("1 1 999999:short ", out));  // a length past the end
    EXPECT_FALSE(sitl::decode_table_row("-5 1 0: 0: 0 ", out));      // a negative seed
}

sitl::RunResult row_of(uint32_t run) {
    sitl::RunResult r;
    r.seed = 100 + run;
    r.success = run % 3 != 1;
    r.sim_time_s = run * 0.5;
    return r;
}

TEST(BatchWorkers, ReportsRunsInTheirOrderWhateverOrderTheyEnd) {
    std::vector<uint32_t> order;
    std::string printed;
    const sitl::BatchError e = sitl::run_batch_workers(
        7, 3,
        [](uint32_t run, sitl::BatchReport& out, std::string&) {
            // The first runs take longest: the later ones end first on the other workers.
            ::usleep(static_cast<useconds_t>((7 - run) * 3000));
            out.row = row_of(run);
            out.printed = "run " + std::to_string(run) + " in process " + std::to_string(::getpid()) + "\n";
            return true;
        },
        [&](uint32_t run, const sitl::BatchReport& r) {
            order.push_back(run);
            EXPECT_EQ(r.row.seed, row_of(run).seed);
            EXPECT_EQ(r.row.success, row_of(run).success);
            printed += r.printed;
        });
    EXPECT_TRUE(e.error.empty()) << e.error;
    EXPECT_EQ(order, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5, 6}));
    // Runs 0, 3, 6 in one process, 1 and 4 in another, 2 and 5 in a third, none in this one.
    EXPECT_EQ(printed.find(" in process " + std::to_string(::getpid()) + "\n"), std::string::npos);
}

TEST(BatchWorkers, AWorkerThatDiesIsNamedWithItsRun) {
    uint32_t reported = 0;
    const sitl::BatchError e = sitl::run_batch_workers(
        5, 2,
        [](uint32_t run, sitl::BatchReport& out, std::string&) {
            if (run == 3) std::_Exit(9);  // as a crash would end it
            out.row = row_of(run);
            return true;
        },
        [&](uint32_t, const sitl::BatchReport&) { ++reported; });
    EXPECT_EQ(reported, 3u);  // runs 0, 1, 2
    EXPECT_FALSE(e.setup);
    EXPECT_NE(e.error.find("worker 2 of 2 ended before reporting run 4"), std::string::npos) << e.error;
}

TEST(BatchWorkers, ASetupErrorIsPassedOnAsOne) {
    const sitl::BatchError e = sitl::run_batch_workers(
        4, 2,
        [](uint32_t, sitl::BatchReport&, std::string& why) {
            why = "unknown parameter 'XYZ'";
            return false;
        },
        [](uint32_t, const sitl::BatchReport&) { ADD_FAILURE() << "no run can be reported"; });
    EXPECT_TRUE(e.setup);
    EXPECT_EQ(e.error, "unknown parameter 'XYZ'");
}

}  // namespace
