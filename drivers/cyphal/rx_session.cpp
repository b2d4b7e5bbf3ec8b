#include "drivers/cyphal/rx_session.hpp"

#include <cstring>

#include "drivers/cyphal/crc16.hpp"
#include "drivers/cyphal/transfer.hpp"

namespace cyphal {

void RxSession::init(uint8_t* buffer, size_t extent, uint8_t source_node_id) {
    *this = RxSession{};
    buffer_ = buffer;
    extent_ = extent;
    source_ = source_node_id;
}

void RxSession::abandon(Error reason, ErrorCounters& errors) {
    errors.add(reason);
    busy_ = false;
    size_ = 0;
}

void RxSession::expire(uint64_t now_us, uint64_t transfer_id_timeout_us, ErrorCounters& errors) {
    if (busy_ && now_us > start_us_ + transfer_id_timeout_us) {
        abandon(Error::Timeout, errors);
    }
}

bool RxSession::accept(const RxFrame& frame, uint64_t transfer_id_timeout_us, ErrorCounters& errors) {
    const TailByte& tail = frame.tail;
    last_activity_us_ = frame.timestamp_us;
    expire(frame.timestamp_us, transfer_id_timeout_us, errors);

    if (tail.start) {
        if (!tail.toggle) {
            errors.add(Error::StartToggle);
            return false;
        }
        // A repeated transfer-ID soon after the last completed transfer is a redundant copy;
        // after the timeout the same ID is a fresh transfer (the publisher restarted or wrapped).
        if (have_completed_ && tail.transfer_id == completed_transfer_id_ &&
            frame.timestamp_us <= completed_start_us_ + transfer_id_timeout_us && !busy_) {
            errors.add(Error::Duplicate);
            return false;
        }
        if (busy_) {
            abandon(Error::Interrupted, errors);
        }
        busy_ = true;
        expected_toggle_ = true;
        transfer_id_ = tail.transfer_id;
        size_ = 0;
        crc_ = kCrc16Initial;
        start_us_ = frame.timestamp_us;
    } else {
        if (!busy_ || tail.transfer_id != transfer_id_) {
            errors.add(Error::MissedStart);
            return false;
        }
        if (tail.toggle != expected_toggle_) {
            abandon(Error::BadToggle, errors);
            return false;
        }
    }

    if (tail.start && tail.end) {
        if (frame.size > extent_) {
            abandon(Error::Oversize, errors);
            return false;
        }
        std::memcpy(buffer_, frame.payload, frame.size);
        size_ = frame.size;
    } else {
        if (!tail.end && frame.size != kPayloadPerFrame) {
            abandon(Error::ShortFrame, errors);
            return false;
        }
        if (size_ + frame.size > extent_ + kCrcSize) {
            abandon(Error::Oversize, errors);
            return false;
        }
        std::memcpy(buffer_ + size_, frame.payload, frame.size);
        size_ += frame.size;
        crc_ = crc16_ccitt_false(frame.payload, frame.size, crc_);
        expected_toggle_ = !expected_toggle_;
        if (!tail.end) {
            return false;
        }
        if (size_ < kCrcSize) {
            abandon(Error::ShortTransfer, errors);
            return false;
        }
        // The CRC over payload and its own big-endian CRC is zero when intact.
        if (crc_ != 0) {
            abandon(Error::BadCrc, errors);
            return false;
        }
        size_ -= kCrcSize;
    }
    busy_ = false;
    have_completed_ = true;
    completed_transfer_id_ = transfer_id_;
    completed_start_us_ = start_us_;
    return true;
}

}  // namespace cyphal
