#include <gtest/gtest.h>

#include <vector>

#include "drivers/cyphal/frame_parser.hpp"
#include "drivers/cyphal/rx_session.hpp"
#include "drivers/cyphal/transfer.hpp"

using namespace cyphal;

namespace {
constexpr uint64_t kTimeout = 2000000;

std::vector<hal::CanFrame> make_transfer(size_t size, uint8_t tid, uint64_t t_us, uint8_t seed = 1) {
    std::vector<uint8_t> payload(size);
    for (size_t i = 0; i < size; ++i) payload[i] = static_cast<uint8_t>(seed + i * 13);
    hal::CanFrame f[16];
    const size_t n = split_transfer(encode_message_id(Priority::Nominal, 1100, 20), tid, payload.data(), size, t_us, f, 16);
    return std::vector<hal::CanFrame>(f, f + n);
}

struct Harness {
    uint8_t buffer[64 + 2];
    RxSession session;
    ErrorCounters errors;
    int completed = 0;
    explicit Harness(size_t extent = 64) { session.init(buffer, extent, 20); }
    bool feed(const hal::CanFrame& frame) {
        RxFrame rx;
        Error why;
        EXPECT_TRUE(parse_frame(frame, rx, why));
        const bool done = session.accept(rx, kTimeout, errors);
        completed += done ? 1 : 0;
        return done;
    }
    void feed_all(const std::vector<hal::CanFrame>& frames) {
        for (const auto& f : frames) feed(f);
    }
};
}  // namespace

TEST(CyphalRxSession, ReassemblesMultiFrameIntact) {
    Harness h;
    auto frames = make_transfer(40, 9, 1000);
    for (size_t i = 0; i + 1 < frames.size(); ++i) EXPECT_FALSE(h.feed(frames[i]));
    ASSERT_TRUE(h.feed(frames.back()));
    ASSERT_EQ(h.session.size(), 40u);
    for (size_t i = 0; i < 40; ++i) EXPECT_EQ(h.session.payload()[i], static_cast<uint8_t>(1 + i * 13));
    EXPECT_EQ(h.session.transfer_id(), 9);
    EXPECT_EQ(h.session.start_timestamp_us(), 1000u);
}

TEST(CyphalRxSession, LostMiddleFrameIsBadToggleThenMissedStart) {
    Harness h;
    auto frames = make_transfer(30, 1, 0);  // 5 frames
    ASSERT_EQ(frames.size(), 5u);
    frames.erase(frames.begin() + 2);
    h.feed_all(frames);
    EXPECT_EQ(h.completed, 0);
    EXPECT_EQ(h.errors[Error::BadToggle], 1u);
    EXPECT_EQ(h.errors[Error::MissedStart], 1u);  // the last frame, after the abort
    EXPECT_EQ(h.errors.abandoned_transfers(), 1u);
}

TEST(CyphalRxSession, TwoLostFramesKeepToggleButFailCrc) {
    Harness h;
    auto frames = make_transfer(30, 1, 0);
    frames.erase(frames.begin() + 1, frames.begin() + 3);
    h.feed_all(frames);
    EXPECT_EQ(h.completed, 0);
    EXPECT_EQ(h.errors[Error::BadCrc], 1u);
}

TEST(CyphalRxSession, LostLastFrameCountedWhenNextTransferStarts) {
    Harness h;
    auto a = make_transfer(20, 1, 0);
    a.pop_back();
    h.feed_all(a);
    h.feed_all(make_transfer(20, 2, 1000));
    EXPECT_EQ(h.completed, 1);
    EXPECT_EQ(h.errors[Error::Interrupted], 1u);
}

TEST(CyphalRxSession, LostFirstFrameGivesMissedStartPerFrame) {
    Harness h;
    auto a = make_transfer(20, 4, 0);  // 4 frames
    a.erase(a.begin());
    h.feed_all(a);
    EXPECT_EQ(h.errors[Error::MissedStart], 3u);
    EXPECT_EQ(h.completed, 0);
}

TEST(CyphalRxSession, DuplicateSuppressedWithinTimeoutAcceptedAfter) {
    Harness h;
    h.feed_all(make_transfer(3, 7, 0));
    h.feed_all(make_transfer(3, 7, 100));  // redundant copy
    EXPECT_EQ(h.completed, 1);
    EXPECT_EQ(h.errors[Error::Duplicate], 1u);
    h.feed_all(make_transfer(3, 7, kTimeout + 1000));  // same ID long after: a new transfer
    EXPECT_EQ(h.completed, 2);
}

TEST(CyphalRxSession, PartialTransferTimesOut) {
    Harness h;
    auto a = make_transfer(20, 1, 0);
    h.feed(a[0]);
    h.session.expire(kTimeout / 2, kTimeout, h.errors);
    EXPECT_EQ(h.errors[Error::Timeout], 0u);
    h.session.expire(kTimeout + 1, kTimeout, h.errors);
    EXPECT_EQ(h.errors[Error::Timeout], 1u);
    EXPECT_FALSE(h.session.in_progress());
    // The remaining frames, arriving late, are continuations with nothing in progress.
    for (size_t i = 1; i < a.size(); ++i) h.feed(a[i]);
    EXPECT_EQ(h.errors[Error::MissedStart], a.size() - 1);
}

TEST(CyphalRxSession, PayloadLimitPerPortSingleAndMulti) {
    Harness h(11);
    h.feed_all(make_transfer(11, 1, 0));
    EXPECT_EQ(h.completed, 1);
    h.feed_all(make_transfer(12, 2, 10));
    EXPECT_EQ(h.errors[Error::Oversize], 1u);
    Harness small(5);
    small.feed_all(make_transfer(6, 1, 0));  // single frame over a 5-byte limit
    EXPECT_EQ(small.errors[Error::Oversize], 1u);
    EXPECT_EQ(small.completed, 0);
}

TEST(CyphalRxSession, CorruptedByteFailsCrc) {
    Harness h;
    auto a = make_transfer(25, 1, 0);
    a[1].data[3] ^= 0x10;
    h.feed_all(a);
    EXPECT_EQ(h.completed, 0);
    EXPECT_EQ(h.errors[Error::BadCrc], 1u);
}

TEST(CyphalRxSession, FirstFrameWithToggleZeroAndShortMiddleFrame) {
    Harness h;
    auto a = make_transfer(20, 1, 0);
    a[0].data[7] &= static_cast<uint8_t>(~0x20u);
    h.feed(a[0]);
    EXPECT_EQ(h.errors[Error::StartToggle], 1u);
    auto b = make_transfer(20, 2, 0);
    b[1].len = 5;  // a middle frame cut short
    b[1].data[4] = b[1].data[7];
    h.feed_all(b);
    EXPECT_EQ(h.errors[Error::ShortFrame], 1u);
    EXPECT_EQ(h.completed, 0);
}

TEST(CyphalRxSession, MultiFrameEndingBeforeCrcIsShortTransfer) {
    Harness h;
    // Forged: a start frame then an end frame with one byte; total 8 bytes, CRC cannot check.
    hal::CanFrame f0{};
    f0.id = encode_message_id(Priority::Nominal, 1100, 20);
    f0.len = 8;
    f0.data[7] = encode_tail({true, false, true, 1});
    hal::CanFrame f1 = f0;
    f1.len = 1;
    f1.data[0] = encode_tail({false, true, false, 1});
    h.feed(f0);
    h.feed(f1);
    EXPECT_EQ(h.completed, 0);
    EXPECT_EQ(h.errors[Error::BadCrc] + h.errors[Error::ShortTransfer], 1u);
}

// A continuation frame of another transfer (another transfer-ID) from the same source, arriving
// while one is in progress with the toggle it expects, is not part of it: it is refused and the
// transfer in progress completes intact from its own frames.
TEST(CyphalRxSession, ContinuationWithAnotherTransferIdIsNotSpliced) {
    Harness h;
    auto a = make_transfer(20, 3, 0, 1);   // 4 frames
    auto b = make_transfer(20, 4, 0, 99);  // another transfer, other bytes
    ASSERT_EQ(a.size(), 4u);
    h.feed(a[0]);
    EXPECT_FALSE(h.feed(b[1]));  // toggle 0, as a[1] would have: only its transfer-ID differs
    EXPECT_EQ(h.errors[Error::MissedStart], 1u);
    for (size_t i = 1; i < a.size(); ++i) h.feed(a[i]);
    ASSERT_EQ(h.completed, 1);
    ASSERT_EQ(h.session.size(), 20u);
    for (size_t i = 0; i < 20; ++i) EXPECT_EQ(h.session.payload()[i], static_cast<uint8_t>(1 + i * 13)) << i;
    EXPECT_EQ(h.session.transfer_id(), 3);
}

TEST(CyphalFrameParser, RefusesNonCyphalFrames) {
    RxFrame rx;
    Error why;
    hal::CanFrame f{};
    f.flags = 0;
    f.len = 1;
    EXPECT_FALSE(parse_frame(f, rx, why));
    EXPECT_EQ(why, Error::NotExtended);
    f.flags = hal::CanFrame::kExtendedFlag | hal::CanFrame::kRemoteFlag;
    EXPECT_FALSE(parse_frame(f, rx, why));
    EXPECT_EQ(why, Error::RemoteFrame);
    f.flags = hal::CanFrame::kExtendedFlag;
    f.len = 0;
    EXPECT_FALSE(parse_frame(f, rx, why));
    EXPECT_EQ(why, Error::EmptyFrame);
    f.len = 9;
    EXPECT_FALSE(parse_frame(f, rx, why));
    EXPECT_EQ(why, Error::EmptyFrame);
    f.len = 8;
    f.id = 0x107D552Au | (1u << 24);  // anonymous, but a start-only tail
    f.data[7] = 0xA0;
    EXPECT_FALSE(parse_frame(f, rx, why));
    EXPECT_EQ(why, Error::AnonymousMulti);
    f.flags |= hal::CanFrame::kErrorFlag;
    EXPECT_FALSE(parse_frame(f, rx, why));
    EXPECT_EQ(why, Error::ErrorFrame);
}
