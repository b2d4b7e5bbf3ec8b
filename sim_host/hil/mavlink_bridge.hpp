#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/mavlink/parser.hpp"
#include "hal/serial.hpp"

namespace simhil {

struct MavlinkBridgeCounters {
    uint64_t frames_to_ground = 0;  // datagrams sent, one whole frame each
    uint64_t bytes_to_board = 0;
    uint64_t bytes_lost_to_board = 0;  // the board's link refused them (a full socket)
};

// The board's MAVLink UART (a byte stream) to a ground station's datagrams (UDP), both ways.
// A ground station expects whole packets per datagram, so the board's bytes go through the
// firmware's own MAVLink parser and each frame it accepts goes out as one datagram, byte for byte
// as the board sent it; what the parser drops (noise, a bad checksum, a frame cut short) is
// counted there and never forwarded. Datagrams from the ground station go to the board as they
// are: its own parser finds the frames in the stream. Never blocks; the lockstep never waits
// on it, so a flight is the same with or without a ground station listening.
class MavlinkBridge {
public:
    // board: the UART's stream (QEMU's serial socket); ground: one write() a datagram and reads
    // handed out as hal::Devices::mavlink says (simhal::UdpLinks).
    MavlinkBridge(hal::Serial& board, hal::Serial& ground) : board_(board), ground_(ground) {}

    // Moves what is waiting on either side.
    void service();

    const MavlinkBridgeCounters& counters() const { return counters_; }
    // What the board sent that was not a whole, good frame.
    const mavlink::ParserCounters& from_board() const { return parser_.counters(); }

private:
    hal::Serial& board_;
    hal::Serial& ground_;
    mavlink::Parser parser_;
    MavlinkBridgeCounters counters_;
};

// The bytes of a frame the parser accepted, exactly as they were on the wire (header, payload as
// sent, checksum, signature); returns their count (at most mavlink::kMaxFrame).
size_t wire_bytes(const mavlink::Frame& f, uint8_t* out);

}  // namespace simhil
