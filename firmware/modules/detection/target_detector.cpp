#include "firmware/modules/detection/target_detector.hpp"

#include "firmware/core/log.hpp"
#include "firmware/modules/detection/ray_plane.hpp"

namespace detection {

namespace {
enum Param : int { kHfov, kWidth, kHeight, kPlaneEnable, kBedRadius, kPlaneSd, kPlaneRange };
const core::ParamDef kParams[] = {
    {"CAM_HFOV", core::ParamType::Float, 1.0f, 0.1f, 3.f, "rad", "camera horizontal field of view"},
    {"CAM_WIDTH", core::ParamType::Float, 640.f, 16.f, 8192.f, "px", "image width"},
    {"CAM_HEIGHT", core::ParamType::Float, 480.f, 16.f, 8192.f, "px", "image height"},
    {"DET_PLANE_EN", core::ParamType::Int32, 1.f, 0.f, 1.f, "", "intersect rays with the sonar-measured bed plane (0 off)"},
    {"DET_BED_RADIUS", core::ParamType::Float, 0.5f, 0.05f, 2.f, "m", "sonar reads the bed within this of the track's centre"},
    {"DET_PLANE_SD", core::ParamType::Float, 0.05f, 0.005f, 2.f, "m", "uncertainty of the measured bed height"},
    {"DET_PLANE_RNG", core::ParamType::Float, 3.f, 0.1f, 10.f, "m", "longest sonar reading taken as one of the bed"},
};
static_assert(sizeof(kParams) / sizeof(kParams[0]) == kPlaneRange + 1, "one handle per parameter");
}  // namespace

TargetDetector::TargetDetector(const Topics& t, core::ParamRegistry& params, const hal::Clock& clock)
    : image_(t.image),
      attitude_(t.attitude),
      position_(t.position),
      sonar_(t.sonar),
      track_(t.track),
      out_(t.out),
      registry_(params),
      clock_(clock) {}

bool TargetDetector::init() { return table_.add(registry_, kParams, handles_); }

void TargetDetector::refresh_params() {
    if (!table_.changed()) return;
    camera_ = make_camera(table_.f(handles_[kHfov]), table_.f(handles_[kWidth]), table_.f(handles_[kHeight]));
    plane_enabled_ = table_.i(handles_[kPlaneEnable]) != 0;
    BedPlane::Config c;
    c.radius_m = table_.f(handles_[kBedRadius]);
    c.sd_m = table_.f(handles_[kPlaneSd]);
    c.max_range_m = table_.f(handles_[kPlaneRange]);
    plane_.configure(c);
}

void TargetDetector::update() {
    refresh_params();
    record_pose();
    observe_bed();
    msg::TargetPositionImage img;
    if (!image_.update(img)) return;
    const ImageMeasurement m{img.u_px, img.v_px, img.distance_m, img.var_u_px2, img.var_v_px2, img.var_distance_m2};
    const uint64_t exposure_us = img.timestamp_us != 0 ? img.timestamp_us : clock_.now_us();
    PoseHistory::Pose at_exposure;
    if (!measurement_is_plausible(m) || !std::isfinite(img.gimbal_pitch_rad) || !std::isfinite(img.gimbal_yaw_rad) ||
        !history_.at(exposure_us, at_exposure)) {
        // Implausible, before the vehicle had a pose, or older than the pose history reaches.
        ++rejected_;
        if (rejected_ == 1 || rejected_ % 100 == 0) DC_LOG_WARN("detection", "detections dropped: %lu", static_cast<unsigned long>(rejected_));
        return;
    }
    CameraPose pose;
    pose.q_body_to_ned = at_exposure.q_body_to_ned;
    pose.vehicle_position_ned = at_exposure.position_ned;
    pose.gimbal_pitch_rad = img.gimbal_pitch_rad;
    pose.gimbal_yaw_rad = img.gimbal_yaw_rad;
    PointEstimate est = image_to_ned(camera_, m, pose);
    if (plane_enabled_ && plane_.known()) {
        PointEstimate on_plane;
        if (intersect_with_plane(camera_, m, pose, plane_.down_m(), plane_.var_m2(), on_plane)) {
            est = on_plane;
            ++on_plane_;
        }
    }

    msg::TargetPositionNed out;
    out.timestamp_us = exposure_us;
    for (int i = 0; i < 3; ++i) {
        out.position_m[i] = est.position(i);
        for (int j = 0; j < 3; ++j) out.covariance_m2[3 * i + j] = est.covariance(i, j);
    }
    out_.publish(out);
    ++published_;
}

void TargetDetector::record_pose() {
    if (!position_.published() || !attitude_.published()) return;
    const msg::VehicleLocalPosition& pos = position_.peek();
    const msg::VehicleAttitude& att = attitude_.peek();
    if (!pos.valid) return;
    PoseHistory::Pose p;
    // The estimate's own instant when it has one, else now (the estimator publishes every tick).
    p.time_us = att.timestamp_us != 0 ? att.timestamp_us : clock_.now_us();
    p.q_body_to_ned = Eigen::Quaternionf(att.q[0], att.q[1], att.q[2], att.q[3]).normalized();
    p.position_ned = Eigen::Vector3f(pos.position_m[0], pos.position_m[1], pos.position_m[2]);
    if (p.q_body_to_ned.coeffs().allFinite() && p.position_ned.allFinite()) history_.push(p);
}

void TargetDetector::observe_bed() {
    msg::DistanceSensor ds;
    if (!sonar_.update(ds) || !position_.published() || !attitude_.published() || !track_.published()) return;
    const msg::VehicleLocalPosition& pos = position_.peek();
    const msg::VehicleAttitude& att = attitude_.peek();
    const msg::TargetPositionNedFiltered& t = track_.peek();
    if (!pos.valid) return;
    const Eigen::Quaternionf q = Eigen::Quaternionf(att.q[0], att.q[1], att.q[2], att.q[3]).normalized();
    BedPlane::Reading r;
    r.sonar_valid = ds.valid;
    r.sonar_distance_m = ds.current_distance_m;
    r.cos_tilt = q.toRotationMatrix()(2, 2);
    r.vehicle_down_m = pos.position_m[2];
    r.track_valid = t.valid;
    r.track_offset_m = std::hypot(pos.position_m[0] - t.position_m[0], pos.position_m[1] - t.position_m[1]);
    r.track_down_m = t.position_m[2];
    r.track_var_down_m2 = t.var_position_m2[2];
    const bool first = !plane_.known();
    if (plane_.observe(r) && first) DC_LOG_INFO("detection", "bed plane measured: %.2f m down", static_cast<double>(plane_.down_m()));
}

}  // namespace detection
