#pragma once
#include <cstdint>

#include "hal/can_bus.hpp"

namespace simcan {

// Joins two buses frame for frame, e.g. a virtual bus endpoint and a SocketCAN interface, so
// candump or a real node sees the simulated network live (`dronecourse-sitl --can
// socketcan:vcan0`). pump() moves what is pending in both directions; a frame the other side
// refuses is counted and dropped (the simulation never waits on a real interface).
class CanBridge {
public:
    CanBridge(hal::CanBus& a, hal::CanBus& b) : a_(a), b_(b) {}
    void pump() {
        hal::CanFrame f;
        for (int i = 0; i < kMaxPerPump && a_.receive(f); ++i) {
            if (b_.send(f)) ++a_to_b_;
            else ++dropped_;
        }
        for (int i = 0; i < kMaxPerPump && b_.receive(f); ++i) {
            if (a_.send(f)) ++b_to_a_;
            else ++dropped_;
        }
    }
    uint64_t forwarded_a_to_b() const { return a_to_b_; }
    uint64_t forwarded_b_to_a() const { return b_to_a_; }
    uint64_t dropped() const { return dropped_; }

private:
    static constexpr int kMaxPerPump = 1024;
    hal::CanBus& a_;
    hal::CanBus& b_;
    uint64_t a_to_b_ = 0;
    uint64_t b_to_a_ = 0;
    uint64_t dropped_ = 0;
};

}  // namespace simcan
