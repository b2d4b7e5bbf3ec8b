#include "firmware/app/flight_app.hpp"

#include <gtest/gtest.h>

#include <string>

#include "fake_board.hpp"

namespace {

struct App : ::testing::Test {
    FakeBoard fb;
    app::FlightApp flight{fb.platform};

    void boot() {
        ASSERT_TRUE(flight.init());
        ASSERT_TRUE(flight.start(fb.devices));
    }
    void run_for_us(uint64_t us) {
        uint64_t period = 1000000u / flight.base_rate_hz();
        for (uint64_t t = 0; t < us; t += period) {
            flight.tick();
            fb.advance_us(period);
        }
    }
    std::string type(const std::string& line) {
        fb.serial.output.clear();
        fb.serial.input += line;
        run_for_us(100000);
        return fb.serial.output;
    }
};

}  // namespace

TEST_F(App, BootsWithBannerAndAnswersParamShow) {
    boot();
    EXPECT_NE(fb.serial.output.find("dronecourse firmware on test board"), std::string::npos) << fb.serial.output;
    EXPECT_NE(fb.serial.output.find("store empty, defaults in use"), std::string::npos);
    std::string out = type("param show SYS*\n");
    EXPECT_NE(out.find("SYS_LOG_LEVEL"), std::string::npos) << out;
}

// One second of ticks at the base rate runs every row of the table as often as its rate says
// (the console and telemetry rows below the base rate, the base-rate rows every tick).
TEST_F(App, EveryTaskRunsAtItsTableRate) {
    boot();
    EXPECT_EQ(flight.base_rate_hz(), 250u);
    run_for_us(1000000);
    const core::Scheduler& s = flight.scheduler();
    ASSERT_GT(s.task_count(), 10u);
    for (size_t k = 0; k < s.task_count(); ++k) {
        EXPECT_NEAR(static_cast<double>(s.stats(k).runs), s.task(k).rate_hz, 1.0) << s.task(k).name;
    }
    EXPECT_EQ(fb.io.calls, 250);
}

// The base rate is fixed at build time (the loops' dt is): setting it is refused by name.
TEST_F(App, BaseRateIsNotAParameter) {
    boot();
    std::string out = type("param set SCHED_RATE_HZ 500\n");
    EXPECT_NE(out.find("unknown parameter 'SCHED_RATE_HZ'"), std::string::npos) << out;
}

TEST_F(App, CorruptStoreFallsBackToDefaultsAndSaysSo) {
    fb.store.bytes = {0x31, 0x44, 0x43, 0x50, 1, 0, 1, 0, 0, 0, 0, 0, 'X'};
    boot();
    EXPECT_NE(fb.serial.output.find("WARN"), std::string::npos);
    EXPECT_NE(fb.serial.output.find("defaults in use"), std::string::npos) << fb.serial.output;
    EXPECT_EQ(flight.base_rate_hz(), 250u);
}

TEST_F(App, ConsoleErrorsAreOneLine) {
    boot();
    EXPECT_NE(type("warp 9\n").find("unknown command 'warp'"), std::string::npos);
    EXPECT_NE(type("top\n").find("console"), std::string::npos);
    EXPECT_NE(type("listener\n").find("topic"), std::string::npos);
}
