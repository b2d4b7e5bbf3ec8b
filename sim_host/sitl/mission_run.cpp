#include "sim_host/sitl/mission_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

#include "firmware/core/topic.hpp"
#include "firmware/modules/failsafe/failsafe_module.hpp"
#include "firmware/modules/following/following_module.hpp"
#include "firmware/modules/sonar_landing/sonar_landing_module.hpp"
#include "firmware/msg/mission_status.hpp"
#include "firmware/msg/target_position_ned_filtered.hpp"
#include "firmware/msg/vehicle_local_position.hpp"
#include "sim_host/sitl/csv_log.hpp"
#include "sim_host/sitl/estimate_input.hpp"
#include "sim_host/sitl/referee.hpp"
#include "sim_host/sitl/sitl_vehicle.hpp"
#include "sim_host/sitl/ulog_file.hpp"

namespace sitl {

const char* start_command(MissionKind mission) {
    switch (mission) {
        case MissionKind::Full: return "dronecourse mission";
        case MissionKind::Waypoints: return "dronecourse waypoint_navigation";
        case MissionKind::SonarLanding: return "dronecourse sonar_landing";
        case MissionKind::TargetFollowing: return "dronecourse target_following";
        case MissionKind::Hover: return "dronecourse pos 0 0 -5";
    }
    return "";
}

RefereeConfig referee_config(const ParamLookup& param) {
    RefereeConfig rc;
    for (int i = 1; i <= 9; ++i) {
        const char axes[3] = {'X', 'Y', 'Z'};
        Eigen::Vector3d v;
        bool found = true;
        for (int a = 0; a < 3 && found; ++a) {
            char name[17];
            std::snprintf(name, sizeof(name), "TRJ_WP%d_%c", i, axes[a]);
            found = param(name, v[a]);
        }
        if (!found) break;
        rc.waypoints.push_back(v);
    }
    double count = 0, accept = 0;
    if (param("TRJ_WP_COUNT", count) && count >= 0 && static_cast<size_t>(count) < rc.waypoints.size()) {
        rc.waypoints.resize(static_cast<size_t>(count));
    }
    if (param("POS_ACCEPT_RAD", accept)) rc.acceptance_radius_m = accept;
    double follow = 0;
    if (param("FOL_HEIGHT", follow) && follow > 0) rc.follow_height_m = follow;
    double area_n = 0, area_e = 0, area_size = 0;
    if (param("SL_AREA_N", area_n) && param("SL_AREA_E", area_e)) rc.search_region_centre = Eigen::Vector2d(area_n, area_e);
    if (param("SL_AREA_SIZE", area_size)) rc.search_region_size_m = area_size;
    return rc;
}

RefereeInput truth_input(const sim::Simulation& sim, bool armed) {
    RefereeInput in = truth_input_without_truck(sim, armed);
    add_truck_truth(sim, in);
    return in;
}

RefereeInput truth_input_without_truck(const sim::Simulation& sim, bool armed) {
    RefereeInput in;
    const sim::VehicleState truth = sim.vehicle();
    const sim::VehicleContact contact = sim.vehicle_contact();
    in.t_s = sim.time_s();
    in.position_ned = truth.position_ned;
    in.velocity_ned = truth.velocity_ned;
    in.attitude_ned = Eigen::Quaterniond(truth.attitude);
    in.armed = armed;
    in.touching_ground = contact.ground;
    in.touching_platform = contact.platform;
    in.touching_truck_bed = contact.truck_bed;
    in.touching_truck_cab = contact.truck_cab;
    in.platform_centre_ned = sim.platform_top_centre_ned();
    return in;
}

void add_truck_truth(const sim::Simulation& sim, RefereeInput& in) {
    in.truck_bed_centre_ned = sim.truck().bed_top_centre_ned;
    in.truck_yaw_rad = sim.truck().yaw_rad;
    // The tracker estimates what the camera sees, the bed's top centre (the road-level point under
    // it is 1 m lower: scored against that, every track was at least 1 m off).
    in.truck_position_ned = sim.truck().bed_top_centre_ned;
    in.truck_velocity_ned = sim.truck().velocity_ned;
}

bool bed_in_view(const sim::Simulation& sim) {
    const sim::VehicleState v = sim.vehicle();
    const Eigen::Vector3d rel = sim.truck().bed_top_centre_ned - v.position_ned;
    const double range = rel.norm();
    if (!(range > 1e-9)) return false;
    // The same ray at a range the camera accepts: the projection does not change along it (the
    // camera sits at the vehicle's centre), only the range check would.
    const sim::CameraConfig& c = sim.config().camera;
    const Eigen::Vector3d target = v.position_ned + rel * (0.5 * (c.min_range_m + c.max_range_m) / range);
    double u = 0, px = 0, d = 0;
    return sim.camera_model().observe(v.position_ned, v.attitude, sim.gimbal_pitch(), sim.gimbal_yaw(), target, u, px, d);
}

void CameraWatch::fill(const sim::Simulation& sim, RefereeInput& in) {
    const uint32_t captures = sim.camera_captures();
    const uint32_t detections = sim.camera().count;
    in.camera_detection = detections != detections_;
    // A capture with the bed's centre nearer than the camera's minimum range is not one the
    // pointing can be judged on: the vehicle is on the bed, or a hand's breadth above it.
    // (The range only for a new capture: the truck's state is worked out when asked for.)
    in.camera_capture = captures != captures_ &&
                        (sim.truck().bed_top_centre_ned - sim.vehicle().position_ned).norm() >= sim.config().camera.min_range_m;
    if (in.camera_capture) in.truck_in_view = bed_in_view(sim);
    captures_ = captures;
    detections_ = detections;
}


double default_time_limit_s(MissionKind mission) {
    switch (mission) {
        case MissionKind::Full: return 900;
        case MissionKind::Waypoints: return 180;
        case MissionKind::SonarLanding:
        case MissionKind::TargetFollowing: return 420;
        case MissionKind::Hover: return 30;
    }
    return 300;
}

namespace {

// What the ULog should hold, from the topics' own counters (not from the logger), on stderr so
// that --json output stays one line: a reader of the file can check it against these.
void report_ulog(const char* path, app::FlightApp& app) {
    const core::UlogLogger& logger = app.logger();
    std::fprintf(stderr, "ulog: %s: %lu data messages\n", path, static_cast<unsigned long>(logger.written()));
    for (const core::TopicBase* t = app.topics().first(); t != nullptr; t = t->next()) {
        std::fprintf(stderr, "ulog: topic %s %lu\n", t->name(), static_cast<unsigned long>(t->generation()));
    }
}

}  // namespace

RunResult fly(const RunSettings& s) {
    VehicleSetup setup;
    setup.sim_config = s.sim_config;
    setup.seed = s.seed;
    setup.firmware_sets = s.firmware_sets;
    setup.interactive_console = s.options.console;
    setup.echo_console = false;
    setup.pcap = s.pcap;
    setup.candump = s.candump;
    setup.can_backend = s.options.can_backend;
    setup.vehicle_bus = s.options.vehicle_bus;
    setup.mavlink = mavlink_links(s.options);
    std::unique_ptr<SitlVehicle> vehicle;
    try {
        vehicle = std::make_unique<SitlVehicle>(setup);
    } catch (const std::invalid_argument& e) {
        throw SetupError(e.what());
    } catch (const std::runtime_error& e) {
        throw SetupError(e.what());
    }
    SitlVehicle& v = *vehicle;
    core::ParamRegistry& params = v.firmware().params();

    auto judge_config = [&params, &s]() {
        RefereeConfig c = referee_config([&params](const char* name, double& value) {
            core::ParamHandle h = params.find(name);
            if (!h.valid()) return false;
            value = params.get_float(h);
            return true;
        });
        c.outcome = s.sim_config.outcome;
        return c;
    };
    RefereeConfig rc = judge_config();
    auto referee = std::make_unique<Referee>(s.options.mission, rc);
    // Left to a ground station (--no-start), the mission may be uploaded before it starts: the
    // referee judges the waypoints the vehicle has when it leaves the ground.
    bool rejudge_at_start = s.options.no_start;

    std::unique_ptr<CsvLog> log;
    if (!s.options.log_path.empty()) {
        std::string error;
        log = std::make_unique<CsvLog>();
        if (!log->open(s.options.log_path, rc.waypoints, error)) throw SetupError(error);
    }

    std::unique_ptr<UlogFile> ulog;
    if (!s.options.ulog_path.empty()) {
        std::string error;
        ulog = std::make_unique<UlogFile>();
        if (!ulog->open(s.options.ulog_path, error) ||
            !ulog->start(v.firmware(), s.seed, mission_name(s.options.mission), error)) {
            throw SetupError(error);
        }
    }

    double limit = s.options.time_limit_s > 0 ? s.options.time_limit_s : default_time_limit_s(s.options.mission);
    // The firmware's own topics, typed: no lookup by name on every tick.
    const modules::FlightTopics& topics = v.firmware().stack().topics();
    if (!s.options.console && !s.options.no_start) v.command(start_command(s.options.mission));

    auto wall_start = std::chrono::steady_clock::now();
    msg::MissionPhase last_phase = msg::MissionPhase::Idle;
    HorizonWatch horizon;
    CameraWatch camera;
    double finish_at = -1;
    bool timed_out = false;
    for (;;) {
        v.tick();
        if (ulog) ulog->drain();
        const sim::Simulation& sim = v.sim();
        double t = sim.time_s();

        const msg::MissionStatus& status = topics.mission_status.latest();
        if (status.phase != last_phase) {
            if (s.progress) std::fprintf(s.progress, "[%7.1f s] phase %s\n", t, msg::phase_name(status.phase));
            last_phase = status.phase;
            if (rejudge_at_start && status.phase != msg::MissionPhase::Idle) {
                referee = std::make_unique<Referee>(s.options.mission, judge_config());
                rejudge_at_start = false;
            }
        }

        RefereeInput in = truth_input_without_truck(sim, v.motor_command().armed);
        const msg::TargetPositionNedFiltered& track = topics.target_position_ned_filtered.latest();
        if (track.valid) {  // a lost track that is only coasted is not scored
            in.tracker_valid = true;
            in.tracker_position_ned = Eigen::Vector3d(track.position_m[0], track.position_m[1], track.position_m[2]);
        }
        camera.fill(sim, in);
        if (topics.follower_status.generation() > 0) {
            const msg::PhaseReport& fr = topics.follower_status.latest();
            in.follower_aborts = static_cast<int>(fr.progress[following::FollowingModule::kProgressAborts]);
        }
        if (topics.sonar_landing_status.generation() > 0) {
            const msg::PhaseReport& sr = topics.sonar_landing_status.latest();
            using SL = sonar_landing::SonarLandingModule;
            in.sonar_descending = sr.state == static_cast<uint8_t>(sonar_landing::SonarLandingController::State::Descend);
            in.sonar_centre_estimate = Eigen::Vector2d(sr.progress[SL::kProgressNorth], sr.progress[SL::kProgressEast]);
            in.sonar_centre_sigma_m = sr.progress[SL::kProgressSigma];
        }
        in.estimate = navigation_estimate(topics);
        if (horizon.fresh(topics)) {
            in.horizon_fresh = true;
            in.horizon = horizon_estimate(topics.estimator_status.latest());
        }
        // The truck's state is worked out only for the instants the referee judges it at.
        if (referee->reads_truck(in)) add_truck_truth(sim, in);
        referee->observe(in);

        if (log) {
            SensorInputs sensors;
            if (topics.sensor_imu.generation() > 0) sensors.imu = &topics.sensor_imu.latest();
            if (topics.sensor_position_fix.generation() > 0) sensors.fix = &topics.sensor_position_fix.latest();
            if (topics.sensor_mag.generation() > 0) sensors.mag = &topics.sensor_mag.latest();
            log->write(v, &topics.vehicle_local_position.latest(), &topics.vehicle_attitude.latest(), &track, &status,
                       referee->estimation_errors(), sensors, in.follower_aborts);
        }

        if (finish_at < 0 && (referee->finished() || referee->failed())) finish_at = t + 1.0;
        if (finish_at >= 0 && t >= finish_at) break;
        // At the console the person flying decides when it ends, unless --time-limit said so.
        if (t >= limit && (!s.options.console || s.options.time_limit_s > 0)) {
            timed_out = true;
            break;
        }
        if (s.options.realtime) {
            auto due = wall_start + std::chrono::microseconds(static_cast<int64_t>(t / s.options.speed * 1e6));
            std::this_thread::sleep_until(due);
        }
    }
    double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    if (ulog) {
        std::string error;
        if (!ulog->finish(error)) throw SetupError(error);
        report_ulog(ulog->path(), v.firmware());
    }

    RunResult r;
    r.seed = s.seed;
    r.mission = s.options.mission;
    referee->fill(r, timed_out);
    if (topics.estimator_status.generation() > 0) {
        const msg::EstimatorStatus& es = topics.estimator_status.latest();
        r.nis_position_mean = es.nis_position_mean;
        r.nis_velocity_mean = es.nis_velocity_mean;
        r.nis_heading_mean = es.nis_heading_mean;
        r.accel_clipped = es.accel_clipped;
    }
    const sim::BatteryModel& battery = v.sim().battery_model();
    r.battery_used_mah = battery.drawn_ah() * 1000.0;
    r.battery_charge_left = battery.state_of_charge();
    r.battery_lowest_v = battery.lowest_voltage_v();
    r.battery_cut_off = battery.cut_off();
    const failsafe::FailsafeModule& fs = v.firmware().stack().failsafe;
    const size_t recorded = std::min(fs.event_count(), failsafe::FailsafeModule::kMaxEvents);
    for (size_t k = 0; k < recorded; ++k) {
        const failsafe::FailsafeModule::Event& e = fs.events()[k];
        r.failsafes.push_back(FailsafeEvent{static_cast<double>(e.time_ms) * 1e-3, msg::failsafe_condition_name(e.condition),
                                            e.cleared ? "cleared" : msg::failsafe_action_name(e.action)});
    }
    if (s.sim_config.can.any()) {
        const simcan::VirtualBusStats& bus = v.bus().stats();
        r.can.planned = true;
        r.can.delivered = bus.frames_delivered;
        r.can.dropped = bus.frames_dropped;
        r.can.corrupted_retransmitted = bus.frames_corrupted;
        r.can.corrupted_delivered = bus.frames_corrupted_delivered;
        r.can.flushed_bus_off = bus.frames_flushed_bus_off;
        r.can.babble = bus.babble_frames;
        const cyphal::ErrorCounters& e = v.flight_controller_node().errors();
        r.can.fc_abandoned_transfers = e.abandoned_transfers();
        r.can.fc_bad_crc = e[cyphal::Error::BadCrc];
    }
    if (sim::sensor_faults_planned(s.sim_config)) {
        const sim::Simulation& sim = v.sim();
        RunResult::SensorFaultFigures& f = r.sensor_faults;
        f.planned = true;
        f.fixes_lost = sim.position_fix_model().lost_to_fault();
        f.sonar_dropouts = sim.sonar_model().dropouts();
        f.sonar_spikes = sim.sonar_model().spikes();
        f.camera_captures = sim.camera_captures();
        f.camera_detections = sim.camera().count;
        f.camera_missed = sim.camera_model().missed();
        f.camera_false = sim.camera_model().false_detections();
    }
    r.sim_time_s = v.sim().time_s();
    r.wall_time_s = wall;
    r.ticks = v.firmware().scheduler().ticks();
    return r;
}

}  // namespace sitl
