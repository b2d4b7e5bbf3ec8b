#pragma once
#include <cstdint>

#include "drivers/camera/cyphal_camera.hpp"
#include "drivers/cyphal/node.hpp"
#include "hal/camera.hpp"

namespace simcan {

// The simulator as the vehicle's camera node: the camera model's detections of the target go
// out as dronecourse.vision.Detection.1.0 (capture time and gimbal angles included), plus the
// node's heartbeat. A frame without the target publishes nothing, as a vision pipeline would.
class SimCameraNode {
public:
    SimCameraNode(hal::CanBus& bus, const camera::CyphalCameraConfig& subject);

    void publish(const hal::CameraDetection& detection, uint64_t now_us);
    void service(uint64_t now_us) { node_.service(now_us); }

    uint32_t published() const { return published_; }

private:
    cyphal::Node node_;
    int pub_ = -1;
    uint32_t published_ = 0;
};

}  // namespace simcan
