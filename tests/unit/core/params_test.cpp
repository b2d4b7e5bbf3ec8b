#include "firmware/core/params.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

const core::ParamDef kDefs[] = {
    {"POS_GAIN", core::ParamType::Float, 0.8f, 0.f, 20.f, "1/s", "position P gain"},
    {"POS_ACCEPT_RAD", core::ParamType::Float, 2.f, 0.1f, 50.f, "m", "waypoint acceptance radius"},
    {"CAN_NODE_ID", core::ParamType::Int32, 10.f, 1.f, 127.f, "", "Cyphal node-ID"},
};

struct Params : ::testing::Test {
    core::ParamRegistry reg;
    char buf[512];
    core::BufferPrinter out{buf, sizeof(buf)};
    void SetUp() override { ASSERT_TRUE(reg.add(kDefs, 3)); }
};

}  // namespace

TEST_F(Params, DefaultsAndLookup) {
    EXPECT_FLOAT_EQ(reg.get_float(reg.find("POS_GAIN")), 0.8f);
    EXPECT_EQ(reg.get_int(reg.find("CAN_NODE_ID")), 10);
    EXPECT_FALSE(reg.find("NOPE").valid());
    EXPECT_EQ(reg.size(), 3u);
}

TEST_F(Params, SetInRangeBumpsGeneration) {
    uint32_t g = reg.generation();
    EXPECT_EQ(reg.set_from_text("POS_GAIN", "8"), core::ParamSetResult::Ok);
    EXPECT_FLOAT_EQ(reg.get_float(reg.find("POS_GAIN")), 8.f);
    EXPECT_GT(reg.generation(), g);
    g = reg.generation();
    EXPECT_EQ(reg.set_from_text("POS_GAIN", "8.0"), core::ParamSetResult::Ok);
    EXPECT_EQ(reg.generation(), g);  // same value: nobody needs to re-read
}

TEST_F(Params, EveryRefusalHasItsReasonAndKeepsTheValue) {
    EXPECT_EQ(reg.set_from_text("POS_GAIN", "21"), core::ParamSetResult::OutOfRange);
    EXPECT_EQ(reg.set_from_text("POS_GAIN", "-0.1"), core::ParamSetResult::OutOfRange);
    EXPECT_EQ(reg.set_from_text("POS_GAIN", "fast"), core::ParamSetResult::NotANumber);
    EXPECT_EQ(reg.set_from_text("POS_GAIN", "1.0x"), core::ParamSetResult::NotANumber);
    EXPECT_EQ(reg.set_from_text("POS_GAIN", ""), core::ParamSetResult::NotANumber);
    EXPECT_EQ(reg.set_from_text("POS_GAIN", "nan"), core::ParamSetResult::NotANumber);
    EXPECT_EQ(reg.set_from_text("POS_GAIN", "1e39"), core::ParamSetResult::NotANumber);
    EXPECT_EQ(reg.set_from_text("CAN_NODE_ID", "12.5"), core::ParamSetResult::NotAnInteger);
    EXPECT_EQ(reg.set_from_text("CAN_NODE_ID", "0"), core::ParamSetResult::OutOfRange);
    EXPECT_EQ(reg.set_from_text("CAN_NODE_ID", "99999999999"), core::ParamSetResult::OutOfRange);
    EXPECT_EQ(reg.set_from_text("MISSING", "1"), core::ParamSetResult::UnknownName);
    EXPECT_FLOAT_EQ(reg.get_float(reg.find("POS_GAIN")), 0.8f);
    EXPECT_EQ(reg.get_int(reg.find("CAN_NODE_ID")), 10);

    reg.explain(core::ParamSetResult::OutOfRange, "POS_GAIN", "21", out);
    EXPECT_NE(std::string(out.text()).find("outside [0 .. 20]"), std::string::npos) << out.text();
}

TEST_F(Params, TableValidationRejectsBadDefinitions) {
    const core::ParamDef too_long[] = {{"SEVENTEEN_CHARS_X", core::ParamType::Float, 0, 0, 1, "", ""}};
    const core::ParamDef duplicate[] = {{"POS_GAIN", core::ParamType::Float, 0, 0, 1, "", ""}};
    const core::ParamDef bad_default[] = {{"X_DEF", core::ParamType::Float, 5, 0, 1, "", ""}};
    const core::ParamDef self_dup[] = {{"A_A", core::ParamType::Float, 0, 0, 1, "", ""},
                                       {"A_A", core::ParamType::Float, 0, 0, 1, "", ""}};
    EXPECT_FALSE(reg.add(too_long, 1));
    EXPECT_FALSE(reg.add(duplicate, 1));
    EXPECT_FALSE(reg.add(bad_default, 1));
    EXPECT_FALSE(reg.add(self_dup, 2));
    EXPECT_EQ(reg.size(), 3u);
    const core::ParamDef sixteen[] = {{"SIXTEEN_CHARS_XY", core::ParamType::Float, 0, 0, 1, "", ""}};
    EXPECT_TRUE(reg.add(sixteen, 1));
}

TEST_F(Params, ResetRestoresDefaults) {
    reg.set("POS_GAIN", 3.f);
    reg.reset_all();
    EXPECT_TRUE(reg.is_default(reg.find("POS_GAIN")));
}

// A whole number in float notation is that number for an integer parameter: its range decides.
TEST_F(Params, AnIntegerWrittenAsAFloatIsJudgedByItsRange) {
    EXPECT_EQ(reg.set_from_text("CAN_NODE_ID", "1e1"), core::ParamSetResult::Ok);
    EXPECT_EQ(reg.get_int(reg.find("CAN_NODE_ID")), 10);
    EXPECT_EQ(reg.set_from_text("CAN_NODE_ID", "2e2"), core::ParamSetResult::OutOfRange);  // 200 > 127
    EXPECT_EQ(reg.set_from_text("CAN_NODE_ID", "1.5e0"), core::ParamSetResult::NotAnInteger);
    EXPECT_EQ(reg.get_int(reg.find("CAN_NODE_ID")), 10);
}

TEST(ParamPattern, Globbing) {
    EXPECT_TRUE(core::param_name_matches("*", "POS_GAIN"));
    EXPECT_TRUE(core::param_name_matches("POS_*", "POS_GAIN"));
    EXPECT_FALSE(core::param_name_matches("POS_*", "TRK_SIG"));
    EXPECT_TRUE(core::param_name_matches("*_GAIN", "POS_GAIN"));
    EXPECT_TRUE(core::param_name_matches("P*G*N", "POS_GAIN"));
    EXPECT_TRUE(core::param_name_matches("POS_GAIN", "POS_GAIN"));
    EXPECT_FALSE(core::param_name_matches("POS_GAI", "POS_GAIN"));
}

// Set by value (as `--set`, the parameter store and modules do, not through the text parser), a
// fraction is still refused by an integer parameter rather than truncated: 12.5 does not become
// node-ID 12.
TEST_F(Params, IntegerParameterRefusesAFractionSetByValue) {
    const uint32_t g = reg.generation();
    EXPECT_EQ(reg.set("CAN_NODE_ID", 12.5f), core::ParamSetResult::NotAnInteger);
    EXPECT_EQ(reg.get_int(reg.find("CAN_NODE_ID")), 10);
    EXPECT_EQ(reg.generation(), g);
    EXPECT_EQ(reg.set("CAN_NODE_ID", 12.f), core::ParamSetResult::Ok);
    EXPECT_EQ(reg.get_int(reg.find("CAN_NODE_ID")), 12);
}
