#pragma once
#include <cstddef>

#include "boards/common/absent_devices.hpp"
#include "hal/camera.hpp"
#include "hal/can_network.hpp"
#include "hal/gimbal.hpp"
#include "hal/imu.hpp"
#include "hal/magnetometer.hpp"
#include "hal/motors.hpp"
#include "hal/position_fix.hpp"
#include "hal/range_finder.hpp"
#include "hal/telemetry.hpp"

namespace boards {

// A hal::Board holds references, fixed when the board and the application are built; the CAN
// drivers can only be built after the parameters are loaded. A slot is the stable object the
// Board refers to: it forwards to the driver once attached, and behaves as an absent device
// until then (or for good, if the driver is never built).
class RangeFinderSlot : public hal::RangeFinder {
public:
    void attach(hal::RangeFinder& device) { device_ = &device; }
    bool read(hal::RangeSample& out) override { return device_ ? device_->read(out) : absent_.read(out); }

private:
    hal::RangeFinder* device_ = nullptr;
    AbsentRangeFinder absent_;
};

class ImuSlot : public hal::Imu {
public:
    void attach(hal::Imu& device) { device_ = &device; }
    bool read(hal::ImuSample& out) override { return device_ && device_->read(out); }

private:
    hal::Imu* device_ = nullptr;
};

class PositionFixSlot : public hal::PositionFix {
public:
    void attach(hal::PositionFix& device) { device_ = &device; }
    bool read(hal::PositionFixSample& out) override { return device_ && device_->read(out); }

private:
    hal::PositionFix* device_ = nullptr;
};

class MagnetometerSlot : public hal::Magnetometer {
public:
    void attach(hal::Magnetometer& device) { device_ = &device; }
    bool read(hal::MagSample& out) override { return device_ && device_->read(out); }

private:
    hal::Magnetometer* device_ = nullptr;
};

class CameraSlot : public hal::Camera {
public:
    void attach(hal::Camera& device) { device_ = &device; }
    bool read(hal::CameraDetection& out) override { return device_ && device_->read(out); }

private:
    hal::Camera* device_ = nullptr;
};

// Sends before attach() go nowhere, as with no downlink.
class TelemetrySlot : public hal::Telemetry {
public:
    void attach(hal::Telemetry& device) { device_ = &device; }
    void send_target(const hal::TargetTelemetry& estimate, uint64_t now_us) override {
        if (device_) device_->send_target(estimate, now_us);
    }

private:
    hal::Telemetry* device_ = nullptr;
};

// Commands before attach() go nowhere, as to unplugged ESCs.
class MotorsSlot : public hal::Motors {
public:
    void attach(hal::Motors& device) { device_ = &device; }
    void write(const hal::MotorCommand& command) override {
        if (device_) device_->write(command);
    }

private:
    hal::Motors* device_ = nullptr;
};

class GimbalSlot : public hal::Gimbal {
public:
    void attach(hal::Gimbal& device) { device_ = &device; }
    void command(float pitch_rad, float yaw_rad) override {
        if (device_) device_->command(pitch_rad, yaw_rad);
    }
    hal::GimbalStatus status() const override { return device_ ? device_->status() : hal::GimbalStatus{}; }

private:
    hal::Gimbal* device_ = nullptr;
};

// Until attached: no nodes, no ports, zero counters.
class CanStatusSlot : public hal::CanNetworkStatus {
public:
    void attach(hal::CanNetworkStatus& status) { status_ = &status; }
    uint8_t local_node_id() const override { return status_ ? status_->local_node_id() : 0; }
    hal::CanBusCounters bus_counters() const override {
        return status_ ? status_->bus_counters() : hal::CanBusCounters{};
    }
    size_t node_count() const override { return status_ ? status_->node_count() : 0; }
    bool node(size_t i, hal::CanNodeInfo& out) const override { return status_ && status_->node(i, out); }
    size_t port_count() const override { return status_ ? status_->port_count() : 0; }
    bool port(size_t i, hal::CanPortInfo& out) const override { return status_ && status_->port(i, out); }
    size_t error_counter_count() const override { return status_ ? status_->error_counter_count() : 0; }
    bool error_counter(size_t i, hal::CanErrorCounter& out) const override {
        return status_ && status_->error_counter(i, out);
    }

private:
    hal::CanNetworkStatus* status_ = nullptr;
};

}  // namespace boards
