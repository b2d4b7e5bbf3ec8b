#pragma once
#include <cstdint>

namespace cyphal {

// Cyphal/CAN v1.0 29-bit identifiers and tail bytes (see shared/reference/can-formats.md).

enum class Priority : uint8_t {
    Exceptional = 0,
    Immediate = 1,
    Fast = 2,
    High = 3,
    Nominal = 4,
    Low = 5,
    Slow = 6,
    Optional = 7,
};

constexpr uint16_t kMaxSubjectId = 8191;
constexpr uint16_t kMaxServiceId = 511;
constexpr uint8_t kMaxNodeId = 127;
constexpr uint8_t kTransferIdModulo = 32;

enum class FrameKind : uint8_t { Message,
                                 Request,
                                 Response };

// Everything the identifier carries. For messages destination is unused; anonymous messages
// carry a pseudo source-ID that means nothing to the receiver.
struct CanId {
    Priority priority = Priority::Nominal;
    FrameKind kind = FrameKind::Message;
    bool anonymous = false;
    uint16_t port_id = 0;  // subject-ID or service-ID
    uint8_t source_node_id = 0;
    uint8_t destination_node_id = 0;
};

uint32_t encode_message_id(Priority priority, uint16_t subject_id, uint8_t source_node_id);
uint32_t encode_service_id(Priority priority, bool request, uint16_t service_id, uint8_t destination_node_id,
                           uint8_t source_node_id);

enum class IdDecodeResult : uint8_t { Ok,
                                      ReservedBitSet };

// Decodes a 29-bit identifier. Frames whose reserved bit 23 (or, for messages, bit 7) is set
// belong to a future protocol version and are refused, as the specification asks.
IdDecodeResult decode_id(uint32_t can_id, CanId& out);

struct TailByte {
    bool start = false;
    bool end = false;
    bool toggle = false;
    uint8_t transfer_id = 0;  // 0..31
};

uint8_t encode_tail(const TailByte& tail);
TailByte decode_tail(uint8_t byte);

}  // namespace cyphal
