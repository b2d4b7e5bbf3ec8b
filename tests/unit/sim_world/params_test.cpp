#include "sim_host/world/sim_params.hpp"

#include <cstring>
#include <set>
#include <string>

#include <gtest/gtest.h>

namespace {

TEST(SimParams, NamesDefaultsAndRangesAreConsistent) {
    const sim::SimConfig defaults;
    std::set<std::string> names;
    ASSERT_GT(sim::sim_param_count(), 40u);
    for (size_t i = 0; i < sim::sim_param_count(); ++i) {
        const auto& d = sim::sim_param_table()[i];
        EXPECT_EQ(std::strncmp(d.name, "SIM_", 4), 0) << d.name;
        EXPECT_LE(std::strlen(d.name), 16u) << d.name;
        EXPECT_TRUE(names.insert(d.name).second) << "duplicate " << d.name;
        EXPECT_LE(d.min_value, d.default_value) << d.name;
        EXPECT_LE(d.default_value, d.max_value) << d.name;
        EXPECT_GT(std::strlen(d.description), 5u) << d.name;
        // The table's default is the config struct's default (float precision).
        EXPECT_EQ(static_cast<float>(d.get(defaults)), d.default_value) << d.name;
    }
}

TEST(SimParams, SetByNameReachesTheConfig) {
    sim::SimConfig c;
    EXPECT_EQ(sim::set_sim_param(c, "SIM_TRK_SPEED", 0.0), sim::SimParamResult::Ok);
    EXPECT_EQ(c.truck.speed_m_s, 0.0);
    EXPECT_EQ(sim::set_sim_param_from_text(c, "SIM_IZZ", "0.07"), sim::SimParamResult::Ok);
    EXPECT_EQ(c.vehicle.inertia_kg_m2.z(), 0.07);
    EXPECT_EQ(sim::set_sim_param_from_text(c, "SIM_DT_US", "1000"), sim::SimParamResult::Ok);
    EXPECT_EQ(c.world.step_us, 1000u);
    EXPECT_EQ(sim::set_sim_param_from_text(c, "SIM_SON_RINGS", "3"), sim::SimParamResult::Ok);
    EXPECT_EQ(c.sonar.rings, 3);
}

TEST(SimParams, RefusalsLeaveTheConfigAlone) {
    sim::SimConfig c;
    using R = sim::SimParamResult;
    EXPECT_EQ(sim::set_sim_param(c, "SIM_NOPE", 1.0), R::UnknownName);
    EXPECT_EQ(sim::set_sim_param(c, "SIM_TRK_SPEED", 25.0), R::OutOfRange);
    EXPECT_EQ(sim::set_sim_param(c, "SIM_TRK_SPEED", -0.1), R::OutOfRange);
    EXPECT_EQ(sim::set_sim_param_from_text(c, "SIM_TRK_SPEED", "fast"), R::NotANumber);
    EXPECT_EQ(sim::set_sim_param_from_text(c, "SIM_TRK_SPEED", "2x"), R::NotANumber);
    EXPECT_EQ(sim::set_sim_param_from_text(c, "SIM_TRK_SPEED", ""), R::NotANumber);
    EXPECT_EQ(sim::set_sim_param_from_text(c, "SIM_TRK_SPEED", "nan"), R::NotANumber);
    EXPECT_EQ(sim::set_sim_param_from_text(c, "SIM_DT_US", "1500.5"), R::NotAnInteger);
    EXPECT_EQ(c.truck.speed_m_s, 2.0);
    EXPECT_EQ(c.world.step_us, 2000u);
    EXPECT_EQ(sim::explain_sim_param(R::UnknownName, "SIM_NOPE", "1"), "unknown parameter SIM_NOPE");
    const std::string why = sim::explain_sim_param(R::OutOfRange, "SIM_TRK_SPEED", "25");
    EXPECT_NE(why.find("SIM_TRK_SPEED"), std::string::npos);
    EXPECT_NE(why.find("20"), std::string::npos);  // names the maximum
}

TEST(SimParams, ValidateNamesTheOffendingPair) {
    sim::SimConfig c;
    EXPECT_EQ(sim::validate(c), "");
    c.sonar.min_range_m = 6.0;
    EXPECT_NE(sim::validate(c).find("SIM_SON_MIN"), std::string::npos);
}

}  // namespace

// A limit typed as the table lists it is inside the range (0.05 parsed as a double is below the
// float 0.05f the table holds).
TEST(SimParams, LimitsAsWrittenAreInRange) {
    sim::SimConfig c;
    EXPECT_EQ(sim::set_sim_param_from_text(c, "SIM_PLAT_HMIN", "0.05"), sim::SimParamResult::Ok);
    EXPECT_EQ(sim::set_sim_param_from_text(c, "SIM_PLAT_HMAX", "4"), sim::SimParamResult::Ok);
    EXPECT_EQ(sim::set_sim_param_from_text(c, "SIM_PLAT_HMIN", "0.049"), sim::SimParamResult::OutOfRange);
}
