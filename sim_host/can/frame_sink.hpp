#pragma once
#include "hal/can_bus.hpp"

namespace simcan {

// Anything that records frames seen on a bus: pcap and candump writers, tests.
class FrameSink {
public:
    virtual ~FrameSink() = default;
    virtual void write(const hal::CanFrame& frame) = 0;
};

}  // namespace simcan
