#pragma once
#include <cstddef>
#include <cstdint>

namespace cyphal {

// Why a frame or transfer was refused. Each has a counter in the node, shown by `can`.
// Frame-level: the frame is dropped on its own. Transfer-level (marked T): a transfer that had
// started is abandoned, so each lost-but-seen transfer is counted exactly once.
enum class Error : uint8_t {
    NotExtended,     // 11-bit frame: not Cyphal
    RemoteFrame,     // RTR frames are not used by Cyphal
    ErrorFrame,      // controller error report
    EmptyFrame,      // no tail byte
    ReservedBit,     // reserved identifier bit set: a future protocol version
    AnonymousMulti,  // anonymous transfers must be single-frame
    ServiceIgnored,  // this node serves no services
    NoSubscriber,    // nobody subscribed to the subject
    StartToggle,     // a first frame must have toggle = 1
    MissedStart,     // continuation with no transfer in progress (its start was lost)
    BadToggle,       // T: toggle out of sequence (a frame was lost)
    ShortFrame,      // T: a non-final frame of a multi-frame transfer was not full
    Oversize,        // T: payload larger than the port's limit
    BadCrc,          // T: transfer CRC mismatch
    ShortTransfer,   // T: multi-frame transfer too short to hold its CRC
    Interrupted,     // T: a new transfer started before the previous one ended
    Timeout,         // T: transfer not completed within the transfer-ID timeout
    Duplicate,       // same transfer-ID again within the timeout (redundant copy)
    NoSessionSlot,   // every reassembly slot of the port is busy with other sources
    NodeTableFull,   // a heartbeat from one node too many
    NodeIdConflict,  // a frame from another node using this node's ID (misconfiguration)
    TxQueueFull,     // publish refused: the node's transmit queue had no room
    TxExpired,       // frame not sent within its deadline (bus-off or overloaded bus)
    TxTooLarge,      // publish refused: payload over the node's maximum
    Count
};

constexpr size_t kErrorCount = static_cast<size_t>(Error::Count);
const char* error_name(Error error);

struct ErrorCounters {
    uint32_t count[kErrorCount] = {};
    void add(Error e) { ++count[static_cast<size_t>(e)]; }
    uint32_t operator[](Error e) const { return count[static_cast<size_t>(e)]; }
    // Sum of the transfer-level counters: transfers seen in part and then abandoned.
    uint32_t abandoned_transfers() const;
};

}  // namespace cyphal
