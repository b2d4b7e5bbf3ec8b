// The parameter registry at its edges: reads across types, handles that name nothing, values
// that are not numbers, a full registry, and integer rows whose default is a fraction.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "firmware/core/params.hpp"

namespace {

const core::ParamDef kLimitDefs[] = {
    {"SL_SPEED", core::ParamType::Float, 2.75f, 0.f, 10.f, "m/s", "search speed"},
    {"SL_PASSES", core::ParamType::Int32, 3.f, 1.f, 20.f, "", "passes before giving up"},
};

struct ParamLimits : ::testing::Test {
    core::ParamRegistry reg;
    void SetUp() override { ASSERT_TRUE(reg.add(kLimitDefs, 2)); }
};

}  // namespace

// Either type reads as the other: an integer as its float value, a float truncated toward zero.
TEST_F(ParamLimits, ReadsAcrossTypes) {
    const core::ParamHandle speed = reg.find("SL_SPEED");
    const core::ParamHandle passes = reg.find("SL_PASSES");
    EXPECT_EQ(reg.get_int(speed), 2);
    EXPECT_FLOAT_EQ(reg.get_float(passes), 3.f);
    ASSERT_EQ(reg.set(passes, 17.f), core::ParamSetResult::Ok);
    EXPECT_FLOAT_EQ(reg.get_float(passes), 17.f);
    EXPECT_EQ(reg.def(passes).type, core::ParamType::Int32);
    EXPECT_STREQ(reg.def(reg.at(0)).name, "SL_SPEED");
}

TEST_F(ParamLimits, AHandleThatNamesNothingReadsZeroAndRefusesWrites) {
    const core::ParamHandle none = reg.find("NOT_THERE");
    EXPECT_FALSE(none.valid());
    EXPECT_FALSE(reg.find(nullptr).valid());
    EXPECT_EQ(reg.get_float(none), 0.f);
    EXPECT_EQ(reg.get_int(none), 0);
    EXPECT_EQ(reg.set(none, 1.f), core::ParamSetResult::UnknownName);
    EXPECT_EQ(reg.set("NOT_THERE", 1.f), core::ParamSetResult::UnknownName);
    // An index past the table is as invalid as no index.
    const core::ParamHandle past = reg.at(reg.size());
    EXPECT_FALSE(past.valid());
    EXPECT_TRUE(reg.at(reg.size() - 1).valid());
    EXPECT_EQ(reg.get_float(past), 0.f);
    EXPECT_EQ(reg.get_int(past), 0);
    EXPECT_EQ(reg.set(past, 1.f), core::ParamSetResult::UnknownName);
}

TEST_F(ParamLimits, NonFiniteValuesAreNotNumbersAndChangeNothing) {
    const uint32_t generation = reg.generation();
    EXPECT_EQ(reg.set("SL_SPEED", NAN), core::ParamSetResult::NotANumber);
    EXPECT_EQ(reg.set("SL_SPEED", INFINITY), core::ParamSetResult::NotANumber);
    EXPECT_EQ(reg.set("SL_PASSES", -INFINITY), core::ParamSetResult::NotANumber);
    EXPECT_FLOAT_EQ(reg.get_float(reg.find("SL_SPEED")), 2.75f);
    EXPECT_EQ(reg.get_int(reg.find("SL_PASSES")), 3);
    EXPECT_EQ(reg.generation(), generation);
}

TEST_F(ParamLimits, EndsOfTheRangeAreInside) {
    EXPECT_EQ(reg.set("SL_SPEED", 0.f), core::ParamSetResult::Ok);
    EXPECT_EQ(reg.set("SL_SPEED", 10.f), core::ParamSetResult::Ok);
    EXPECT_EQ(reg.set("SL_SPEED", std::nextafter(10.f, 11.f)), core::ParamSetResult::OutOfRange);
    EXPECT_EQ(reg.set("SL_PASSES", 1.f), core::ParamSetResult::Ok);
    EXPECT_EQ(reg.set("SL_PASSES", 20.f), core::ParamSetResult::Ok);
    EXPECT_EQ(reg.set("SL_PASSES", 21.f), core::ParamSetResult::OutOfRange);
    EXPECT_FALSE(reg.is_default(reg.find("SL_PASSES")));
    reg.reset(reg.find("SL_PASSES"));
    EXPECT_TRUE(reg.is_default(reg.find("SL_PASSES")));
    EXPECT_EQ(reg.get_int(reg.find("SL_PASSES")), 3);
}

TEST_F(ParamLimits, AnIntegerRowWithAFractionalDefaultIsRefused) {
    const core::ParamDef fraction[] = {{"X_COUNT", core::ParamType::Int32, 2.5f, 0.f, 5.f, "", ""}};
    const core::ParamDef unnamed[] = {{nullptr, core::ParamType::Float, 0.f, 0.f, 1.f, "", ""}};
    const core::ParamDef empty[] = {{"", core::ParamType::Float, 0.f, 0.f, 1.f, "", ""}};
    const core::ParamDef nan_range[] = {{"X_NAN", core::ParamType::Float, 0.f, NAN, 1.f, "", ""}};
    EXPECT_FALSE(reg.add(fraction, 1));
    EXPECT_FALSE(reg.add(unnamed, 1));
    EXPECT_FALSE(reg.add(empty, 1));
    EXPECT_FALSE(reg.add(nan_range, 1));
    EXPECT_EQ(reg.size(), 2u);
}

// The registry holds kCapacity rows; a table that would overflow it is refused whole.
TEST_F(ParamLimits, AFullRegistryRefusesTheWholeTable) {
    static char names[core::ParamRegistry::kCapacity][core::ParamRegistry::kMaxNameLength + 1];
    std::vector<core::ParamDef> defs;
    for (size_t k = 0; k < core::ParamRegistry::kCapacity - 2; ++k) {
        std::snprintf(names[k], sizeof(names[k]), "FILL_%zu", k);
        defs.push_back({names[k], core::ParamType::Float, 0.f, 0.f, 1.f, "", ""});
    }
    ASSERT_TRUE(reg.add(defs.data(), defs.size()));
    EXPECT_EQ(reg.size(), core::ParamRegistry::kCapacity);
    const core::ParamDef one_more[] = {{"ONE_MORE", core::ParamType::Float, 0.f, 0.f, 1.f, "", ""}};
    const uint32_t generation = reg.generation();
    EXPECT_FALSE(reg.add(one_more, 1));
    EXPECT_EQ(reg.size(), core::ParamRegistry::kCapacity);
    EXPECT_FALSE(reg.find("ONE_MORE").valid());
    EXPECT_EQ(reg.generation(), generation);
    // Every row is still found by name: the last one too.
    EXPECT_TRUE(reg.find(names[core::ParamRegistry::kCapacity - 3]).valid());
}
