#include "firmware/modules/flight_stack.hpp"

#include <cmath>

#include "firmware/core/log.hpp"

namespace modules {

FlightStack::FlightStack(const hal::Clock& clock, core::ParamRegistry& params)
    : clock_(clock),
      estimator({topics_, params, clock}),
      control({topics_, params, clock}),
      land_detector({topics_, params, clock}),
      position_control({topics_, params, clock}),
      trajectory({topics_, params, clock}),
      sonar_landing({topics_, params, clock}),
      detection({topics_, params, clock}),
      tracking({topics_, params, clock}),
      gimbal({topics_, params, clock}),
      following({topics_, params, clock}),
      mission({topics_, params, clock}),
      dronecourse_{topics_.mission_command, topics_.gimbal_request, clock} {}

bool FlightStack::init() {
    // The position controller before the modules that use its parameters (kUses).
    const bool ok = estimator.init() && control.init() && land_detector.init() && position_control.init() &&
                    trajectory.init() && sonar_landing.init() && detection.init() && tracking.init() &&
                    gimbal.init() && following.init() && mission.init();
    if (!ok) DC_LOG_ERROR("flight", "a module's parameter table was rejected");
    return ok;
}

void FlightStack::send_telemetry() {
    if (devices_->telemetry == nullptr) return;
    const msg::TargetPositionNedFiltered& t = topics_.target_position_ned_filtered.latest();
    const bool track = t.initialised && t.corrections > 0;
    if (!track && !telemetry_had_track_) return;  // nothing to tell, and nothing was told
    telemetry_had_track_ = track;
    hal::TargetTelemetry e;
    e.timestamp_us = t.timestamp_us;
    for (int i = 0; i < 3; ++i) {
        e.position_m[i] = t.position_m[i];
        e.velocity_m_s[i] = t.velocity_m_s[i];
        e.var_position_m2[i] = t.var_position_m2[i];
    }
    e.valid = track;
    devices_->telemetry->send_target(e, clock_.now_us());
}

void FlightStack::read_sensors() {
    hal::ImuSample imu;
    if (devices_->imu.read(imu)) {
        msg::SensorImu m;
        m.timestamp_us = imu.timestamp_us;
        for (int i = 0; i < 3; ++i) {
            m.gyro_rad_s[i] = imu.gyro_rad_s[i];
            m.accel_m_s2[i] = imu.accel_m_s2[i];
        }
        topics_.sensor_imu.publish(m);
    }
    hal::PositionFixSample fix;
    if (devices_->position_fix.read(fix)) {
        msg::SensorPositionFix m;
        m.timestamp_us = fix.timestamp_us;
        for (int i = 0; i < 3; ++i) {
            m.position_m[i] = fix.position_m[i];
            m.velocity_m_s[i] = fix.velocity_m_s[i];
        }
        m.position_std_m = fix.position_std_m;
        m.velocity_std_m_s = fix.velocity_std_m_s;
        m.valid = fix.valid;
        topics_.sensor_position_fix.publish(m);
    }
    hal::MagSample mag;
    if (devices_->magnetometer != nullptr && devices_->magnetometer->read(mag)) {
        msg::SensorMag m;
        m.timestamp_us = mag.timestamp_us;
        for (int i = 0; i < 3; ++i) m.field_gauss[i] = mag.field_gauss[i];
        topics_.sensor_mag.publish(m);
    }
    hal::RangeSample range;
    if (devices_->range_finder.read(range)) {
        msg::DistanceSensor m;
        m.timestamp_us = range.timestamp_us;
        m.current_distance_m = range.distance_m;
        m.min_distance_m = range.min_range_m;
        m.max_distance_m = range.max_range_m;
        m.valid = range.valid && std::isfinite(range.distance_m);
        topics_.distance_sensor.publish(m);
    }
    hal::CameraDetection det;
    if (devices_->camera.read(det)) {
        msg::TargetPositionImage m;
        m.timestamp_us = det.timestamp_us;
        m.u_px = det.u_px;
        m.v_px = det.v_px;
        m.distance_m = det.distance_m;
        m.var_u_px2 = det.var_u_px2;
        m.var_v_px2 = det.var_v_px2;
        m.var_distance_m2 = det.var_distance_m2;
        m.gimbal_pitch_rad = det.gimbal_pitch_rad;
        m.gimbal_yaw_rad = det.gimbal_yaw_rad;
        topics_.target_position_image.publish(m);
    }
    const hal::GimbalStatus gs = devices_->gimbal.status();
    if (gs.timestamp_us != topics_.gimbal_status.latest().timestamp_us) {
        msg::GimbalStatus m;
        m.timestamp_us = gs.timestamp_us;
        m.pitch_rad = gs.pitch_rad;
        m.yaw_rad = gs.yaw_rad;
        m.online = gs.online;
        topics_.gimbal_status.publish(m);
    }
}

void FlightStack::write_outputs() {
    const msg::ActuatorOutputs& out = topics_.actuator_outputs.latest();
    hal::MotorCommand cmd;
    cmd.timestamp_us = clock_.now_us();
    cmd.armed = out.armed;
    for (int i = 0; i < hal::MotorCommand::kCount; ++i) {
        const float t = out.throttle[i];
        cmd.throttle[i] = out.armed && std::isfinite(t) ? std::fmax(0.f, std::fmin(1.f, t)) : 0.f;
    }
    devices_->motors.write(cmd);
    if (topics_.gimbal_command.generation() != 0) {
        const msg::GimbalCommand& g = topics_.gimbal_command.latest();
        devices_->gimbal.command(g.pitch_rad, g.yaw_rad);
    }
}

}  // namespace modules
