#include "firmware/core/param_storage.hpp"

#include <gtest/gtest.h>

#include "fakes.hpp"

namespace {

const core::ParamDef kStorageDefs[] = {
    {"A_GAIN", core::ParamType::Float, 1.f, 0.f, 10.f, "", ""},
    {"B_COUNT", core::ParamType::Int32, 3.f, 0.f, 100.f, "", ""},
    {"C_UNTOUCHED", core::ParamType::Float, 0.5f, 0.f, 1.f, "", ""},
};

using Status = core::ParamLoadReport::Status;

struct Storage : ::testing::Test {
    core::ParamRegistry reg;
    RamParamStore store;
    core::ParamStorage storage{reg, store};
    void SetUp() override {
        ASSERT_TRUE(reg.add(kStorageDefs, 3));
        reg.set("A_GAIN", 7.25f);
        reg.set("B_COUNT", 42.f);
        ASSERT_TRUE(storage.save());
    }
    void expect_defaults() {
        EXPECT_FLOAT_EQ(reg.get_float(reg.find("A_GAIN")), 1.f);
        EXPECT_EQ(reg.get_int(reg.find("B_COUNT")), 3);
    }
};

}  // namespace

TEST_F(Storage, RoundTrip) {
    reg.reset_all();
    core::ParamLoadReport r = storage.load();
    EXPECT_EQ(r.status, Status::Loaded);
    EXPECT_EQ(r.applied, 2);
    EXPECT_FLOAT_EQ(reg.get_float(reg.find("A_GAIN")), 7.25f);
    EXPECT_EQ(reg.get_int(reg.find("B_COUNT")), 42);
    // Only changed values are stored: header 12 bytes + 2 records of 20.
    EXPECT_EQ(store.bytes.size(), 12u + 2u * 20u);
}

TEST_F(Storage, EmptyStoreKeepsDefaults) {
    store.bytes.clear();
    reg.reset_all();
    EXPECT_EQ(storage.load().status, Status::Empty);
    expect_defaults();
}

TEST_F(Storage, EveryFlippedBitIsDetected) {
    const std::vector<uint8_t> good = store.bytes;
    for (size_t byte = 0; byte < good.size(); ++byte) {
        for (int bit = 0; bit < 8; ++bit) {
            store.bytes = good;
            store.bytes[byte] ^= static_cast<uint8_t>(1u << bit);
            reg.set("A_GAIN", 9.f);  // a value that must not survive a failed load
            core::ParamLoadReport r = storage.load();
            // The count field's flips can make the image look truncated instead: also refused.
            EXPECT_NE(r.status, Status::Loaded) << "byte " << byte << " bit " << bit;
            expect_defaults();
        }
    }
}

TEST_F(Storage, TruncationAtEveryLengthIsRefused) {
    const std::vector<uint8_t> good = store.bytes;
    for (size_t len = 1; len < good.size(); ++len) {
        store.bytes.assign(good.begin(), good.begin() + static_cast<long>(len));
        core::ParamLoadReport r = storage.load();
        EXPECT_EQ(r.status, Status::Truncated) << len;
        expect_defaults();
    }
}

TEST_F(Storage, UnknownAndOutOfRangeEntriesAreSkippedNotFatal) {
    // A store written by a firmware with another table: same format, other names and ranges.
    core::ParamRegistry other;
    const core::ParamDef other_defs[] = {
        {"A_GAIN", core::ParamType::Float, 1.f, 0.f, 100.f, "", ""},
        {"GONE_PARAM", core::ParamType::Float, 0.f, 0.f, 1.f, "", ""},
    };
    ASSERT_TRUE(other.add(other_defs, 2));
    other.set("A_GAIN", 50.f);  // outside this firmware's [0, 10]
    other.set("GONE_PARAM", 1.f);
    RamParamStore other_store;
    core::ParamStorage(other, other_store).save();
    store.bytes = other_store.bytes;
    core::ParamLoadReport r = storage.load();
    EXPECT_EQ(r.status, Status::Loaded);
    EXPECT_EQ(r.unknown, 1);
    EXPECT_EQ(r.rejected, 1);
    expect_defaults();
}

TEST_F(Storage, FullOrFailingStoreReportsFailure) {
    store.cap = 20;
    EXPECT_FALSE(storage.save());
    store.cap = 8192;
    store.fail_writes = true;
    EXPECT_FALSE(storage.save());
}
