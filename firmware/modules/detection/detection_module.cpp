#include "firmware/modules/detection/detection_module.hpp"

#include "firmware/core/log.hpp"
#include "firmware/modules/detection/ray_plane.hpp"

namespace detection {

namespace {
constexpr core::ParamField<DetectionModule::Params> kParams[] = {
    core::param(&DetectionModule::Params::hfov, "CAM_HFOV", 1.0f, 0.1f, 3.f, "rad", "camera horizontal field of view"),
    core::param(&DetectionModule::Params::width, "CAM_WIDTH", 640.f, 16.f, 8192.f, "px", "image width"),
    core::param(&DetectionModule::Params::height, "CAM_HEIGHT", 480.f, 16.f, 8192.f, "px", "image height"),
    core::param(&DetectionModule::Params::plane_en, "DET_PLANE_EN", 1.f, 0.f, 1.f, "", "intersect rays with the sonar-measured bed plane (0 off)"),
    core::param(&DetectionModule::Params::bed_radius, "DET_BED_RADIUS", 0.5f, 0.05f, 2.f, "m", "sonar reads the bed within this of the track's centre"),
    core::param(&DetectionModule::Params::plane_sd, "DET_PLANE_SD", 0.05f, 0.005f, 2.f, "m", "uncertainty of the measured bed height"),
    core::param(&DetectionModule::Params::plane_rng, "DET_PLANE_RNG", 3.f, 0.1f, 10.f, "m", "longest sonar reading taken as one of the bed"),
};
}  // namespace

DetectionModule::DetectionModule(const modules::ModuleContext& c)
    : image_(c.topics.target_position_image), attitude_(c.topics.vehicle_attitude),
      position_(c.topics.vehicle_local_position), sonar_(c.topics.distance_sensor),
      track_(c.topics.target_position_ned_filtered), out_(c.topics.target_position_ned), registry_(c.params),
      clock_(c.clock) {}

bool DetectionModule::init() { return params_.add(registry_, kParams, p_); }

void DetectionModule::refresh_params() {
    if (!params_.changed()) return;
    camera_ = make_camera(params_.get(p_.hfov), params_.get(p_.width), params_.get(p_.height));
    plane_enabled_ = params_.get(p_.plane_en) != 0;
    BedPlane::Config c;
    c.radius_m = params_.get(p_.bed_radius);
    c.sd_m = params_.get(p_.plane_sd);
    c.max_range_m = params_.get(p_.plane_rng);
    plane_.configure(c);
}

void DetectionModule::update() {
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

void DetectionModule::record_pose() {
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

void DetectionModule::observe_bed() {
    msg::DistanceSensor ds;
    if (!sonar_.update(ds) || !position_.published() || !attitude_.published() || !track_.published()) return;
    const msg::VehicleLocalPosition& pos = position_.peek();
    const msg::VehicleAttitude& att = attitude_.peek();
    const msg::TargetPositionNedFiltered& t = track_.peek();
    if (!pos.valid) return;
    const Eigen::Quaternionf q = Eigen::Quaternionf(att.q[0], att.q[1], att.q[2], att.q[3]).normalized();
    BedPlane::Reading r;
    r.sonar_valid = ds.valid;
    r.sonar_distance_m = ds.distance_m;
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
