#include "firmware/mavlink/parser.hpp"

#include <cstring>

#include "firmware/mavlink/crc_x25.hpp"

namespace mavlink {

void Parser::start_frame(uint8_t start) {
    version_ = start == kStartV1 ? 1 : 2;
    frame_.header[0] = start;
    index_ = 1;
    needed_ = version_ == 1 ? kHeaderLenV1 : kHeaderLenV2;
    crc_ = kCrcInit;
    state_ = State::Header;
}

void Parser::skip(SkipReason reason, size_t bytes) {
    skip_reason_ = reason;
    needed_ = bytes;
    index_ = 0;
    state_ = bytes == 0 ? State::Idle : State::Skip;
    if (bytes == 0) {
        // Nothing left to pass over: count at once.
        switch (reason) {
            case SkipReason::Unknown: ++counters_.unknown_msg; break;
            case SkipReason::Overlong: ++counters_.overlong; break;
            case SkipReason::Truncated: ++counters_.truncated; break;
        }
    }
}

void Parser::header_done() {
    Frame& f = frame_;
    const uint8_t* h = f.header;
    f.version = version_;
    f.wire_len = h[1];
    if (version_ == 1) {
        f.incompat_flags = 0;
        f.compat_flags = 0;
        f.seq = h[2];
        f.sysid = h[3];
        f.compid = h[4];
        f.msgid = h[5];
    } else {
        f.incompat_flags = h[2];
        f.compat_flags = h[3];
        f.seq = h[4];
        f.sysid = h[5];
        f.compid = h[6];
        f.msgid = static_cast<uint32_t>(h[7]) | (static_cast<uint32_t>(h[8]) << 8) | (static_cast<uint32_t>(h[9]) << 16);
        if ((f.incompat_flags & ~kIncompatSigned) != 0) {
            // An unknown flag may change the framing itself: nothing after it can be trusted, so
            // resynchronise on the next start byte rather than skip a length.
            ++counters_.bad_flags;
            state_ = State::Idle;
            return;
        }
    }
    const size_t trailer = kChecksumLen + (f.is_signed() ? kSignatureLen : 0);
    const MessageInfo* info = find_message(f.msgid);
    if (info == nullptr) return skip(SkipReason::Unknown, f.wire_len + trailer);
    if (f.wire_len > info->max_len) return skip(SkipReason::Overlong, f.wire_len + trailer);
    // MAVLink 1 has no truncation: a v1 frame shorter than the message's base fields is damaged.
    if (version_ == 1 && f.wire_len < info->base_len) return skip(SkipReason::Truncated, f.wire_len + trailer);
    crc_extra_ = info->crc_extra;
    std::memset(f.payload, 0, sizeof(f.payload));
    index_ = 0;
    needed_ = f.wire_len;
    state_ = f.wire_len == 0 ? State::Checksum : State::Payload;
}

bool Parser::checksum_done() {
    crc_ = crc_accumulate(crc_extra_, crc_);
    frame_.checksum = received_crc_;
    if (crc_ != received_crc_) {
        ++counters_.bad_crc;
        state_ = State::Idle;
        return false;
    }
    if (frame_.is_signed()) {
        index_ = 0;
        needed_ = kSignatureLen;
        state_ = State::Signature;
        return false;
    }
    state_ = State::Idle;
    return true;
}

bool Parser::push(uint8_t byte) {
    switch (state_) {
        case State::Idle:
            if (byte == kStartV1 || byte == kStartV2) {
                start_frame(byte);
            } else {
                ++counters_.noise_bytes;
            }
            return false;
        case State::Header:
            frame_.header[index_++] = byte;
            crc_ = crc_accumulate(byte, crc_);
            if (index_ == needed_) header_done();
            return false;
        case State::Payload:
            frame_.payload[index_++] = byte;
            crc_ = crc_accumulate(byte, crc_);
            if (index_ == needed_) {
                index_ = 0;
                state_ = State::Checksum;
            }
            return false;
        case State::Checksum:
            if (index_ == 0) {
                received_crc_ = byte;
                index_ = 1;
                return false;
            }
            received_crc_ = static_cast<uint16_t>(received_crc_ | (static_cast<uint16_t>(byte) << 8));
            if (!checksum_done()) return false;
            break;
        case State::Signature:
            frame_.signature[index_++] = byte;
            if (index_ < needed_) return false;
            state_ = State::Idle;
            break;
        case State::Skip:
            if (++index_ == needed_) skip(skip_reason_, 0);
            return false;
    }
    ++counters_.frames;
    if (frame_.version == 1) ++counters_.v1_frames;
    if (frame_.is_signed()) ++counters_.signed_frames;
    return true;
}

void Parser::end_of_datagram() {
    if (state_ != State::Idle) ++counters_.truncated;
    state_ = State::Idle;
}

}  // namespace mavlink
