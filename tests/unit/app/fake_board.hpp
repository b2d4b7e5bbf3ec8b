#pragma once
#include "fakes.hpp"
#include "hal/board.hpp"

// A board whose devices deliver nothing: enough to boot the application and drive its console.
struct NullImu : hal::Imu {
    bool read(hal::ImuSample&) override { return false; }
};
struct NullPositionFix : hal::PositionFix {
    bool read(hal::PositionFixSample&) override { return false; }
};
struct RecordingMotors : hal::Motors {
    hal::MotorCommand last;
    int writes = 0;
    void write(const hal::MotorCommand& c) override {
        last = c;
        ++writes;
    }
};
struct NullCamera : hal::Camera {
    bool read(hal::CameraDetection&) override { return false; }
};
struct NullRange : hal::RangeFinder {
    bool read(hal::RangeSample&) override { return false; }
};
struct NullGimbal : hal::Gimbal {
    float pitch = 0, yaw = 0;
    void command(float p, float y) override {
        pitch = p;
        yaw = y;
    }
    hal::GimbalStatus status() const override { return {}; }
};
struct CountingIo : hal::IoService {
    int calls = 0;
    void service(uint64_t) override { ++calls; }
};

struct FakeBoard {
    FakeClock clock;
    FakeSerial serial;
    RamParamStore store;
    NullImu imu;
    NullPositionFix fix;
    RecordingMotors motors;
    NullCamera camera;
    NullRange range;
    NullGimbal gimbal;
    CountingIo io;
    hal::Platform platform{clock, serial, store, "test board"};
    hal::Devices devices{imu, fix, motors, camera, gimbal, io};

    FakeBoard() { devices.sensors.sonar = &range; }
    void advance_us(uint64_t us) { clock.now += us; }
};
