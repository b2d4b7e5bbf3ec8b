#pragma once
#include "hal/can_bus.hpp"
#include "sim_host/can/frame_sink.hpp"

namespace simcan {

// Wraps any hal::CanBus (SocketCAN, SLCAN, an endpoint) and copies every frame sent through it
// and received from it to a sink: a capture of one node's view of a real bus. Sent frames carry
// the caller's timestamp (the requested send time).
class TappedCanBus : public hal::CanBus {
public:
    TappedCanBus(hal::CanBus& inner, FrameSink& sink) : inner_(inner), sink_(sink) {}
    bool send(const hal::CanFrame& frame) override {
        const bool ok = inner_.send(frame);
        if (ok) sink_.write(frame);
        return ok;
    }
    bool receive(hal::CanFrame& frame) override {
        const bool ok = inner_.receive(frame);
        if (ok) sink_.write(frame);
        return ok;
    }
    hal::CanBusCounters counters() const override { return inner_.counters(); }

private:
    hal::CanBus& inner_;
    FrameSink& sink_;
};

}  // namespace simcan
