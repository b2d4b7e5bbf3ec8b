#pragma once
#include <cstdint>

#include "hal/camera.hpp"
#include "sim_host/world/delay_line.hpp"
#include "sim_host/world/frames.hpp"
#include "sim_host/world/pinhole.hpp"
#include "sim_host/world/rng.hpp"
#include "sim_host/world/schedule.hpp"
#include "sim_host/world/profiled.hpp"

namespace sim {

// Faults of the vision pipeline (all off by default). A rate above zero draws one uniform number
// per capture (and a false detection three more); at zero nothing is drawn.
struct CameraFaults {
    double miss_rate = 0.0;  // the target is in view but no detection comes out
    // A false detection in a capture: uniform in the image, at the distance where that pixel's
    // ray meets the ground (uniform in the camera's range when it does not within it); it takes
    // the place of a true detection of the same capture, as a pipeline reporting one blob would.
    double false_rate = 0.0;
};

struct CameraConfig {
    double rate_hz = 2.0;
    double hfov_rad = 1.0;
    double width_px = 640;
    double height_px = 480;
    double pixel_noise_px = 4.0;  // standard deviation on u and on v
    double distance_noise = 0.1;  // standard deviation as a fraction of the distance
    double min_range_m = 0.3;
    double max_range_m = 80.0;
    double delay_s = 0.1;  // exposure to delivery: image processing and transport
    CameraFaults faults;
};

// The course's "vision pipeline": at each capture, if the target point projects inside the image
// and lies within range, a detection with Gaussian noise on u, v and distance, the variances of
// that noise (the distance variance from the true distance), and the gimbal angles at capture.
// The camera sits at the vehicle's centre (as the course assumes). A detection is handed out
// delay_s after its exposure, stamped with the exposure time, as a real pipeline delivers it.
class CameraModel {
public:
    CameraModel(const CameraConfig& config, Rng& rng);

    // Noise-free projection; false when the target is not visible.
    bool observe(const Vec3& vehicle_position_ned, const Mat3& vehicle_attitude, double gimbal_pitch,
                 double gimbal_yaw, const Vec3& target_ned, double& u, double& v,
                 double& distance) const;

    // True when a detection falls due in this step (out then holds it); captures are taken on
    // the schedule and seen with the pose and gimbal angles of their exposure.
    SIM_PROFILED bool step(uint64_t now_us, const Vec3& vehicle_position_ned, const Mat3& vehicle_attitude,
                           double gimbal_pitch, double gimbal_yaw, const Vec3& target_ned,
                           hal::CameraDetection& out);
    // Whether step(now_us, ...) takes a capture, that is whether it reads target_ned at all.
    bool capture_due(uint64_t now_us) const { return schedule_.pending(now_us); }

    const PinholeCamera& pinhole() const { return pinhole_; }
    uint32_t captures() const { return captures_; }
    uint32_t missed() const { return missed_; }
    uint32_t false_detections() const { return false_detections_; }

private:
    // One exposure: the noisy detection, false when the target is not in view.
    bool capture(uint64_t now_us, const Vec3& vehicle_position_ned, const Mat3& vehicle_attitude,
                 double gimbal_pitch, double gimbal_yaw, const Vec3& target_ned, hal::CameraDetection& out);
    // A false detection of one capture (the camera's pose from the vehicle and gimbal).
    hal::CameraDetection false_detection(uint64_t now_us, const Vec3& vehicle_position_ned, const Mat3& ned_from_camera,
                                         double gimbal_pitch, double gimbal_yaw);

    CameraConfig config_;
    PinholeCamera pinhole_;
    Rng& rng_;
    Schedule schedule_;
    uint32_t captures_ = 0;
    uint32_t missed_ = 0;
    uint32_t false_detections_ = 0;
    uint64_t delay_us_ = 0;
    // Enough for the largest delay (SIM_CAM_DELAY 0.5 s) at the highest rate (SIM_CAM_RATE 30 Hz).
    DelayLine<hal::CameraDetection, 16> pending_;
};

}  // namespace sim
