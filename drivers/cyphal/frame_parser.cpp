#include "drivers/cyphal/frame_parser.hpp"

namespace cyphal {

bool parse_frame(const hal::CanFrame& frame, RxFrame& out, Error& why) {
    if (frame.error()) {
        why = Error::ErrorFrame;
        return false;
    }
    if (!frame.extended()) {
        why = Error::NotExtended;
        return false;
    }
    if (frame.remote()) {
        why = Error::RemoteFrame;
        return false;
    }
    if (frame.len == 0 || frame.len > 8) {
        why = Error::EmptyFrame;
        return false;
    }
    if (decode_id(frame.id & 0x1FFFFFFFu, out.id) != IdDecodeResult::Ok) {
        why = Error::ReservedBit;
        return false;
    }
    out.timestamp_us = frame.timestamp_us;
    out.tail = decode_tail(frame.data[frame.len - 1]);
    out.payload = frame.data;
    out.size = static_cast<size_t>(frame.len - 1);
    if (out.id.kind == FrameKind::Message && out.id.anonymous && !(out.tail.start && out.tail.end)) {
        why = Error::AnonymousMulti;
        return false;
    }
    return true;
}

}  // namespace cyphal
