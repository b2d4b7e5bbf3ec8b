#pragma once
#include "hal/battery.hpp"
#include "hal/sample_source.hpp"
#include "hal/camera.hpp"
#include "hal/imu.hpp"
#include "hal/magnetometer.hpp"
#include "hal/motors.hpp"
#include "hal/position_fix.hpp"

namespace simhal {

// A sample handed over by the simulator, read once by the firmware: read() reports true only for
// a sample it has not returned before, as a driver's data-ready flag would.
template <class Sample>
class Latch {
public:
    void push(const Sample& s) {
        sample_ = s;
        fresh_ = true;
        ++pushed_;
    }
    bool take(Sample& out) {
        out = sample_;
        bool was_fresh = fresh_;
        fresh_ = false;
        return was_fresh;
    }
    unsigned long pushed() const { return pushed_; }

private:
    Sample sample_{};
    bool fresh_ = false;
    unsigned long pushed_ = 0;
};

class SimImu : public hal::Imu {
public:
    void push(const hal::ImuSample& s) { latch_.push(s); }
    bool read(hal::ImuSample& out) override { return latch_.take(out); }

private:
    Latch<hal::ImuSample> latch_;
};

class SimPositionFix : public hal::PositionFix {
public:
    void push(const hal::PositionFixSample& s) { latch_.push(s); }
    bool read(hal::PositionFixSample& out) override { return latch_.take(out); }

private:
    Latch<hal::PositionFixSample> latch_;
};

class SimMagnetometer : public hal::Magnetometer {
public:
    void push(const hal::MagSample& s) { latch_.push(s); }
    bool read(hal::MagSample& out) override { return latch_.take(out); }

private:
    Latch<hal::MagSample> latch_;
};

// Any sensor of the registration (hal/can_sensors.hpp) in the direct SITL.
template <class Sample>
class SimSource : public hal::SampleSource<Sample> {
public:
    void push(const Sample& s) { latch_.push(s); }
    bool read(Sample& out) override { return latch_.take(out); }

private:
    Latch<Sample> latch_;
};

using SimBattery = SimSource<hal::BatterySample>;

class SimCamera : public hal::Camera {
public:
    void push(const hal::CameraDetection& s) { latch_.push(s); }
    bool read(hal::CameraDetection& out) override { return latch_.take(out); }

private:
    Latch<hal::CameraDetection> latch_;
};

// Keeps the firmware's latest motor command for the simulator to apply at its next step.
class SimMotors : public hal::Motors {
public:
    void write(const hal::MotorCommand& c) override {
        last_ = c;
        ++writes_;
    }
    const hal::MotorCommand& last() const { return last_; }
    unsigned long writes() const { return writes_; }

private:
    hal::MotorCommand last_{};
    unsigned long writes_ = 0;
};

}  // namespace simhal
