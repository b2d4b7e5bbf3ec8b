#pragma once
#include <cstdint>

#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/modules/detection/bed_plane.hpp"
#include "firmware/modules/detection/pinhole.hpp"
#include "firmware/modules/detection/pose_history.hpp"
#include "firmware/core/param_set.hpp"
#include "firmware/msg/distance_sensor.hpp"
#include "firmware/msg/target_position_image.hpp"
#include "firmware/msg/target_position_ned.hpp"
#include "firmware/msg/target_position_ned_filtered.hpp"
#include "firmware/msg/vehicle_attitude.hpp"
#include "firmware/msg/vehicle_local_position.hpp"
#include "hal/clock.hpp"
#include "firmware/modules/module_context.hpp"

namespace detection {

// The target detector task: each new target_position_image becomes a target_position_ned through
// the pinhole model, the gimbal angles of the capture and the vehicle's attitude and position at
// the exposure (PoseHistory: the detection arrives the camera's latency after it), with its
// covariance, stamped with the exposure time. Once the sonar has measured the cargo bed's height
// (BedPlane), the ray is intersected with the bed's plane and combined with the distance by
// their variances (intersect_with_plane). Implausible detections (non-finite, non-positive
// distance) and detections with no pose for their exposure are counted and dropped.
class DetectionModule {
public:
    // Every parameter of the module, named as the table in the .cpp names it.
    struct Params {
        core::FloatParam hfov;        // CAM_HFOV
        core::FloatParam width;       // CAM_WIDTH
        core::FloatParam height;      // CAM_HEIGHT
        core::IntParam plane_en;      // DET_PLANE_EN
        core::FloatParam bed_radius;  // DET_BED_RADIUS
        core::FloatParam plane_sd;    // DET_PLANE_SD
        core::FloatParam plane_rng;   // DET_PLANE_RNG
    };

    static constexpr uint16_t kRateHz = 20;

    explicit DetectionModule(const modules::ModuleContext& context);

    bool init();
    void update();

    uint32_t published() const { return published_; }
    uint32_t rejected() const { return rejected_; }
    uint32_t on_plane() const { return on_plane_; }  // published as ray-plane intersections
    const CameraModel& camera() const { return camera_; }
    const PoseHistory& history() const { return history_; }
    const BedPlane& bed_plane() const { return plane_; }

private:
    void refresh_params();
    void record_pose();
    void observe_bed();

    core::Subscription<msg::TargetPositionImage> image_;
    core::Subscription<msg::VehicleAttitude> attitude_;
    core::Subscription<msg::VehicleLocalPosition> position_;
    core::Subscription<msg::DistanceSensor> sonar_;
    core::Subscription<msg::TargetPositionNedFiltered> track_;
    core::Topic<msg::TargetPositionNed>& out_;
    core::ParamRegistry& registry_;
    const hal::Clock& clock_;
    core::ParamBinding params_;
    Params p_;
    CameraModel camera_;
    PoseHistory history_;
    BedPlane plane_;
    bool plane_enabled_ = true;
    uint32_t published_ = 0;
    uint32_t rejected_ = 0;
    uint32_t on_plane_ = 0;
};

}  // namespace detection
