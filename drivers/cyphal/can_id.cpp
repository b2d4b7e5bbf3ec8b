#include "drivers/cyphal/can_id.hpp"

namespace cyphal {
namespace {
constexpr uint32_t kServiceBit = 1u << 25;
constexpr uint32_t kAnonymousBit = 1u << 24;  // messages
constexpr uint32_t kRequestBit = 1u << 24;    // services
constexpr uint32_t kReserved23 = 1u << 23;
constexpr uint32_t kReserved22and21 = 3u << 21;  // messages: transmitted as 1 (UAVCAN v0 compatibility)
constexpr uint32_t kReserved7 = 1u << 7;         // messages

uint32_t priority_bits(Priority p) { return (static_cast<uint32_t>(p) & 7u) << 26; }
}  // namespace

uint32_t encode_message_id(Priority priority, uint16_t subject_id, uint8_t source_node_id) {
    return priority_bits(priority) | kReserved22and21 | ((static_cast<uint32_t>(subject_id) & 0x1FFFu) << 8) |
           (source_node_id & 0x7Fu);
}

uint32_t encode_service_id(Priority priority, bool request, uint16_t service_id, uint8_t destination_node_id,
                           uint8_t source_node_id) {
    return priority_bits(priority) | kServiceBit | (request ? kRequestBit : 0u) |
           ((static_cast<uint32_t>(service_id) & 0x1FFu) << 14) | ((destination_node_id & 0x7Fu) << 7) |
           (source_node_id & 0x7Fu);
}

IdDecodeResult decode_id(uint32_t can_id, CanId& out) {
    out = CanId{};
    out.priority = static_cast<Priority>((can_id >> 26) & 7u);
    out.source_node_id = static_cast<uint8_t>(can_id & 0x7Fu);
    if ((can_id & kReserved23) != 0) {
        return IdDecodeResult::ReservedBitSet;
    }
    if ((can_id & kServiceBit) != 0) {
        out.kind = (can_id & kRequestBit) != 0 ? FrameKind::Request : FrameKind::Response;
        out.port_id = static_cast<uint16_t>((can_id >> 14) & 0x1FFu);
        out.destination_node_id = static_cast<uint8_t>((can_id >> 7) & 0x7Fu);
        return IdDecodeResult::Ok;
    }
    if ((can_id & kReserved7) != 0) {
        return IdDecodeResult::ReservedBitSet;
    }
    out.kind = FrameKind::Message;
    out.anonymous = (can_id & kAnonymousBit) != 0;
    out.port_id = static_cast<uint16_t>((can_id >> 8) & 0x1FFFu);
    return IdDecodeResult::Ok;
}

uint8_t encode_tail(const TailByte& tail) {
    return static_cast<uint8_t>((tail.start ? 0x80u : 0u) | (tail.end ? 0x40u : 0u) | (tail.toggle ? 0x20u : 0u) |
                                (tail.transfer_id & 0x1Fu));
}

TailByte decode_tail(uint8_t byte) {
    TailByte t;
    t.start = (byte & 0x80u) != 0;
    t.end = (byte & 0x40u) != 0;
    t.toggle = (byte & 0x20u) != 0;
    t.transfer_id = static_cast<uint8_t>(byte & 0x1Fu);
    return t;
}

}  // namespace cyphal
