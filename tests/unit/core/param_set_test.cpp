#include "firmware/core/param_set.hpp"

#include <gtest/gtest.h>

#include <string>

#include "firmware/core/log.hpp"

namespace {

// A module's parameter set as modules declare theirs.
struct GainSet {
    core::FloatParam gain;
    core::IntParam count;
    core::FloatParam radius;  // another table's
};

constexpr core::ParamField<GainSet> kGainTable[] = {
    core::param(&GainSet::gain, "TST_GAIN", 0.8f, 0.f, 20.f, "1/s", "a gain"),
    core::param(&GainSet::count, "TST_COUNT", 3.f, 0.f, 4.f, "", "a count"),
};

const core::ParamDef kOtherTable[] = {
    {"OTH_RADIUS", core::ParamType::Float, 2.f, 0.1f, 50.f, "m", "another module's radius"},
    {"OTH_MODE", core::ParamType::Int32, 1.f, 0.f, 2.f, "", "another module's mode"},
};

struct Clock0 : hal::Clock {
    uint64_t now_us() const override { return 0; }
    uint64_t profile_ns() const override { return 0; }
};

// Catches what the binding logs, to check that a failure names the parameter.
struct ParamSet : ::testing::Test {
    core::ParamRegistry reg;
    core::ParamBinding binding;
    GainSet set;
    char buf[512] = {};
    core::BufferPrinter log{buf, sizeof(buf)};
    Clock0 clock;
    void SetUp() override { core::Log::attach(&log, &clock); }
    void TearDown() override { core::Log::attach(nullptr, nullptr); }
    std::string logged() const { return std::string(log.text(), log.length()); }
};

}  // namespace

TEST_F(ParamSet, MembersReadTheirOwnParameterWithItsType) {
    ASSERT_TRUE(binding.add(reg, kGainTable, set));
    EXPECT_FLOAT_EQ(binding.get(set.gain), 0.8f);
    EXPECT_EQ(binding.get(set.count), 3);
    ASSERT_EQ(reg.set("TST_GAIN", 2.5f), core::ParamSetResult::Ok);
    ASSERT_EQ(reg.set("TST_COUNT", 1.f), core::ParamSetResult::Ok);
    EXPECT_FLOAT_EQ(binding.get(set.gain), 2.5f);
    EXPECT_EQ(binding.get(set.count), 1);
    // The rows are the registry's definitions: `param show` prints what the table says.
    EXPECT_STREQ(reg.def(set.gain.handle).unit, "1/s");
    EXPECT_EQ(reg.def(set.count.handle).type, core::ParamType::Int32);
}

TEST_F(ParamSet, ChangedOnceAfterEachAcceptedChange) {
    ASSERT_TRUE(binding.add(reg, kGainTable, set));
    EXPECT_TRUE(binding.changed());  // the first look
    EXPECT_FALSE(binding.changed());
    EXPECT_EQ(reg.set("TST_GAIN", 30.f), core::ParamSetResult::OutOfRange);
    EXPECT_FALSE(binding.changed());  // a refused value changes nothing
    ASSERT_EQ(reg.set("TST_GAIN", 3.f), core::ParamSetResult::Ok);
    EXPECT_TRUE(binding.changed());
    EXPECT_FALSE(binding.changed());
}

TEST_F(ParamSet, UsedParametersOfAnotherTableAreBoundByName) {
    constexpr core::ParamUse<GainSet> uses[] = {core::uses(&GainSet::radius, "OTH_RADIUS")};
    ASSERT_TRUE(reg.add(kOtherTable, 2));
    ASSERT_TRUE(binding.add(reg, kGainTable, set));
    ASSERT_TRUE(binding.use(reg, uses, set));
    EXPECT_FLOAT_EQ(binding.get(set.radius), 2.f);
    ASSERT_EQ(reg.set("OTH_RADIUS", 7.f), core::ParamSetResult::Ok);
    EXPECT_FLOAT_EQ(binding.get(set.radius), 7.f);
}

TEST_F(ParamSet, AMissingUsedParameterIsAnErrorThatNamesIt) {
    constexpr core::ParamUse<GainSet> uses[] = {core::uses(&GainSet::radius, "OTH_RADIUS")};
    ASSERT_TRUE(binding.add(reg, kGainTable, set));
    EXPECT_FALSE(binding.use(reg, uses, set));  // the other table was never added
    EXPECT_NE(logged().find("OTH_RADIUS"), std::string::npos) << logged();
    EXPECT_FALSE(set.radius.handle.valid());  // never a silent read of slot 0
}

TEST_F(ParamSet, AUsedParameterOfTheOtherTypeIsRefused) {
    constexpr core::ParamUse<GainSet> uses[] = {core::uses(&GainSet::radius, "OTH_MODE")};
    ASSERT_TRUE(reg.add(kOtherTable, 2));
    ASSERT_TRUE(binding.add(reg, kGainTable, set));
    EXPECT_FALSE(binding.use(reg, uses, set));
    EXPECT_NE(logged().find("OTH_MODE is used as a float but is an integer"), std::string::npos) << logged();
}

TEST_F(ParamSet, ATableTwiceIsRefusedAndTheNameLogged) {
    GainSet second;
    core::ParamBinding other;
    ASSERT_TRUE(binding.add(reg, kGainTable, set));
    EXPECT_FALSE(other.add(reg, kGainTable, second));
    EXPECT_NE(logged().find("TST_GAIN refused: name already defined"), std::string::npos) << logged();
    EXPECT_EQ(reg.size(), 2u);  // nothing of the second table was added
}
