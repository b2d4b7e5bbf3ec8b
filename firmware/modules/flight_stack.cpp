#include "firmware/modules/flight_stack.hpp"

#include <cmath>

#include "firmware/core/log.hpp"

namespace modules {
namespace {

// What the flight stack makes sure of in a sample, whatever the driver: nothing, for most.
template <class Sample>
void sanitise(Sample&) {}
void sanitise(hal::RangeSample& range) { range.valid = range.valid && std::isfinite(range.distance_m); }

// A registered CAN sensor's new sample, if it has one, to its topic.
template <class Sample, size_t Depth>
void publish_new(hal::SampleSource<Sample>* source, core::Topic<Sample, Depth>& topic) {
    Sample s;
    if (source == nullptr || !source->read(s)) return;
    sanitise(s);
    topic.publish(s);
}

}  // namespace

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
      failsafe({topics_, params, clock}),
      mavlink({topics_, params, clock}),
      dronecourse_{topics_.mission_command, topics_.gimbal_request, clock} {}

bool FlightStack::init() {
    // The position controller before the modules that use its parameters (kUses).
    const bool ok = estimator.init() && control.init() && land_detector.init() && position_control.init() &&
                    trajectory.init() && sonar_landing.init() && detection.init() && tracking.init() &&
                    gimbal.init() && following.init() && mission.init() && failsafe.init() &&
                    mavlink.init();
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
    // Each sample is its topic's message (firmware/msg): read it, publish it.
    msg::SensorImu imu;
    if (devices_->imu.read(imu)) topics_.sensor_imu.publish(imu);
    msg::SensorPositionFix fix;
    if (devices_->position_fix.read(fix)) topics_.sensor_position_fix.publish(fix);
    msg::SensorMag mag;
    if (devices_->magnetometer != nullptr && devices_->magnetometer->read(mag)) topics_.sensor_mag.publish(mag);
#define FLIGHT_STACK_READ_SENSOR(name, Sample, topic) publish_new(devices_->sensors.name, topics_.topic);
    HAL_CAN_SENSORS(FLIGHT_STACK_READ_SENSOR)
#undef FLIGHT_STACK_READ_SENSOR
    msg::TargetPositionImage image;
    if (devices_->camera.read(image)) topics_.target_position_image.publish(image);
    const msg::GimbalStatus angles = devices_->gimbal.status();
    // A new reading, or the gimbal gone silent (the driver says so with the old reading's time).
    const msg::GimbalStatus& last = topics_.gimbal_status.latest();
    if (angles.timestamp_us != last.timestamp_us || angles.online != last.online) topics_.gimbal_status.publish(angles);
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
