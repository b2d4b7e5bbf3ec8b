#include "sim_host/sitl/options.hpp"

#include <gtest/gtest.h>

#include <initializer_list>
#include <vector>

namespace {

bool parse(std::initializer_list<const char*> words, sitl::Options& o, std::string& error) {
    std::vector<const char*> argv{"dronecourse-sitl"};
    argv.insert(argv.end(), words.begin(), words.end());
    return sitl::parse_options(static_cast<int>(argv.size()), argv.data(), o, error);
}

}  // namespace

TEST(SitlOptions, DefaultsAreTheFullMissionSeedOne) {
    sitl::Options o;
    std::string e;
    ASSERT_TRUE(parse({}, o, e));
    EXPECT_EQ(o.mission, sitl::MissionKind::Full);
    EXPECT_EQ(o.seed, 1u);
    EXPECT_EQ(o.batch, 1u);
    EXPECT_EQ(o.jobs, 0u);  // every core
    EXPECT_FALSE(o.realtime);
}

TEST(SitlOptions, EveryOptionParses) {
    sitl::Options o;
    std::string e;
    ASSERT_TRUE(parse({"--mission", "sonar_landing", "--seed", "42", "--set", "POS_GAIN=1.5", "--set",
                       "SIM_TRUCK_SPEED=0", "--time-limit", "300", "--log", "run.csv", "--capture", "-",
                       "--candump", "bus.log", "--can", "socketcan:vcan0", "--json"},
                      o, e))
        << e;
    EXPECT_EQ(o.mission, sitl::MissionKind::SonarLanding);
    EXPECT_EQ(o.seed, 42u);
    ASSERT_EQ(o.sets.size(), 2u);
    EXPECT_EQ(o.sets[0].first, "POS_GAIN");
    EXPECT_EQ(o.sets[0].second, "1.5");
    EXPECT_DOUBLE_EQ(o.time_limit_s, 300.0);
    EXPECT_EQ(o.capture_path, "-");
    EXPECT_EQ(o.can_backend, "socketcan:vcan0");
    EXPECT_TRUE(o.json);
}

TEST(SitlOptions, BadWordsAreNamed) {
    struct Case {
        std::initializer_list<const char*> words;
        const char* expect;
    };
    const Case cases[] = {
        {{"--fly-faster"}, "unknown option '--fly-faster'"},
        {{"--mission", "moon"}, "unknown mission 'moon'"},
        {{"--mission"}, "--mission needs a value"},
        {{"--seed", "-3"}, "--seed takes a non-negative integer, not '-3'"},
        {{"--seed", "12x"}, "not '12x'"},
        {{"--batch", "0"}, "--batch takes a count"},
        {{"--jobs", "0"}, "--jobs takes a count from 1 to 1024, not '0'"},
        {{"--jobs", "1025"}, "--jobs takes a count from 1 to 1024, not '1025'"},
        {{"--jobs"}, "--jobs needs a value"},
        {{"--set", "POS_GAIN"}, "--set takes NAME=VALUE, not 'POS_GAIN'"},
        {{"--set", "=3"}, "--set takes NAME=VALUE"},
        {{"--time-limit", "-1"}, "--time-limit takes a positive number"},
        {{"--can", "serial"}, "--can takes virtual or socketcan:IFACE"},
        {{"--can", "socketcan:"}, "--can takes virtual or socketcan:IFACE"},
        {{"--batch", "3", "--log", "x.csv"}, "--batch cannot be combined"},
        {{"--capture", "-", "--candump", "-"}, "cannot both write to standard output"},
    };
    for (const Case& c : cases) {
        sitl::Options o;
        std::string e;
        EXPECT_FALSE(parse(c.words, o, e)) << c.expect;
        EXPECT_NE(e.find(c.expect), std::string::npos) << "got: " << e;
    }
}

#include "sim_host/sitl/run_result.hpp"

TEST(SitlSummary, JsonIsValidAndCarriesTheNumbers) {
    sitl::RunResult r;
    r.seed = 7;
    r.success = false;
    r.failure_reason = "lost \"track\"\n";
    r.phases.push_back({"waypoints", true, true, 1.0, 40.5, "3/3"});
    r.platform_touchdown_error_m = 0.125;
    r.sim_time_s = 100;
    r.wall_time_s = 4;
    std::string j = sitl::format_json(r);
    EXPECT_NE(j.find("\"seed\":7"), std::string::npos);
    EXPECT_NE(j.find("\"failure_reason\":\"lost \\\"track\\\"\\n\""), std::string::npos) << j;
    EXPECT_NE(j.find("\"platform_touchdown_error_m\":0.1250"), std::string::npos);
    EXPECT_NE(j.find("\"truck_touchdown_offset_m\":null"), std::string::npos);
    EXPECT_NE(j.find("\"real_time_factor\":25.00"), std::string::npos);
    EXPECT_EQ(j.find('\n'), std::string::npos);
    std::string text = sitl::format_summary(r);
    EXPECT_NE(text.find("FAILED"), std::string::npos);
    EXPECT_NE(text.find("real-time factor 25.0"), std::string::npos);
}

TEST(SitlSummary, BatchTableCountsPhaseSuccess) {
    std::vector<sitl::RunResult> runs(4);
    for (int k = 0; k < 4; ++k) {
        runs[k].seed = static_cast<uint64_t>(k + 1);
        runs[k].success = k != 2;
        runs[k].phases.push_back({"sonar_landing", true, k != 2, 0, 1, ""});
    }
    std::string t = sitl::format_batch_table(runs);
    EXPECT_NE(t.find("sonar_landing        3/4    75.0 %"), std::string::npos) << t;
    EXPECT_NE(t.find("mission              3/4    75.0 %"), std::string::npos) << t;
}
