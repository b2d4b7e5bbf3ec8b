#pragma once

namespace hal {

// A sensor seen from the firmware: it hands over samples, each once. Every CAN sensor of the
// registration (hal/can_sensors.hpp) is one of these, whatever sits behind it: a Cyphal driver,
// the simulator's latch, a fake in a test.
template <class Sample>
class SampleSource {
public:
    virtual ~SampleSource() = default;
    // True when a sample newer than at the previous call was written to out.
    virtual bool read(Sample& out) = 0;
};

}  // namespace hal
