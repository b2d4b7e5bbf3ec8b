#include <gtest/gtest.h>

#include <cstring>
#include <deque>
#include <string>

#include "drivers/slcan/slcan_bus.hpp"
#include "drivers/slcan/slcan_codec.hpp"

using slcan::DecodeResult;

namespace {
std::string encode(const hal::CanFrame& f) {
    char buf[64];
    const size_t n = slcan::encode_frame(f, buf, sizeof buf);
    return std::string(buf, n);
}
DecodeResult decode(const std::string& s, hal::CanFrame& f) { return slcan::decode_frame(s.data(), s.size(), f); }
hal::CanFrame make(uint32_t id, bool ext, std::initializer_list<uint8_t> data) {
    hal::CanFrame f;
    f.id = id;
    f.flags = ext ? hal::CanFrame::kExtendedFlag : 0u;
    f.len = static_cast<uint8_t>(data.size());
    size_t i = 0;
    for (uint8_t b : data) f.data[i++] = b;
    return f;
}
}  // namespace

TEST(SlcanCodec, GoldenLines) {
    // The heartbeat frame of can-formats.md, 107D552A#7B000000000000E3, as SLCAN.
    EXPECT_EQ(encode(make(0x107D552A, true, {0x7B, 0, 0, 0, 0, 0, 0, 0xE3})), "T107D552A87B000000000000E3\r");
    EXPECT_EQ(encode(make(0x123, false, {0x11, 0x22})), "t12321122\r");
    EXPECT_EQ(encode(make(0x7FF, false, {})), "t7FF0\r");
    EXPECT_EQ(encode(make(0x1FFFFFFF, true, {0xAB})), "T1FFFFFFF1AB\r");
    hal::CanFrame rtr = make(0x123, false, {});
    rtr.flags |= hal::CanFrame::kRemoteFlag;
    rtr.len = 2;
    EXPECT_EQ(encode(rtr), "r1232\r");
    rtr.flags |= hal::CanFrame::kExtendedFlag;
    EXPECT_EQ(encode(rtr), "R000001232\r");
    hal::CanFrame err;
    err.flags = hal::CanFrame::kErrorFlag;
    EXPECT_EQ(encode(err), "");  // no SLCAN form
    char tiny[5];
    EXPECT_EQ(slcan::encode_frame(make(0x123, false, {1}), tiny, sizeof tiny), 0u);
}

TEST(SlcanCodec, DecodesGoldenLinesAndRoundTrips) {
    hal::CanFrame f;
    ASSERT_EQ(decode("T107D552A87B000000000000E3\r", f), DecodeResult::Ok);
    EXPECT_TRUE(f.extended());
    EXPECT_EQ(f.id, 0x107D552Au);
    EXPECT_EQ(f.len, 8);
    EXPECT_EQ(f.data[0], 0x7B);
    EXPECT_EQ(f.data[7], 0xE3);
    ASSERT_EQ(decode("t12321122", f), DecodeResult::Ok);  // terminator optional
    EXPECT_FALSE(f.extended());
    EXPECT_EQ(f.id, 0x123u);
    EXPECT_EQ(f.data[1], 0x22);
    ASSERT_EQ(decode("t123211ab", f), DecodeResult::Ok);  // lower-case hex
    EXPECT_EQ(f.data[1], 0xAB);
    ASSERT_EQ(decode("R000001232\r", f), DecodeResult::Ok);
    EXPECT_TRUE(f.remote());
    EXPECT_EQ(f.len, 2);
    ASSERT_EQ(decode("t123211221A2B\r", f), DecodeResult::Ok);  // with a Z1 time stamp
    EXPECT_EQ(f.len, 2);
    for (uint32_t id : {0u, 0x7FFu, 0x123u}) {
        for (uint8_t len = 0; len <= 8; ++len) {
            hal::CanFrame in = make(id, false, {});
            in.len = len;
            for (uint8_t i = 0; i < len; ++i) in.data[i] = static_cast<uint8_t>(0x11 * i + id);
            hal::CanFrame out;
            ASSERT_EQ(decode(encode(in), out), DecodeResult::Ok);
            EXPECT_EQ(out.id, in.id);
            EXPECT_EQ(out.len, in.len);
            EXPECT_EQ(std::memcmp(out.data, in.data, len), 0);
        }
    }
}

TEST(SlcanCodec, BadInputsGiveReasons) {
    hal::CanFrame f = make(0x55, false, {9});
    const hal::CanFrame before = f;
    EXPECT_EQ(decode("", f), DecodeResult::Empty);
    EXPECT_EQ(decode("\r", f), DecodeResult::Empty);
    EXPECT_EQ(decode("S8\r", f), DecodeResult::NotAFrame);
    EXPECT_EQ(decode("V\r", f), DecodeResult::NotAFrame);
    EXPECT_EQ(decode("t12", f), DecodeResult::BadIdentifier);
    EXPECT_EQ(decode("tG230", f), DecodeResult::BadIdentifier);
    EXPECT_EQ(decode("T107D552", f), DecodeResult::BadIdentifier);
    EXPECT_EQ(decode("t8000", f), DecodeResult::IdOutOfRange);
    EXPECT_EQ(decode("T200000000", f), DecodeResult::IdOutOfRange);
    EXPECT_EQ(decode("t123", f), DecodeResult::BadLength);
    EXPECT_EQ(decode("t1239", f), DecodeResult::BadLength);
    EXPECT_EQ(decode("t123X", f), DecodeResult::BadLength);
    EXPECT_EQ(decode("t1232112", f), DecodeResult::BadData);
    EXPECT_EQ(decode("t12321Z22", f), DecodeResult::BadData);
    EXPECT_EQ(decode("t12321122AB", f), DecodeResult::TrailingGarbage);
    EXPECT_EQ(decode("t1232112212345", f), DecodeResult::TrailingGarbage);
    EXPECT_EQ(decode("t12321122GGGG", f), DecodeResult::TrailingGarbage);
    // A refused line leaves the output untouched.
    EXPECT_EQ(f.id, before.id);
    EXPECT_EQ(f.data[0], 9);
}

TEST(SlcanLineAssembler, SplitsOnCrSkipsLfAndDiscardsOverlongLines) {
    slcan::LineAssembler a;
    std::vector<std::string> lines;
    const std::string stream = std::string("t1230\r\nT0000000000\r") + std::string(40, 'x') + "\rt7FF0\r\a";
    for (char c : stream) {
        if (a.push(static_cast<uint8_t>(c))) lines.emplace_back(a.line(), a.length());
    }
    ASSERT_EQ(lines.size(), 4u);
    EXPECT_EQ(lines[0], "t1230");
    EXPECT_EQ(lines[1], "T0000000000");
    EXPECT_EQ(lines[2], "t7FF0");
    EXPECT_EQ(lines[3], "");  // the BEL error reply
    EXPECT_EQ(a.overlong_lines(), 1u);
}

namespace {
// Two byte pipes: what one side writes the other reads; the write side may be throttled.
struct Pipe {
    std::deque<uint8_t> bytes;
};
class PipeSerial : public hal::Serial {
public:
    PipeSerial(Pipe& in, Pipe& out) : in_(in), out_(out) {}
    size_t read(uint8_t* dst, size_t max_len) override {
        size_t n = 0;
        while (n < max_len && !in_.bytes.empty()) {
            dst[n++] = in_.bytes.front();
            in_.bytes.pop_front();
        }
        return n;
    }
    size_t write(const uint8_t* src, size_t len) override {
        const size_t n = len < budget ? len : budget;
        for (size_t i = 0; i < n; ++i) out_.bytes.push_back(src[i]);
        budget -= n;
        return n;
    }
    size_t budget = 1u << 30;

private:
    Pipe& in_;
    Pipe& out_;
};
}  // namespace

TEST(SlcanBus, FramesCrossALinkWholeEvenWhenTheUartIsSlow) {
    Pipe ab, ba;
    PipeSerial sa(ba, ab), sb(ab, ba);
    slcan::SlcanBus a(sa), b(sb);
    sa.budget = 10;  // the UART takes 10 bytes now, the rest later
    ASSERT_TRUE(a.send(make(0x107D552A, true, {0x7B, 0, 0, 0, 0, 0, 0, 0xE3})));
    hal::CanFrame f;
    EXPECT_FALSE(b.receive(f));  // only part of the line has arrived
    sa.budget = 1000;
    a.flush();
    ASSERT_TRUE(b.receive(f));
    EXPECT_EQ(f.id, 0x107D552Au);
    EXPECT_EQ(f.data[7], 0xE3);
    // A full transmit buffer refuses whole frames.
    sa.budget = 0;
    size_t accepted = 0;
    while (a.send(make(0x1, true, {1, 2, 3, 4, 5, 6, 7, 8}))) ++accepted;
    EXPECT_EQ(accepted, slcan::SlcanBus::kTxBufferSize / 27);  // 27 characters a line
    EXPECT_EQ(a.counters().tx_dropped, 1u);
    sa.budget = 100000;
    a.flush();
    size_t got = 0;
    while (b.receive(f)) ++got;
    EXPECT_EQ(got, accepted);
    EXPECT_EQ(b.bad_lines(), 0u);
    // Garbage and replies on the line are skipped and counted.
    for (char c : std::string("\azz\rS8\rt1230\r")) ab.bytes.push_back(static_cast<uint8_t>(c));
    ASSERT_TRUE(b.receive(f));
    EXPECT_EQ(f.id, 0x123u);
    EXPECT_EQ(b.bad_lines(), 0u);
    EXPECT_EQ(b.other_lines(), 3u);  // BEL, "zz" (not a frame), S8
}
