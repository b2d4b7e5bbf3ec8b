#pragma once
#include <cstddef>
#include <cstdint>

#include "hal/can_bus.hpp"
#include "hal/clock.hpp"

namespace socketcan {

// hal::CanBus on a Linux SocketCAN interface (vcan0, can0): a raw, non-blocking socket with
// error frames subscribed. Error frames are not returned by receive(); they are counted, and
// bus-off / restarted reports drive counters().bus_off. The only driver allowed Linux headers.
class SocketCanBus : public hal::CanBus {
public:
    SocketCanBus() = default;
    ~SocketCanBus() override;
    SocketCanBus(const SocketCanBus&) = delete;
    SocketCanBus& operator=(const SocketCanBus&) = delete;

    // Opens and binds. On failure returns false and writes one line saying what is wrong and
    // what to do (no CAN in the kernel, no such interface, interface down, permission).
    // clock, when given, stamps received frames with mission time; otherwise they carry the
    // kernel's receive time in microseconds since the epoch.
    bool open(const char* interface_name, char* error, size_t error_capacity, const hal::Clock* clock = nullptr);
    bool is_open() const { return fd_ >= 0; }
    void close();

    bool send(const hal::CanFrame& frame) override;
    bool receive(hal::CanFrame& frame) override;
    hal::CanBusCounters counters() const override { return counters_; }

    uint32_t controller_problems() const { return controller_problems_; }

private:
    int fd_ = -1;
    const hal::Clock* clock_ = nullptr;
    hal::CanBusCounters counters_;
    uint32_t controller_problems_ = 0;
};

}  // namespace socketcan
