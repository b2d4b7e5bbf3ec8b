#pragma once
#include <cstdint>

#include "hal/can_bus.hpp"

namespace fmuv3 {

// Register images of the bxCAN (RM0090 32.9.3 and 32.9.4): how identifiers, frames and
// acceptance filters are laid out in the mailbox and filter-bank registers. Pure functions, so
// the layout is unit-tested on the host; the driver only copies these words.
//
// Identifier word (CAN_TIxR, CAN_RIxR, CAN_FxRy in 32-bit scale): bits 31-21 STID[10:0],
// bits 20-3 EXID[17:0], bit 2 IDE, bit 1 RTR, bit 0 TXRQ (transmit only). A 29-bit identifier
// is STID:EXID, so it sits shifted left by 3.
namespace bxcan {

constexpr uint32_t kIde = 1u << 2;
constexpr uint32_t kRtr = 1u << 1;
constexpr uint32_t kTxrq = 1u << 0;
constexpr uint32_t kExtendedMask = 0x1FFFFFFFu;
constexpr uint32_t kStandardMask = 0x7FFu;

constexpr uint32_t identifier_image(uint32_t id, bool extended, bool remote) {
    return (extended ? ((id & kExtendedMask) << 3) | kIde : (id & kStandardMask) << 21) | (remote ? kRtr : 0u);
}

struct MailboxImage {
    uint32_t ir;   // identifier (TXRQ not set: the driver sets it last)
    uint32_t dtr;  // data length code in bits 3-0
    uint32_t dlr;  // data bytes 0-3, byte 0 in bits 7-0
    uint32_t dhr;  // data bytes 4-7
};

inline MailboxImage encode(const hal::CanFrame& f) {
    MailboxImage m{};
    m.ir = identifier_image(f.id, f.extended(), f.remote());
    const uint8_t len = f.len > 8 ? 8 : f.len;
    m.dtr = len;
    for (uint8_t k = 0; k < len; ++k) {
        if (k < 4) {
            m.dlr |= static_cast<uint32_t>(f.data[k]) << (8 * k);
        } else {
            m.dhr |= static_cast<uint32_t>(f.data[k]) << (8 * (k - 4));
        }
    }
    return m;
}

// A received mailbox back to a frame. DLC 9..15 means 8 data bytes in classic CAN.
inline hal::CanFrame decode(const MailboxImage& m, uint64_t timestamp_us) {
    hal::CanFrame f;
    f.timestamp_us = timestamp_us;
    const bool extended = (m.ir & kIde) != 0;
    f.id = extended ? (m.ir >> 3) & kExtendedMask : (m.ir >> 21) & kStandardMask;
    f.flags = (extended ? hal::CanFrame::kExtendedFlag : 0u) | ((m.ir & kRtr) ? hal::CanFrame::kRemoteFlag : 0u);
    const uint32_t dlc = m.dtr & 0xFu;
    f.len = static_cast<uint8_t>(dlc > 8 ? 8 : dlc);
    for (uint8_t k = 0; k < 8; ++k) {
        f.data[k] = static_cast<uint8_t>(k < 4 ? m.dlr >> (8 * k) : m.dhr >> (8 * (k - 4)));
    }
    if (f.remote()) {
        for (uint8_t& b : f.data) b = 0;  // a remote frame carries no data, only a length
    }
    return f;
}

// One filter bank in 32-bit identifier-mask mode: a frame is accepted when its identifier word
// equals fr1 in every bit that fr2 has set.
struct FilterBank {
    uint32_t fr1;  // identifier
    uint32_t fr2;  // mask: 1 = must match
    bool accepts(uint32_t identifier_word) const { return ((identifier_word ^ fr1) & fr2 & ~kTxrq) == 0; }
};

// Extended data frames whose identifier matches id in the bits of mask.
constexpr FilterBank extended_filter(uint32_t id, uint32_t mask) {
    return FilterBank{identifier_image(id & mask, true, false), identifier_image(mask, true, false) | kIde | kRtr};
}

// Every extended data frame (the whole Cyphal/CAN traffic; no standard or remote frames).
constexpr FilterBank accept_all_extended() { return extended_filter(0, 0); }

// Cyphal/CAN messages of one subject, from any node at any priority (identifier layout in
// shared/reference/can-formats.md): service flag (bit 25) clear, subject-ID in bits 20-8.
constexpr FilterBank cyphal_subject_filter(uint16_t subject_id) {
    return extended_filter(static_cast<uint32_t>(subject_id & 0x1FFFu) << 8, (1u << 25) | (0x1FFFu << 8));
}

// Cyphal/CAN service transfers addressed to one node: service flag set, destination in 13-7.
constexpr FilterBank cyphal_service_filter(uint8_t node_id) {
    return extended_filter((1u << 25) | (static_cast<uint32_t>(node_id & 0x7Fu) << 7), (1u << 25) | (0x7Fu << 7));
}

}  // namespace bxcan
}  // namespace fmuv3
