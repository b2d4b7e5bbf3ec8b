#pragma once
#include <deque>
#include <vector>

#include "hal/can_bus.hpp"

// A bus for unit tests: sent frames are recorded, received frames are whatever the test queued.
class FakeCanBus : public hal::CanBus {
public:
    bool send(const hal::CanFrame& frame) override {
        if (refuse_sends) {
            ++counters_.tx_dropped;
            return false;
        }
        sent.push_back(frame);
        ++counters_.tx_frames;
        return true;
    }
    bool receive(hal::CanFrame& frame) override {
        if (inbox.empty()) {
            return false;
        }
        frame = inbox.front();
        inbox.pop_front();
        ++counters_.rx_frames;
        return true;
    }
    hal::CanBusCounters counters() const override { return counters_; }

    std::vector<hal::CanFrame> sent;
    std::deque<hal::CanFrame> inbox;
    bool refuse_sends = false;

private:
    hal::CanBusCounters counters_;
};
