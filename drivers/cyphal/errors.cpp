#include "drivers/cyphal/errors.hpp"

namespace cyphal {

const char* error_name(Error error) {
    switch (error) {
        case Error::NotExtended: return "not_extended";
        case Error::RemoteFrame: return "remote_frame";
        case Error::ErrorFrame: return "error_frame";
        case Error::EmptyFrame: return "empty_frame";
        case Error::ReservedBit: return "reserved_bit";
        case Error::AnonymousMulti: return "anonymous_multi";
        case Error::ServiceIgnored: return "service_ignored";
        case Error::NoSubscriber: return "no_subscriber";
        case Error::StartToggle: return "start_toggle";
        case Error::MissedStart: return "missed_start";
        case Error::BadToggle: return "bad_toggle";
        case Error::ShortFrame: return "short_frame";
        case Error::Oversize: return "oversize";
        case Error::BadCrc: return "bad_crc";
        case Error::ShortTransfer: return "short_transfer";
        case Error::Interrupted: return "interrupted";
        case Error::Timeout: return "timeout";
        case Error::Duplicate: return "duplicate";
        case Error::NoSessionSlot: return "no_session_slot";
        case Error::NodeTableFull: return "node_table_full";
        case Error::NodeIdConflict: return "node_id_conflict";
        case Error::TxQueueFull: return "tx_queue_full";
        case Error::TxExpired: return "tx_expired";
        case Error::TxTooLarge: return "tx_too_large";
        case Error::Count: break;
    }
    return "?";
}

uint32_t ErrorCounters::abandoned_transfers() const {
    const Error transfer_level[] = {Error::BadToggle, Error::ShortFrame, Error::Oversize, Error::BadCrc,
                                    Error::ShortTransfer, Error::Interrupted, Error::Timeout};
    uint32_t sum = 0;
    for (Error e : transfer_level) {
        sum += (*this)[e];
    }
    return sum;
}

}  // namespace cyphal
