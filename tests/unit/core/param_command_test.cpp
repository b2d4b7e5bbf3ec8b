// The console's `param` command end to end: integer parameters, every refusal with its reason,
// resets, a store that cannot be written, and each kind of corrupt store falling back to the
// defaults with the reason printed.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "shell_fixture.hpp"

namespace {

const core::ParamDef kCommandDefs[] = {
    {"POS_GAIN", core::ParamType::Float, 0.8f, 0.f, 20.f, "1/s", "position P gain"},
    {"POS_ACCEPT_RAD", core::ParamType::Float, 2.f, 0.1f, 50.f, "m", "acceptance radius"},
    {"CAN_NODE_ID", core::ParamType::Int32, 10.f, 1.f, 127.f, "", "Cyphal node-ID"},
};

struct ParamCommand : ::testing::Test, ShellFixture {
    void SetUp() override {
        ASSERT_TRUE(params.add(kCommandDefs, 3));
        ASSERT_TRUE(core::add_builtin_commands(console, builtin));
        console.set_prompt("");
    }
    std::string type(const std::string& line) { return type_text(line + "\n"); }
    float gain() const { return params.get_float(params.find("POS_GAIN")); }
    int32_t node_id() const { return params.get_int(params.find("CAN_NODE_ID")); }
    void expect_defaults() const {
        EXPECT_FLOAT_EQ(gain(), 0.8f);
        EXPECT_FLOAT_EQ(params.get_float(params.find("POS_ACCEPT_RAD")), 2.f);
        EXPECT_EQ(node_id(), 10);
    }
    // Changes two values and saves them, so a load has something to apply or to refuse.
    void save_changes() {
        type("param set POS_GAIN 8");
        type("param set CAN_NODE_ID 42");
        ASSERT_EQ(type("param save"), "parameters saved\n");
        type("param reset");
    }
};

}  // namespace

TEST_F(ParamCommand, WithoutSubcommandPrintsUsageAndCountsAnError) {
    EXPECT_EQ(type("param"), "usage: param show [PATTERN*] | set NAME VALUE | reset [NAME] | save | load\n");
    EXPECT_EQ(console.errors(), 1u);
}

// Integer rows print as integers, with their range; a changed value is marked with '*'.
TEST_F(ParamCommand, ShowPrintsIntegerRowsAndMarksChangedValues) {
    EXPECT_EQ(type("param show CAN_*"),
              "  CAN_NODE_ID      = 10         [1 .. 127] : Cyphal node-ID\n"
              "1 of 3 parameters ('*' marks a changed value)\n");
    EXPECT_EQ(type("param set CAN_NODE_ID 42"), "* CAN_NODE_ID      = 42         [1 .. 127] : Cyphal node-ID\n");
    EXPECT_EQ(type("param show POS_G*"),
              "  POS_GAIN         = 0.8        [0 .. 20] 1/s: position P gain\n"
              "1 of 3 parameters ('*' marks a changed value)\n");
    EXPECT_NE(type("param show").find("3 of 3 parameters"), std::string::npos);
    EXPECT_NE(type("param show *_ID").find("1 of 3 parameters"), std::string::npos);
    EXPECT_EQ(console.errors(), 0u);
}

TEST_F(ParamCommand, IntegerRefusalsSayWhyAndKeepTheValue) {
    EXPECT_EQ(type("param set CAN_NODE_ID 1.5"), "param: CAN_NODE_ID is an integer, '1.5' is not\n");
    EXPECT_EQ(type("param set CAN_NODE_ID 128"), "param: CAN_NODE_ID = 128 refused: outside [1 .. 127] \n");
    EXPECT_EQ(type("param set CAN_NODE_ID 0"), "param: CAN_NODE_ID = 0 refused: outside [1 .. 127] \n");
    // Too large for int32 but a whole number: out of range, not "not an integer".
    EXPECT_EQ(type("param set CAN_NODE_ID 3000000000"),
              "param: CAN_NODE_ID = 3000000000 refused: outside [1 .. 127] \n");
    EXPECT_EQ(type("param set CAN_NODE_ID twelve"), "param: 'twelve' is not a number\n");
    EXPECT_EQ(console.errors(), 5u);
    EXPECT_EQ(node_id(), 10);
    // The integer parser takes C literals: 0x7f is 127, the top of the range.
    EXPECT_NE(type("param set CAN_NODE_ID 0x7f").find("= 127"), std::string::npos);
    EXPECT_EQ(node_id(), 127);
    EXPECT_EQ(console.errors(), 5u);
}

TEST_F(ParamCommand, ResetWithoutNameRestoresEveryDefault) {
    type("param set POS_GAIN 3");
    type("param set POS_ACCEPT_RAD 5");
    type("param set CAN_NODE_ID 99");
    EXPECT_EQ(type("param reset"), "all parameters reset to defaults\n");
    expect_defaults();
    EXPECT_EQ(type("param reset NOPE"), "param: unknown parameter 'NOPE' (try 'param show')\n");
    EXPECT_EQ(console.errors(), 1u);
}

TEST_F(ParamCommand, SaveToAFailingStoreIsReportedAsAnError) {
    store.fail_writes = true;
    EXPECT_EQ(type("param save"), "param: save failed (store too small or write error)\n");
    EXPECT_EQ(console.errors(), 1u);
    EXPECT_TRUE(store.bytes.empty());
    // A store too small for the records: refused before anything is written.
    store.fail_writes = false;
    type("param set POS_GAIN 3");
    store.cap = 12 + 19;  // header and one record need 12 + 20 bytes
    EXPECT_EQ(type("param save"), "param: save failed (store too small or write error)\n");
    EXPECT_TRUE(store.bytes.empty());
    store.cap = 12 + 20;
    EXPECT_EQ(type("param save"), "parameters saved\n");
    EXPECT_EQ(store.bytes.size(), 32u);
}

TEST_F(ParamCommand, LoadAppliesSavedValuesAndEmptyStoreKeepsDefaults) {
    EXPECT_EQ(type("param load"), "param load: store empty, defaults in use; 0 applied, 0 unknown, 0 out of range\n");
    EXPECT_EQ(console.errors(), 0u);  // an empty store is no error: a new vehicle has one
    save_changes();
    expect_defaults();
    EXPECT_EQ(type("param load"), "param load: loaded; 2 applied, 0 unknown, 0 out of range\n");
    EXPECT_FLOAT_EQ(gain(), 8.f);
    EXPECT_EQ(node_id(), 42);
}

// Each corruption names itself and leaves the whole table at its defaults, never half-applied.
TEST_F(ParamCommand, CorruptStoreFallsBackToDefaultsAndSaysWhy) {
    save_changes();
    const std::vector<uint8_t> good = store.bytes;
    struct Case {
        const char* what;
        void (*corrupt)(std::vector<uint8_t>&);
        const char* reason;
    };
    const Case cases[] = {
        {"magic", [](std::vector<uint8_t>& b) { b[0] ^= 0x01; }, "store corrupt (bad magic), defaults in use"},
        {"version", [](std::vector<uint8_t>& b) { b[4] = 2; }, "store has another format version, defaults in use"},
        {"header cut", [](std::vector<uint8_t>& b) { b.resize(11); }, "store truncated, defaults in use"},
        {"record cut", [](std::vector<uint8_t>& b) { b.resize(b.size() - 1); }, "store truncated, defaults in use"},
        {"count", [](std::vector<uint8_t>& b) { b[6] = 3; }, "store truncated, defaults in use"},
        {"value", [](std::vector<uint8_t>& b) { b[12 + 16] ^= 0x80; }, "store corrupt (CRC mismatch), defaults in use"},
    };
    uint32_t errors = console.errors();
    for (const Case& c : cases) {
        store.bytes = good;
        c.corrupt(store.bytes);
        type("param set POS_ACCEPT_RAD 7");  // a value that must not survive a failed load
        EXPECT_EQ(type("param load"), std::string("param load: ") + c.reason + "; 0 applied, 0 unknown, 0 out of range\n")
            << c.what;
        expect_defaults();
        EXPECT_EQ(console.errors(), ++errors) << c.what;
    }
}

// A store written by a firmware with another table: unknown names and values outside today's
// range are skipped and counted, the rest applied.
TEST_F(ParamCommand, LoadSkipsUnknownNamesAndOutOfRangeValues) {
    const core::ParamDef other_defs[] = {
        {"POS_GAIN", core::ParamType::Float, 0.8f, 0.f, 100.f, "1/s", ""},
        {"CAN_NODE_ID", core::ParamType::Int32, 10.f, 1.f, 127.f, "", ""},
        {"GONE_PARAM", core::ParamType::Float, 0.f, 0.f, 1.f, "", ""},
    };
    core::ParamRegistry other;
    ASSERT_TRUE(other.add(other_defs, 3));
    ASSERT_EQ(other.set("POS_GAIN", 50.f), core::ParamSetResult::Ok);  // outside this table's [0, 20]
    ASSERT_EQ(other.set("CAN_NODE_ID", 77.f), core::ParamSetResult::Ok);
    ASSERT_EQ(other.set("GONE_PARAM", 1.f), core::ParamSetResult::Ok);
    ASSERT_TRUE(core::ParamStorage(other, store).save());
    EXPECT_EQ(type("param load"), "param load: loaded; 1 applied, 1 unknown, 1 out of range\n");
    EXPECT_FLOAT_EQ(gain(), 0.8f);
    EXPECT_EQ(node_id(), 77);
}
