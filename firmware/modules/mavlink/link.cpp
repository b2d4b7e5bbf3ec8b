#include "firmware/modules/mavlink/link.hpp"

namespace mavlink_link {

bool Link::send(uint32_t msgid, const uint8_t* payload, size_t len) {
    if (serial_ == nullptr) return false;
    uint8_t frame[mavlink::kMaxFrame];
    const size_t n = mavlink::encode_frame(sender_, msgid, payload, len, frame, sizeof(frame));
    if (n == 0) return false;
    // The whole frame or it is lost: a frame cut short would cost the receiver the next one too.
    if (serial_->write(frame, n) != n) {
        ++counters_.tx_dropped;
        return false;
    }
    ++counters_.tx_frames;
    return true;
}

}  // namespace mavlink_link
