#pragma once
#include <cstddef>
#include <cstdint>

#include "drivers/cyphal/can_id.hpp"
#include "drivers/cyphal/errors.hpp"

namespace cyphal {

// One received frame after its identifier and tail byte were decoded.
struct RxFrame {
    uint64_t timestamp_us = 0;
    CanId id;
    TailByte tail;
    const uint8_t* payload = nullptr;  // data bytes before the tail byte
    size_t size = 0;
};

// Reassembles the transfers of one (port, source) pair into a caller-owned buffer. The buffer
// must hold extent + 2 bytes (payload plus CRC); a transfer with more payload than extent is
// refused as oversize, so the limit of a port is fixed when it is subscribed.
class RxSession {
public:
    RxSession() = default;
    void init(uint8_t* buffer, size_t extent, uint8_t source_node_id);

    // Feeds one frame of this session's source. Returns true when it completed a transfer; its
    // payload is then payload()/size() until the next call. Every refusal is counted in errors.
    bool accept(const RxFrame& frame, uint64_t transfer_id_timeout_us, ErrorCounters& errors);

    // Abandons a transfer in progress that has outlived the timeout (counted as Timeout).
    void expire(uint64_t now_us, uint64_t transfer_id_timeout_us, ErrorCounters& errors);

    const uint8_t* payload() const { return buffer_; }
    size_t size() const { return size_; }
    uint8_t transfer_id() const { return transfer_id_; }
    uint64_t start_timestamp_us() const { return start_us_; }
    uint64_t last_activity_us() const { return last_activity_us_; }
    uint8_t source_node_id() const { return source_; }
    bool in_progress() const { return busy_; }
    bool in_use() const { return buffer_ != nullptr; }

private:
    void abandon(Error reason, ErrorCounters& errors);

    uint8_t* buffer_ = nullptr;
    size_t extent_ = 0;
    uint8_t source_ = 0;
    bool busy_ = false;
    bool expected_toggle_ = true;
    uint8_t transfer_id_ = 0;
    size_t size_ = 0;  // bytes in buffer (payload + CRC while in progress)
    uint16_t crc_ = 0;
    uint64_t start_us_ = 0;
    uint64_t last_activity_us_ = 0;
    bool have_completed_ = false;
    uint8_t completed_transfer_id_ = 0;
    uint64_t completed_start_us_ = 0;
};

}  // namespace cyphal
