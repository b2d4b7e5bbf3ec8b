#include "boards/common/flushing_sink.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "firmware/core/ulog_writer.hpp"

namespace {

// A host file as the semihosting writer sees it: the bytes of each call, and a switch that
// makes the next calls fail.
struct FakeFile {
    std::vector<std::string> writes;
    bool fail = false;

    static bool write(void* context, const uint8_t* data, size_t n) {
        FakeFile& f = *static_cast<FakeFile*>(context);
        if (f.fail) return false;
        f.writes.emplace_back(reinterpret_cast<const char*>(data), n);
        return true;
    }
    std::string bytes() const {
        std::string all;
        for (const std::string& w : writes) all += w;
        return all;
    }
};

TEST(FlushingSink, WritesOneCallPerFullBufferAndTheRestOnFlush) {
    boards::FlushingBuffer<8> sink;
    FakeFile file;
    sink.open(&FakeFile::write, &file);
    ASSERT_TRUE(sink.reserve(5));
    sink.put("01234", 5);
    EXPECT_TRUE(file.writes.empty()) << "nothing goes out before the buffer is full";
    ASSERT_TRUE(sink.reserve(100)) << "a message larger than the buffer passes through it";
    sink.put("abcdefghij", 10);
    ASSERT_EQ(file.writes.size(), 1u);
    EXPECT_EQ(file.writes[0], "01234abc");
    EXPECT_TRUE(sink.flush());
    EXPECT_TRUE(sink.flush()) << "an empty buffer makes no call";
    ASSERT_EQ(file.writes.size(), 2u);
    EXPECT_EQ(file.writes[1], "defghij");
    EXPECT_EQ(sink.bytes(), 15u);
    EXPECT_EQ(sink.writes(), 2u);
}

TEST(FlushingSink, RefusesEverythingOnceAWriteFailed) {
    boards::FlushingBuffer<4> sink;
    EXPECT_FALSE(sink.reserve(1)) << "no writer yet";
    FakeFile file;
    sink.open(&FakeFile::write, &file);
    sink.put("ab", 2);
    file.fail = true;
    sink.put("cdef", 4);  // fills the buffer: its write fails
    EXPECT_TRUE(sink.failed());
    EXPECT_FALSE(sink.reserve(1));
    file.fail = false;
    sink.put("gh", 2);
    EXPECT_FALSE(sink.close());
    EXPECT_TRUE(file.writes.empty()) << "no gap: nothing after the failed write reaches the file";
    sink.open(&FakeFile::write, &file);
    EXPECT_TRUE(sink.reserve(1)) << "open() starts again";
    EXPECT_EQ(sink.bytes(), 0u);
}

// ULog messages through a 16-byte buffer arrive as the same bytes as in a ring that holds them
// all, each one whole, with none refused.
TEST(FlushingSink, UlogMessagesPassThroughASmallBufferUnchanged) {
    boards::FlushingBuffer<16> sink;
    core::ByteRing<4096> ring;
    FakeFile file;
    sink.open(&FakeFile::write, &file);
    for (core::ByteSink* s : {static_cast<core::ByteSink*>(&sink), static_cast<core::ByteSink*>(&ring)}) {
        ASSERT_TRUE(core::ulog::write_header(*s, 1234));
        ASSERT_TRUE(core::ulog::write_info(*s, "sys_name", "a name longer than the buffer itself"));
        ASSERT_TRUE(core::ulog::write_param_float(*s, "POS_ACCEPT_RAD", 2.5f));
        ASSERT_TRUE(core::ulog::write_log(*s, core::ulog::LogLevel::Info, 99, "mission: started"));
    }
    ASSERT_TRUE(sink.close());
    std::string want(ring.size(), '\0');
    ring.read(reinterpret_cast<uint8_t*>(want.data()), want.size());
    EXPECT_EQ(file.bytes(), want);
    EXPECT_EQ(sink.bytes(), want.size());
    EXPECT_EQ(sink.writes(), (want.size() + 15) / 16);
}

}  // namespace
