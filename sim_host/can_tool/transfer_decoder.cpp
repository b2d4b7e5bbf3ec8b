#include "sim_host/can_tool/transfer_decoder.hpp"

#include "drivers/cyphal/frame_parser.hpp"

namespace cantool {

namespace {
constexpr uint64_t kTransferIdTimeoutUs = 2000000;
}

bool TransferDecoder::feed(const hal::CanFrame& frame, DecodedTransfer& out) {
    cyphal::RxFrame rx;
    cyphal::Error why = cyphal::Error::Count;
    if (!cyphal::parse_frame(frame, rx, why)) {
        errors_.add(why);
        return false;
    }
    if (rx.id.anonymous) {
        out.timestamp_us = rx.timestamp_us;
        out.id = rx.id;
        out.transfer_id = rx.tail.transfer_id;
        out.payload.assign(rx.payload, rx.payload + rx.size);
        return true;
    }
    const Key key{static_cast<int>(rx.id.kind), rx.id.port_id, rx.id.source_node_id, rx.id.destination_node_id};
    auto it = sessions_.find(key);
    if (it == sessions_.end()) {
        auto slot = std::make_unique<Slot>();
        slot->session.init(slot->buffer.data(), kMaxPayload, rx.id.source_node_id);
        it = sessions_.emplace(key, std::move(slot)).first;
    }
    cyphal::RxSession& s = it->second->session;
    if (!s.accept(rx, kTransferIdTimeoutUs, errors_)) {
        return false;
    }
    out.timestamp_us = s.start_timestamp_us();
    out.id = rx.id;
    out.transfer_id = s.transfer_id();
    out.payload.assign(s.payload(), s.payload() + s.size());
    return true;
}

void TransferDecoder::finish(uint64_t end_us) {
    for (auto& kv : sessions_) {
        kv.second->session.expire(end_us + kTransferIdTimeoutUs + 1, kTransferIdTimeoutUs, errors_);
    }
}

}  // namespace cantool
