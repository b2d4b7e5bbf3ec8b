// The parameter protocol over a small table: list, read, set, refusals with the unchanged value.
#include <gtest/gtest.h>

#include <cmath>

#include <cstring>

#include "firmware/modules/mavlink/param_protocol.hpp"

using namespace mavlink_link;

namespace {
const core::ParamDef kDefs[] = {
    {"TST_GAIN", core::ParamType::Float, 1.5f, 0.f, 10.f, "", "a gain"},
    {"TST_COUNT", core::ParamType::Int32, 3, 0, 20, "", "a count"},
    {"TST_SIXTEEN_CHAR", core::ParamType::Float, 0.f, -1.f, 1.f, "", "a name of 16 characters"},
};
struct Table {
    core::ParamRegistry registry;
    Table() { registry.add(kDefs, 3); }
};
mavlink::ParamSet set_of(const char* id, float value) {
    mavlink::ParamSet s;
    std::strcpy(s.id, id);
    s.value = value;
    return s;
}
}  // namespace

TEST(MavlinkParams, ListGivesEveryParameterOnceInOrder) {
    Table t;
    ParamProtocol p(t.registry);
    mavlink::ParamValue v;
    EXPECT_FALSE(p.next(v));  // no list asked for
    p.request_list();
    ASSERT_TRUE(p.next(v));
    EXPECT_STREQ(v.id, "TST_GAIN");
    EXPECT_EQ(v.value, 1.5f);
    EXPECT_EQ(v.type, kParamTypeReal32);
    EXPECT_EQ(v.count, 3);
    EXPECT_EQ(v.index, 0);
    ASSERT_TRUE(p.next(v));
    EXPECT_EQ(v.type, kParamTypeInt32);
    EXPECT_EQ(v.value, 3.f);
    ASSERT_TRUE(p.next(v));
    EXPECT_STREQ(v.id, "TST_SIXTEEN_CHAR");
    EXPECT_FALSE(p.next(v));
}

TEST(MavlinkParams, ReadByNameOrIndex) {
    Table t;
    ParamProtocol p(t.registry);
    mavlink::ParamRequestRead r;
    std::strcpy(r.id, "TST_COUNT");
    mavlink::ParamValue v;
    ASSERT_TRUE(p.read(r, v));
    EXPECT_EQ(v.index, 1);
    r.index = 0;
    ASSERT_TRUE(p.read(r, v));
    EXPECT_STREQ(v.id, "TST_GAIN");
    r.index = 3;
    EXPECT_FALSE(p.read(r, v));
    r.index = -1;
    std::strcpy(r.id, "NOPE");
    EXPECT_FALSE(p.read(r, v));
}

TEST(MavlinkParams, SetAcceptedAnswersTheNewValue) {
    Table t;
    ParamProtocol p(t.registry);
    mavlink::ParamValue v;
    char why[51];
    EXPECT_EQ(p.set(set_of("TST_GAIN", 2.25f), v, why, sizeof why), core::ParamSetResult::Ok);
    EXPECT_EQ(v.value, 2.25f);
    EXPECT_EQ(t.registry.get_float(t.registry.find("TST_GAIN")), 2.25f);
}

TEST(MavlinkParams, RefusedAnswersTheUnchangedValueAndWhy) {
    Table t;
    ParamProtocol p(t.registry);
    mavlink::ParamValue v;
    char why[51];
    EXPECT_EQ(p.set(set_of("TST_GAIN", 11.f), v, why, sizeof why), core::ParamSetResult::OutOfRange);
    EXPECT_EQ(v.value, 1.5f);
    EXPECT_STREQ(why, "TST_GAIN=11 refused: range [0, 10]");
    EXPECT_EQ(p.set(set_of("TST_COUNT", 2.5f), v, why, sizeof why), core::ParamSetResult::NotAnInteger);
    EXPECT_EQ(v.value, 3.f);
    EXPECT_NE(std::strstr(why, "not an integer"), nullptr);
    EXPECT_EQ(p.set(set_of("TST_SIXTEEN_CHAR", NAN), v, why, sizeof why), core::ParamSetResult::NotANumber);
    EXPECT_LE(std::strlen(why), 50u);
    EXPECT_EQ(p.set(set_of("NOPE", 1.f), v, why, sizeof why), core::ParamSetResult::UnknownName);
}
