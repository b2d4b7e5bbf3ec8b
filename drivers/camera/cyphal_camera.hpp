#pragma once
#include <cstdint>

#include "drivers/cyphal/node.hpp"
#include "drivers/cyphal_types/detection.hpp"
#include "hal/camera.hpp"

namespace camera {

struct CyphalCameraConfig {
    uint8_t source_node_id = 23;  // CAN_CAM_NODE; kAnySource accepts every publisher
    uint16_t subject_id = 1310;   // CAN_CAM_SUBJ: dronecourse.vision.Detection.1.0
    static constexpr uint8_t kAnySource = 0xFF;
};

// hal::Camera over Cyphal, for a camera node that runs its own vision pipeline and publishes
// detections of the target (and for the HIL set-up, where the simulator is that node). The
// detection keeps the capture timestamp and gimbal angles the camera node sent: they describe
// the image, which is older than the message. A transfer shorter than the (sealed) type is not
// a detection with zeros in it: it is counted and dropped. One detection is held until read; a
// newer one replaces it and the loss is counted (the camera publishes at a few hertz, the
// detection task reads faster).
class CyphalCamera : public hal::Camera {
public:
    CyphalCamera(cyphal::Node& node, const CyphalCameraConfig& config);
    bool subscribed() const { return subscribed_; }

    bool read(hal::CameraDetection& out) override;

    uint32_t detections() const { return detections_; }
    uint32_t truncated() const { return truncated_; }
    uint32_t overwritten() const { return overwritten_; }
    uint32_t ignored_sources() const { return ignored_sources_; }

private:
    static void on_transfer(void* context, const cyphal::Transfer& transfer);

    CyphalCameraConfig config_;
    bool subscribed_ = false;
    hal::CameraDetection latest_;
    bool fresh_ = false;
    uint32_t detections_ = 0;
    uint32_t truncated_ = 0;
    uint32_t overwritten_ = 0;
    uint32_t ignored_sources_ = 0;
};

}  // namespace camera
