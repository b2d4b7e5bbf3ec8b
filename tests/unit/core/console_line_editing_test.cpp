// The console's line discipline: editing keys, ignored control bytes, comments, the word and
// line limits at their boundaries, the command table's refusals, and a UART that takes less
// than it is given.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fakes.hpp"
#include "firmware/core/console.hpp"

namespace {

struct Words {
    int runs = 0;
    std::vector<std::string> last;
    static bool run(void* ctx, const core::Args& args, core::Printer& out) {
        auto* self = static_cast<Words*>(ctx);
        ++self->runs;
        self->last.assign(args.word, args.word + args.count);
        out.print("ran\n");
        return true;
    }
    static bool refuse(void*, const core::Args&, core::Printer& out) {
        out.print("usage: no\n");
        return false;
    }
};

struct ConsoleLines : ::testing::Test {
    FakeSerial serial;
    core::SerialPrinter printer{serial};
    core::Console console{serial, printer};
    Words words;
    void SetUp() override {
        ASSERT_TRUE(console.add({"w", "w WORDS: records its words", &Words::run, &words}));
        ASSERT_TRUE(console.add({"no", "no: always refuses", &Words::refuse, nullptr}));
    }
    std::string type(const std::string& text) {
        serial.output.clear();
        serial.input += text;
        console.poll();
        return serial.output;
    }
};

// A UART that accepts at most `per_call` bytes a write() (0: a transmit buffer that stays full).
struct SlowSerial : hal::Serial {
    size_t per_call = 3;
    size_t calls = 0;
    std::string output;
    size_t read(uint8_t*, size_t) override { return 0; }
    size_t write(const uint8_t* src, size_t len) override {
        ++calls;
        size_t n = len < per_call ? len : per_call;
        output.append(reinterpret_cast<const char*>(src), n);
        return n;
    }
};

}  // namespace

TEST_F(ConsoleLines, BackspaceAndDeleteEraseThePreviousCharacter) {
    type("w abx\bc\n");
    EXPECT_EQ(words.last, (std::vector<std::string>{"w", "abc"}));
    type("w xy\x7f\x7fz\n");
    EXPECT_EQ(words.last, (std::vector<std::string>{"w", "z"}));
    // On an empty line there is nothing to erase: the key does nothing.
    type("\b\b\x7fw q\n");
    EXPECT_EQ(words.last, (std::vector<std::string>{"w", "q"}));
    EXPECT_EQ(words.runs, 3);
    EXPECT_EQ(console.errors(), 0u);
}

TEST_F(ConsoleLines, ControlBytesOtherThanTabAreDropped) {
    type("w\x01\x1b a\x07\tb\n");
    EXPECT_EQ(words.last, (std::vector<std::string>{"w", "a", "b"}));
}

TEST_F(ConsoleLines, HashStartsACommentToTheEndOfTheLine) {
    type("w a # b c\n");
    EXPECT_EQ(words.last, (std::vector<std::string>{"w", "a"}));
    const uint32_t lines = console.lines_run();
    EXPECT_EQ(type("   # a comment line runs nothing\n"), "nsh> ");
    EXPECT_EQ(console.lines_run(), lines);
    EXPECT_EQ(words.runs, 1);
}

TEST_F(ConsoleLines, TwelveWordsRunThirteenAreRefused) {
    type("w 2 3 4 5 6 7 8 9 10 11 12\n");
    EXPECT_EQ(words.runs, 1);
    EXPECT_EQ(words.last.size(), 12u);
    EXPECT_EQ(words.last[11], "12");
    EXPECT_EQ(type("w 2 3 4 5 6 7 8 9 10 11 12 13\n"), "error: more than 12 words\nnsh> ");
    EXPECT_EQ(words.runs, 1);
    EXPECT_EQ(console.errors(), 1u);
}

// kMaxLine (160) characters are a line; one more and the whole line is refused.
TEST_F(ConsoleLines, LongestLineRunsOneMoreCharacterIsRefused) {
    const std::string longest = "w " + std::string(core::Console::kMaxLine - 2, 'x');
    ASSERT_EQ(longest.size(), 160u);
    type(longest + "\n");
    ASSERT_EQ(words.runs, 1);
    EXPECT_EQ(words.last[1].size(), 158u);
    EXPECT_EQ(type(longest + "y\n"), "error: line longer than 160 characters, ignored\nnsh> ");
    EXPECT_EQ(words.runs, 1);
    EXPECT_EQ(console.errors(), 1u);
}

TEST_F(ConsoleLines, ExecuteRunsALineAsIfTypedAndRefusesOverlongOnes) {
    serial.output.clear();
    console.execute("w from a script # not this");
    EXPECT_EQ(words.last, (std::vector<std::string>{"w", "from", "a", "script"}));
    EXPECT_EQ(serial.output, "ran\n");  // no prompt: nobody is typing
    console.execute(("w " + std::string(200, 'x')).c_str());
    EXPECT_EQ(words.runs, 1);
    EXPECT_EQ(console.errors(), 1u);
    EXPECT_NE(serial.output.find("error: line longer than 160 characters, ignored\n"), std::string::npos);
}

TEST_F(ConsoleLines, ACommandThatRefusesCountsAnError) {
    EXPECT_EQ(type("no thanks\n"), "usage: no\nnsh> ");
    EXPECT_EQ(console.errors(), 1u);
    EXPECT_EQ(console.lines_run(), 1u);
}

TEST_F(ConsoleLines, HelpListsEveryCommandWithItsUsageInTableOrder) {
    console.set_prompt("> ");
    EXPECT_EQ(type("help\n"),
              "help       list commands\n"
              "w          w WORDS: records its words\n"
              "no         no: always refuses\n"
              "> ");
}

TEST_F(ConsoleLines, CommandTableRefusesDuplicatesIncompleteRowsAndOverflow) {
    EXPECT_FALSE(console.add({"w", "again", &Words::run, &words}));
    EXPECT_FALSE(console.add({nullptr, "no name", &Words::run, &words}));
    EXPECT_FALSE(console.add({"x", "no function", nullptr, nullptr}));
    static char names[core::Console::kMaxCommands][8];
    size_t added = 2;  // w and no
    for (size_t k = 0; k < core::Console::kMaxCommands; ++k) {
        std::snprintf(names[k], sizeof(names[k]), "c%zu", k);
        if (console.add({names[k], "", &Words::run, &words})) ++added;
    }
    EXPECT_EQ(added, core::Console::kMaxCommands);
    // The last accepted one runs; the first refused one is unknown.
    type(std::string(names[core::Console::kMaxCommands - 3]) + "\n");
    EXPECT_EQ(words.runs, 1);
    EXPECT_EQ(type(std::string(names[core::Console::kMaxCommands - 2]) + "\n"),
              "error: unknown command '" + std::string(names[core::Console::kMaxCommands - 2]) +
                  "' (type 'help')\nnsh> ");
}

// A write() that takes 3 bytes at a time still delivers the whole line; one that takes nothing
// is given up after a bounded number of attempts instead of stalling the caller.
TEST(SerialPrinter, RetriesPartialWritesAndGivesUpOnAFullBuffer) {
    SlowSerial serial;
    core::SerialPrinter out(serial);
    out.print("0123456789");
    EXPECT_EQ(serial.output, "0123456789");
    EXPECT_EQ(serial.calls, 4u);  // 3 + 3 + 3 + 1
    serial.per_call = 0;
    serial.calls = 0;
    out.print("lost");
    EXPECT_EQ(serial.output, "0123456789");
    EXPECT_EQ(serial.calls, 64u);
}

TEST(ParseNumbers, ManyDigitsRoundLikeStrtof) {
    const char* texts[] = {"12345678901234567890123", "0.12345678901234567890123", "98765432109876543210.5",
                           "1.5e+2", "2.5E-3", "-0.0", "0e99", "000000000000000000000000042"};
    for (const char* t : texts) {
        float v = -1.f;
        ASSERT_TRUE(core::parse_float(t, v)) << t;
        EXPECT_FLOAT_EQ(v, std::strtof(t, nullptr)) << t;
    }
}

TEST(ParseNumbers, FloatsBeyondFloatRangeAreRefused) {
    for (const char* t : {"1e39", "-1e39", "3.5e38", "1e99999", "1e+", "1e-"}) {
        float v = 7.f;
        EXPECT_FALSE(core::parse_float(t, v)) << t;
        EXPECT_EQ(v, 7.f) << t;  // untouched
    }
    float v = 0.f;
    EXPECT_TRUE(core::parse_float("3.4e38", v));
    EXPECT_FLOAT_EQ(v, std::strtof("3.4e38", nullptr));
    EXPECT_FALSE(core::parse_float(nullptr, v));
}

TEST(ParseNumbers, IntegersTakeCLiteralsWithinInt32) {
    int32_t i = 0;
    EXPECT_TRUE(core::parse_int("0x7f", i));
    EXPECT_EQ(i, 127);
    EXPECT_TRUE(core::parse_int("-2147483648", i));
    EXPECT_EQ(i, INT32_MIN);
    EXPECT_TRUE(core::parse_int("2147483647", i));
    EXPECT_EQ(i, INT32_MAX);
    i = 5;
    for (const char* t : {"-2147483649", "", "12abc", "abc", "1 "}) {
        EXPECT_FALSE(core::parse_int(t, i)) << t;
        EXPECT_EQ(i, 5) << t;
    }
    EXPECT_FALSE(core::parse_int(nullptr, i));
}
