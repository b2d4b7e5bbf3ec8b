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
