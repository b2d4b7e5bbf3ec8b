// The HIL's bridge from the board's MAVLink UART to UDP: the byte stream, with noise, a damaged
// frame and frames split anywhere, comes out as one datagram per good frame, each byte-equal to
// what node-mavlink computed for it; the damaged one and the noise are counted, never sent.
// Datagrams from the ground station reach the board as bytes, in order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <deque>
#include <iterator>
#include <vector>

#include "sim_host/hil/mavlink_bridge.hpp"
#include "tests/unit/mavlink/golden.hpp"

namespace {

using Bytes = std::vector<uint8_t>;

// The board's side: what QEMU's socket has, in the chunks the kernel happens to hand out.
struct FakeBoard : hal::Serial {
    std::deque<Bytes> chunks;
    Bytes received;
    size_t read(uint8_t* dst, size_t max_len) override {
        if (chunks.empty()) return 0;
        Bytes& c = chunks.front();
        const size_t n = std::min(max_len, c.size());
        std::memcpy(dst, c.data(), n);
        c.erase(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(n));
        if (c.empty()) chunks.pop_front();
        return n;
    }
    size_t write(const uint8_t* src, size_t len) override {
        received.insert(received.end(), src, src + len);
        return len;
    }
};

// The ground station's side: one write() a datagram; reads as hal::Devices::mavlink says (a
// short read ends a datagram).
struct FakeGround : hal::Serial {
    std::vector<Bytes> sent;
    std::deque<Bytes> incoming;
    size_t offset = 0;
    size_t read(uint8_t* dst, size_t max_len) override {
        if (incoming.empty()) return 0;
        const Bytes& d = incoming.front();
        const size_t n = std::min(max_len, d.size() - offset);
        std::memcpy(dst, d.data() + offset, n);
        offset += n;
        if (n < max_len) {
            incoming.pop_front();
            offset = 0;
        }
        return n;
    }
    size_t write(const uint8_t* src, size_t len) override {
        sent.emplace_back(src, src + len);
        return len;
    }
};

Bytes golden(const char* name) { return mavlink_test::golden_bytes(name); }

void append(Bytes& to, const Bytes& from) { to.insert(to.end(), from.begin(), from.end()); }

TEST(MavlinkBridge, OneDatagramPerGoodFrameExactlyAsSent) {
    const char* names[] = {"heartbeat", "sys_status", "attitude", "statustext", "param_value", "heartbeat_v1",
                           "signed_command_long_0", "landing_target"};
    Bytes bad = golden("command_ack");
    bad[bad.size() - 1] ^= 0x5A;        // its checksum damaged
    Bytes stream = {0x00, 0x55, 0xAA};  // noise before the first frame
    for (const char* n : names) {
        append(stream, golden(n));
        if (std::strcmp(n, "attitude") == 0) append(stream, bad);
        if (std::strcmp(n, "statustext") == 0) stream.push_back(0x42);  // a noise byte between frames
    }
    FakeBoard board;
    FakeGround ground;
    simhil::MavlinkBridge bridge(board, ground);
    // Cut anywhere: chunks of 1, 2, ... 13 bytes, serviced after each, as reads come from a socket.
    size_t at = 0;
    for (size_t len = 1; at < stream.size(); len = len % 13 + 1) {
        const size_t n = std::min(len, stream.size() - at);
        board.chunks.emplace_back(stream.begin() + static_cast<std::ptrdiff_t>(at),
                                  stream.begin() + static_cast<std::ptrdiff_t>(at + n));
        at += n;
        bridge.service();
    }
    ASSERT_EQ(ground.sent.size(), std::size(names));
    for (size_t k = 0; k < std::size(names); ++k) EXPECT_EQ(ground.sent[k], golden(names[k])) << names[k];
    EXPECT_EQ(bridge.counters().frames_to_ground, std::size(names));
    EXPECT_EQ(bridge.from_board().bad_crc, 1u);
    EXPECT_EQ(bridge.from_board().noise_bytes, 4u);
}

TEST(MavlinkBridge, ManyFramesInOneReadEachOwnDatagram) {
    FakeBoard board;
    FakeGround ground;
    simhil::MavlinkBridge bridge(board, ground);
    Bytes stream;
    for (int k = 0; k < 40; ++k) append(stream, golden("global_position_int"));  // 40 x 40 bytes, > one read
    board.chunks.push_back(stream);
    bridge.service();
    ASSERT_EQ(ground.sent.size(), 40u);
    for (const Bytes& d : ground.sent) EXPECT_EQ(d, golden("global_position_int"));
}

TEST(MavlinkBridge, GroundStationDatagramsReachTheBoardInOrder) {
    FakeBoard board;
    FakeGround ground;
    simhil::MavlinkBridge bridge(board, ground);
    ground.incoming.push_back(golden("param_set"));
    ground.incoming.push_back(golden("command_long"));
    Bytes big;
    for (int k = 0; k < 20; ++k) append(big, golden("param_request_read"));  // a datagram of several reads
    ground.incoming.push_back(big);
    bridge.service();
    Bytes expected = golden("param_set");
    append(expected, golden("command_long"));
    append(expected, big);
    EXPECT_EQ(board.received, expected);
    EXPECT_EQ(bridge.counters().bytes_to_board, expected.size());
    EXPECT_EQ(bridge.counters().bytes_lost_to_board, 0u);
    EXPECT_TRUE(ground.sent.empty());
}

}  // namespace
