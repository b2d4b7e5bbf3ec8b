#include "firmware/core/console.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "shell_fixture.hpp"

namespace {

struct Echo {
    int runs = 0;
    std::string last;
    static bool run(void* ctx, const core::Args& args, core::Printer& out) {
        auto* self = static_cast<Echo*>(ctx);
        ++self->runs;
        self->last.clear();
        for (size_t k = 0; k < args.count; ++k) self->last += std::string(k ? " " : "") + args.word[k];
        out.print("ok\n");
        return true;
    }
};

const core::ParamDef kConsoleDefs[] = {
    {"POS_GAIN", core::ParamType::Float, 0.8f, 0.f, 20.f, "1/s", "position P gain"},
    {"POS_ACCEPT_RAD", core::ParamType::Float, 2.f, 0.1f, 50.f, "m", "acceptance radius"},
    {"TRK_SIG_VX", core::ParamType::Float, 1.f, 0.f, 10.f, "m/s", "velocity noise"},
};

struct ConsoleTest : ::testing::Test, ShellFixture {
    Echo echo;

    void SetUp() override {
        ASSERT_TRUE(console.add({"echo", "echo WORDS", &Echo::run, &echo}));
        ASSERT_TRUE(params.add(kConsoleDefs, 3));
        ASSERT_TRUE(core::add_builtin_commands(console, builtin));
    }
    std::string type(const std::string& text) { return type_text(text); }
};

}  // namespace

TEST_F(ConsoleTest, SplitsWordsAndHandlesLineEndings) {
    type("echo  a\tb   c\r\n");
    EXPECT_EQ(echo.last, "echo a b c");
    type("echo x\n");
    type("echo y\r");
    EXPECT_EQ(echo.runs, 3);
    type("ec");
    EXPECT_EQ(echo.runs, 3);  // incomplete line waits
    type("ho z\n");
    EXPECT_EQ(echo.last, "echo z");
    type("\r\n\n   \n");  // empty lines run nothing
    EXPECT_EQ(echo.runs, 4);
    EXPECT_EQ(console.errors(), 0u);
}

// CR LF (what terminals send) is one line end: each line runs once and is answered by one
// prompt, not followed by an empty line and a second prompt.
TEST_F(ConsoleTest, CrLfIsOneLineEnd) {
    EXPECT_EQ(type("echo a\r\necho b\r\n"), "ok\nnsh> ok\nnsh> ");
    EXPECT_EQ(echo.runs, 2);
}

TEST_F(ConsoleTest, UnknownCommandIsOneLineError) {
    std::string out = type("fly_to_mars now\n");
    EXPECT_NE(out.find("error: unknown command 'fly_to_mars'"), std::string::npos);
    EXPECT_EQ(console.errors(), 1u);
}

TEST_F(ConsoleTest, OverlongLineIsRejectedWhole) {
    std::string out = type(std::string(500, 'x') + "\necho after\n");
    EXPECT_NE(out.find("line longer than"), std::string::npos);
    EXPECT_EQ(echo.last, "echo after");
    EXPECT_EQ(console.errors(), 1u);
}

TEST_F(ConsoleTest, HelpListsCommands) {
    std::string out = type("help\n");
    for (const char* c : {"help", "echo", "param", "listener", "top", "can"}) {
        EXPECT_NE(out.find(c), std::string::npos) << c;
    }
}

TEST_F(ConsoleTest, ParamShowWithPattern) {
    std::string out = type("param show POS_*\n");
    EXPECT_NE(out.find("POS_GAIN"), std::string::npos);
    EXPECT_NE(out.find("POS_ACCEPT_RAD"), std::string::npos);
    EXPECT_EQ(out.find("TRK_SIG_VX"), std::string::npos);
    EXPECT_NE(out.find("2 of 3 parameters"), std::string::npos);
}

TEST_F(ConsoleTest, ParamSetRefusalsExplainThemselves) {
    EXPECT_NE(type("param set POS_GAIN 99\n").find("outside [0 .. 20] 1/s"), std::string::npos);
    EXPECT_NE(type("param set POS_GAIN abc\n").find("'abc' is not a number"), std::string::npos);
    EXPECT_NE(type("param set NOPE 1\n").find("unknown parameter 'NOPE'"), std::string::npos);
    EXPECT_NE(type("param set POS_GAIN\n").find("usage: param set NAME VALUE"), std::string::npos);
    EXPECT_NE(type("param frobnicate\n").find("unknown subcommand 'frobnicate'"), std::string::npos);
    EXPECT_EQ(console.errors(), 5u);
    EXPECT_FLOAT_EQ(params.get_float(params.find("POS_GAIN")), 0.8f);
    type("param set POS_GAIN 8\n");
    EXPECT_FLOAT_EQ(params.get_float(params.find("POS_GAIN")), 8.f);
}

TEST_F(ConsoleTest, ParamSaveLoadAndCorruptStore) {
    type("param set POS_GAIN 8\n");
    EXPECT_NE(type("param save\n").find("saved"), std::string::npos);
    type("param reset\n");
    EXPECT_NE(type("param load\n").find("loaded; 1 applied"), std::string::npos);
    EXPECT_FLOAT_EQ(params.get_float(params.find("POS_GAIN")), 8.f);
    store.bytes[store.bytes.size() - 1] ^= 0x40;
    EXPECT_NE(type("param load\n").find("CRC mismatch), defaults in use"), std::string::npos);
    EXPECT_FLOAT_EQ(params.get_float(params.find("POS_GAIN")), 0.8f);
}

TEST_F(ConsoleTest, ListenerErrors) {
    EXPECT_NE(type("listener nothing\n").find("unknown topic 'nothing'"), std::string::npos);
    EXPECT_NE(type("top bogus\n").find("unknown argument"), std::string::npos);
    EXPECT_NE(type("can\n").find("no CAN network"), std::string::npos);
}

TEST(ParseNumbers, FloatsAgreeWithStrtof) {
    const char* good[] = {"0", "1", "-1", "+2.5", "0.125", "1e3", "1.5E-3", ".5", "5.", "123456.789", "-0.0001"};
    for (const char* t : good) {
        float v = 0;
        ASSERT_TRUE(core::parse_float(t, v)) << t;
        EXPECT_FLOAT_EQ(v, std::strtof(t, nullptr)) << t;
    }
    const char* bad[] = {"", "-", ".", "e5", "1e", "1.2.3", "12a", "0x10", "inf", "nan", " 1", "1 "};
    for (const char* t : bad) {
        float v = 0;
        EXPECT_FALSE(core::parse_float(t, v)) << t;
    }
    int32_t i = 0;
    EXPECT_TRUE(core::parse_int("-42", i));
    EXPECT_EQ(i, -42);
    EXPECT_FALSE(core::parse_int("4.2", i));
    EXPECT_FALSE(core::parse_int("2147483648", i));
}

// Fuzz-style: random bytes, including control characters and huge lines, never crash the shell
// and every line ends in a prompt or an error.
TEST_F(ConsoleTest, RandomInputNeverCrashes) {
    std::mt19937 rng(1234);
    const char* words[] = {"param", "show", "set", "POS_GAIN", "listener", "top", "help", "can", "save", "load",
                           "reset", "*", "1e9", "-3", "\t", "\x01", "\xff"};
    for (int line = 0; line < 3000; ++line) {
        std::string text;
        int n = static_cast<int>(rng() % 14);
        for (int k = 0; k < n; ++k) {
            if (rng() % 4 == 0) {
                int len = static_cast<int>(rng() % 40);
                for (int c = 0; c < len; ++c) text += static_cast<char>(rng() % 256);
            } else {
                text += words[rng() % (sizeof(words) / sizeof(words[0]))];
            }
            text += ' ';
        }
        if (rng() % 50 == 0) text += std::string(rng() % 400, 'A');
        text += (rng() % 2) ? "\n" : "\r\n";
        type(text);
    }
    // The storm had both kinds of line, and every line was judged one way or the other.
    EXPECT_GT(console.lines_run(), 0u);
    EXPECT_GT(console.errors(), 0u);
    // Whatever it typed, no parameter was taken outside its range ("param set POS_GAIN 1e9").
    for (size_t k = 0; k < params.size(); ++k) {
        const core::ParamHandle h = params.at(k);
        EXPECT_GE(params.get_float(h), params.def(h).min_value) << params.def(h).name;
        EXPECT_LE(params.get_float(h), params.def(h).max_value) << params.def(h).name;
    }
    // And the shell is not left in a broken state: a clean line afterwards runs as typed.
    EXPECT_EQ(type("echo after the storm\n"), "ok\nnsh> ");
    EXPECT_EQ(echo.last, "echo after the storm");
    EXPECT_NE(type("param set POS_GAIN 2.5\n").find("POS_GAIN"), std::string::npos);
    EXPECT_FLOAT_EQ(params.get_float(params.find("POS_GAIN")), 2.5f);
}

// `param reset NAME` resets that parameter and no other (the bare `param reset` resets all).
TEST_F(ConsoleTest, ParamResetNameResetsOnlyThatOne) {
    type("param set POS_GAIN 3\n");
    type("param set POS_ACCEPT_RAD 5\n");
    const std::string out = type("param reset POS_GAIN\n");
    EXPECT_NE(out.find("POS_GAIN"), std::string::npos) << out;
    EXPECT_FLOAT_EQ(params.get_float(params.find("POS_GAIN")), 0.8f);
    EXPECT_FLOAT_EQ(params.get_float(params.find("POS_ACCEPT_RAD")), 5.f);
    EXPECT_NE(type("param reset NOPE\n").find("NOPE"), std::string::npos);
    EXPECT_FLOAT_EQ(params.get_float(params.find("POS_ACCEPT_RAD")), 5.f);
}
