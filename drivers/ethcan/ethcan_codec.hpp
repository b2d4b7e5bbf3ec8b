#pragma once
#include <cstddef>
#include <cstdint>

#include "hal/can_bus.hpp"

namespace ethcan {

// CAN frames batched into one raw Ethernet frame (no IP: the two ends are the QEMU board's
// LAN9118 and dronecourse-hil, joined by QEMU's UDP socket backend, which carries the Ethernet
// frame as the datagram). A lockstep tick's frames in one packet instead of ~27 UART bytes each.
//   0..5   destination MAC    6..11 source MAC    12..13 EtherType 0x88B5 (big-endian; IEEE
//          802 "local experimental", for a protocol of one's own)
//   14     version (1)        15    record count (0..kMaxRecords)
//   16..17 sequence number (little-endian, +1 a packet: the receiver counts gaps)
//   18..   records of 16 bytes, in the order the frames were sent:
//          0..3 identifier (little-endian; bit 31 extended, bit 30 remote, as SocketCAN's flags)
//          4    data length (0..8)   5..7 zero   8..15 data (unused bytes zero)
// Records are 16 bytes so that, with the LAN9118's receive offset of 2 bytes, each is four
// whole 32-bit FIFO words. The MAC addresses mean nothing to either end (a point-to-point link).
constexpr uint16_t kEtherType = 0x88B5;
constexpr uint8_t kVersion = 1;
constexpr size_t kEthernetHeaderBytes = 14;
constexpr size_t kHeaderBytes = kEthernetHeaderBytes + 4;
constexpr size_t kRecordBytes = 16;
constexpr size_t kMaxFrameBytes = 1514;  // Ethernet's without the CRC
constexpr size_t kMaxRecords = (kMaxFrameBytes - kHeaderBytes) / kRecordBytes;
constexpr uint32_t kIdExtended = 1u << 31;
constexpr uint32_t kIdRemote = 1u << 30;

struct Header {
    uint8_t count = 0;
    uint16_t sequence = 0;
};

enum class HeaderResult : uint8_t {
    Ok,
    TooShort,  // fewer bytes than a header
    NotOurs,   // another EtherType: some other protocol's packet on the wire
    BadVersion,
    BadCount,  // more records than the packet holds
};

// Writes the 18 header bytes (source and destination MAC given, 6 bytes each).
void write_header(uint8_t* out, const uint8_t* dst_mac, const uint8_t* src_mac, const Header& header);
// Parses a packet's header; size is the packet's length (without the Ethernet CRC).
HeaderResult parse_header(const uint8_t* packet, size_t size, Header& out);

// One frame as a 16-byte record; false for a frame the format has no room for (an error
// report, a length above 8).
bool encode_record(const hal::CanFrame& frame, uint8_t* out);
// False for a record with a length above 8 or non-zero padding (counted by the caller and
// dropped); out.timestamp_us is left 0.
bool decode_record(const uint8_t* record, hal::CanFrame& out);

}  // namespace ethcan
