#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/mavlink/encoder.hpp"
#include "firmware/mavlink/parser.hpp"
#include "hal/serial.hpp"

namespace mavlink_link {

struct LinkCounters {
    uint32_t tx_frames = 0;
    uint32_t tx_dropped = 0;  // frames the serial had no room for (a part written is counted too)
    uint32_t rx_bytes = 0;
};

// One MAVLink byte stream: the parser on what arrives, the sender (IDs and sequence) on what
// leaves. On a datagram transport (UDP) a read() short of what was asked ends a datagram (see
// hal::Devices::mavlink), so a frame still open there was cut off; on a UART a read() ends
// anywhere.
class Link {
public:
    void attach(hal::Serial* serial, bool datagrams) {
        serial_ = serial;
        datagrams_ = datagrams;
    }
    bool attached() const { return serial_ != nullptr; }
    void set_ids(uint8_t sysid, uint8_t compid) {
        sender_.sysid = sysid;
        sender_.compid = compid;
    }
    const mavlink::Sender& sender() const { return sender_; }

    // Reads what the serial has (at most max_bytes) and calls on_frame for each good frame.
    template <class Handler>
    void receive(size_t max_bytes, Handler&& on_frame) {
        if (serial_ == nullptr) return;
        uint8_t chunk[64];
        size_t total = 0;
        while (total < max_bytes) {
            const size_t n = serial_->read(chunk, sizeof(chunk));
            total += n;
            counters_.rx_bytes += static_cast<uint32_t>(n);
            for (size_t k = 0; k < n; ++k) {
                if (parser_.push(chunk[k])) on_frame(parser_.frame());
            }
            if (datagrams_ && n < sizeof(chunk)) parser_.end_of_datagram();
            if (n == 0) break;
        }
    }

    // Frames and writes one message (payload of its full length); false when it was not sent.
    bool send(uint32_t msgid, const uint8_t* payload, size_t len);

    const mavlink::ParserCounters& rx_counters() const { return parser_.counters(); }
    const LinkCounters& counters() const { return counters_; }

private:
    hal::Serial* serial_ = nullptr;
    bool datagrams_ = false;
    mavlink::Parser parser_;
    mavlink::Sender sender_;
    LinkCounters counters_;
};

}  // namespace mavlink_link
