#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "drivers/cyphal/errors.hpp"
#include "drivers/cyphal/rx_session.hpp"
#include "hal/can_bus.hpp"

namespace cantool {

struct DecodedTransfer {
    uint64_t timestamp_us = 0;
    cyphal::CanId id;
    uint8_t transfer_id = 0;
    std::vector<uint8_t> payload;
};

// Reassembles every Cyphal transfer in a capture, whatever its port, with the same session
// logic as the firmware (one session per port, kind, source and destination). Nothing is
// filtered: unknown subjects come out as transfers like any other.
class TransferDecoder {
public:
    static constexpr size_t kMaxPayload = 1024;

    // Returns true and fills out when frame completed a transfer.
    bool feed(const hal::CanFrame& frame, DecodedTransfer& out);
    // Abandons transfers still in progress at the end of the capture (counted as timeouts).
    void finish(uint64_t end_us);

    const cyphal::ErrorCounters& errors() const { return errors_; }
    uint64_t error_frames() const { return errors_[cyphal::Error::ErrorFrame]; }

private:
    struct Slot {
        std::vector<uint8_t> buffer = std::vector<uint8_t>(kMaxPayload + 2);
        cyphal::RxSession session;
    };
    using Key = std::tuple<int, uint16_t, uint8_t, uint8_t>;
    std::map<Key, std::unique_ptr<Slot>> sessions_;
    cyphal::ErrorCounters errors_;
};

}  // namespace cantool
