#include "firmware/app/task_table.hpp"

#include "firmware/modules/base_rate.hpp"

namespace app {

// The whole schedule of the vehicle, one row a task. Order is execution order within a tick:
// inputs first, then estimation, control and outputs, then the target chain, the mission logic,
// telemetry, the console and the logger. kBase rows run every tick; the others at their module's rate (the
// rate each module's own discretisation assumes). budget_us is a Cortex-M4F at 168 MHz's: the
// worst run of the task over the HIL missions (the ARM image under QEMU -icount, instructions
// counted, seed 1; README "The tick on the target") taken as one instruction a cycle, times 1.5,
// rounded up. The console and the logger keep theirs: a command's or a log's cost is the user's.
size_t build_task_table(FlightApp& a, core::TaskDef* table, size_t capacity) {
    using namespace modules;
    constexpr uint16_t kBase = kBaseRateHz;
    FlightStack& s = a.stack();
    const core::TaskDef tasks[] = {
        //       name               object              method                                              rate_hz                                           budget_us
        DC_TASK("io", a, &FlightApp::run_io, kBase, 50),
        DC_TASK("sensors", s, &FlightStack::read_sensors, kBase, 20),
        DC_TASK("estimator", s.estimator, &estimator::EstimatorModule::update, kBase, 750),
        DC_TASK("control", s.control, &control::ControlModule::update, kBase, 400),
        DC_TASK("outputs", s, &FlightStack::write_outputs, kBase, 30),
        DC_TASK("land_detector", s.land_detector, &land_detector::LandDetectorModule::update, land_detector::LandDetectorModule::kRateHz, 10),
        DC_TASK("detection", s.detection, &detection::DetectionModule::update, detection::DetectionModule::kRateHz, 350),
        DC_TASK("tracking", s.tracking, &tracking::TrackingModule::update, tracking::TrackingModule::kRateHz, 250),
        DC_TASK("gimbal", s.gimbal, &gimbal::GimbalModule::update, gimbal::GimbalModule::kRateHz, 50),
        DC_TASK("position_control", s.position_control, &position_control::PositionControlModule::update, position_control::PositionControlModule::kRateHz, 30),
        DC_TASK("trajectory", s.trajectory, &position_control::TrajectoryModule::update, position_control::TrajectoryModule::kRateHz, 120),
        DC_TASK("sonar_landing", s.sonar_landing, &sonar_landing::SonarLandingModule::update, sonar_landing::SonarLandingModule::kRateHz, 270),
        DC_TASK("following", s.following, &following::FollowingModule::update, following::FollowingModule::kRateHz, 150),
        DC_TASK("failsafe", s.failsafe, &failsafe::FailsafeModule::update, failsafe::FailsafeModule::kRateHz, 30),
        DC_TASK("mission", s.mission, &mission::MissionModule::update, mission::MissionModule::kRateHz, 140),
        DC_TASK("telemetry", s, &FlightStack::send_telemetry, 10, 70),
        DC_TASK("mavlink", s.mavlink, &mavlink_link::MavlinkModule::update, mavlink_link::MavlinkModule::kRateHz, 320),
        DC_TASK("console", a, &FlightApp::run_console, 50, 500),
        // Last, so that it sees every publication of the tick.
        DC_TASK("logger", a, &FlightApp::run_logger, kBase, 300),
    };
    static_assert(estimator::EstimatorModule::kRateHz == kBase && control::ControlModule::kRateHz == kBase,
                  "the estimator and the control loop run every tick");
    const size_t n = sizeof(tasks) / sizeof(tasks[0]);
    if (n > capacity) return 0;
    for (size_t k = 0; k < n; ++k) table[k] = tasks[k];
    return n;
}

}  // namespace app
