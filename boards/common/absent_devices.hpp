#pragma once
#include "hal/board.hpp"
#include "hal/gimbal.hpp"
#include "hal/imu.hpp"
#include "hal/motors.hpp"
#include "hal/position_fix.hpp"
#include "hal/range_finder.hpp"

namespace boards {

// Stand-ins for devices a board does not have (yet): they report no data, ever, so the
// firmware sees exactly what it would see with the device unplugged: no samples, invalid
// readings, an offline gimbal. Motor commands go nowhere, and are counted so `top`-style
// diagnostics can show the firmware did try.
class AbsentImu : public hal::Imu {
public:
    bool read(hal::ImuSample&) override { return false; }
};

class AbsentPositionFix : public hal::PositionFix {
public:
    bool read(hal::PositionFixSample&) override { return false; }
};

class AbsentRangeFinder : public hal::RangeFinder {
public:
    bool read(hal::RangeSample& out) override {
        out = hal::RangeSample{};  // valid = false
        return false;
    }
};

class AbsentGimbal : public hal::Gimbal {
public:
    void command(float, float) override {}
    hal::GimbalStatus status() const override { return hal::GimbalStatus{}; }  // online = false
};

class AbsentMotors : public hal::Motors {
public:
    void write(const hal::MotorCommand&) override { ++commands_dropped_; }
    unsigned commands_dropped() const { return commands_dropped_; }

private:
    unsigned commands_dropped_ = 0;
};

class NoIo : public hal::IoService {
public:
    void service(uint64_t) override {}
};

}  // namespace boards
