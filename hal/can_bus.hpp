#pragma once
#include <cstdint>

namespace hal {

// A classic CAN 2.0 frame. id holds 11 or 29 bits; flags say which.
struct CanFrame {
    static constexpr uint32_t kExtendedFlag = 1u << 0;
    static constexpr uint32_t kRemoteFlag = 1u << 1;
    static constexpr uint32_t kErrorFlag = 1u << 2;  // a controller error report, not data

    uint64_t timestamp_us = 0;  // receive time (mission clock) or requested send time
    uint32_t id = 0;
    uint32_t flags = kExtendedFlag;
    uint8_t len = 0;  // 0..8
    uint8_t data[8] = {};

    bool extended() const { return (flags & kExtendedFlag) != 0; }
    bool remote() const { return (flags & kRemoteFlag) != 0; }
    bool error() const { return (flags & kErrorFlag) != 0; }
};

struct CanBusCounters {
    uint32_t tx_frames = 0;
    uint32_t rx_frames = 0;
    uint32_t tx_dropped = 0;    // send() refused: queue full, bus-off, link down
    uint32_t rx_overruns = 0;   // frames lost because the receive queue was full
    uint32_t error_frames = 0;  // error reports from the controller
    uint32_t bus_off_events = 0;
    bool bus_off = false;
};

// One CAN interface. Non-blocking: send() queues or refuses, receive() returns false when empty.
class CanBus {
public:
    virtual ~CanBus() = default;
    virtual bool send(const CanFrame& frame) = 0;
    virtual bool receive(CanFrame& frame) = 0;
    virtual CanBusCounters counters() const = 0;
};

}  // namespace hal
