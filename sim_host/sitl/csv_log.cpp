#include "sim_host/sitl/csv_log.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>

#include <Eigen/Geometry>

#include "sim_host/sitl/mission_run.hpp"
#include "sim_host/sitl/sitl_vehicle.hpp"

namespace sitl {

CsvLog::~CsvLog() {
    if (file_) std::fclose(file_);
}

bool CsvLog::open(const std::string& path, const std::vector<Eigen::Vector3d>& waypoints, std::string& error) {
    file_ = std::fopen(path.c_str(), "w");
    if (!file_) {
        error = "cannot write log '" + path + "': " + std::strerror(errno);
        return false;
    }
    waypoints_ = waypoints;
    std::fputs(
        "t_s,phase,armed,x,y,z,vx,vy,vz,roll,pitch,yaw,est_x,est_y,est_z,est_vx,est_vy,est_vz,est_roll,est_pitch,est_yaw,"
        "sonar_m,gimbal_pitch,gimbal_yaw,m1,m2,m3,m4,"
        "truck_x,truck_y,truck_z,truck_vx,truck_vy,trk_x,trk_y,trk_z,trk_vx,trk_vy,trk_vz,trk_var_x,"
        "platform_x,platform_y,platform_z,"
        "q_w,q_x,q_y,q_z,est_q_w,est_q_x,est_q_y,est_q_z,"
        "err_tilt,err_yaw,err_pos,err_vel,nees_att,nees_vel,nees_pos,"
        "imu_t_us,gyro_x,gyro_y,gyro_z,acc_x,acc_y,acc_z,"
        "fix_t_us,fix_valid,fix_x,fix_y,fix_z,fix_vx,fix_vy,fix_vz,fix_pos_std,fix_vel_std,"
        "mag_t_us,mag_x,mag_y,mag_z,"
        "bed_x,bed_y,bed_z,bed_rel_speed,bed_in_view,fol_aborts,trk_valid",
        file_);
    for (size_t k = 0; k < waypoints_.size(); ++k) std::fprintf(file_, ",wp%zu_x,wp%zu_y,wp%zu_z", k + 1, k + 1, k + 1);
    std::fputc('\n', file_);
    return true;
}

namespace {

// "%.9g," of each float: nine significant digits give back the very float that was printed.
void floats(std::FILE* f, const float* v, int n) {
    for (int i = 0; i < n; ++i) std::fprintf(f, "%.9g,", static_cast<double>(v[i]));
}

// An empty field for NaN ("nothing judged"), else fixed decimals.
void optional(std::FILE* f, double v, const char* sep) {
    if (std::isfinite(v)) std::fprintf(f, "%.6f", v);
    std::fputs(sep, f);
}

}  // namespace

void CsvLog::write(const SitlVehicle& v, const msg::VehicleLocalPosition* e, const msg::VehicleAttitude* att,
                   const msg::TargetPositionNedFiltered* trk, const msg::MissionStatus* status,
                   const EstimationErrors& err, const SensorInputs& in, int follower_aborts) {
    if (!file_) return;
    const sim::Simulation& s = v.sim();
    sim::VehicleState st = s.vehicle();
    const Eigen::Matrix3d& R = st.attitude;
    double roll = std::atan2(R(2, 1), R(2, 2));
    double pitch = std::asin(std::max(-1.0, std::min(1.0, -R(2, 0))));
    double yaw = std::atan2(R(1, 0), R(0, 0));
    const hal::MotorCommand m = v.motor_command();
    const sim::TruckState& truck = s.truck();
    const hal::RangeSample& sonar = s.sonar().sample;
    Eigen::Vector3d plat = s.platform_top_centre_ned();
    std::fprintf(file_, "%.3f,%d,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.5f,%.5f,%.5f,", s.time_s(),
                 status ? static_cast<int>(status->phase) : 0, m.armed ? 1 : 0, st.position_ned.x(),
                 st.position_ned.y(), st.position_ned.z(), st.velocity_ned.x(), st.velocity_ned.y(),
                 st.velocity_ned.z(), roll, pitch, yaw);
    if (e) {
        std::fprintf(file_, "%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,", e->position_m[0], e->position_m[1], e->position_m[2],
                     e->velocity_m_s[0], e->velocity_m_s[1], e->velocity_m_s[2]);
    } else {
        std::fputs(",,,,,,", file_);
    }
    if (att) {
        // The same Z-Y-X angles as the truth's, from the estimator's quaternion.
        const Eigen::Matrix3d Re =
            Eigen::Quaterniond(att->q[0], att->q[1], att->q[2], att->q[3]).normalized().toRotationMatrix();
        std::fprintf(file_, "%.5f,%.5f,%.5f,", std::atan2(Re(2, 1), Re(2, 2)),
                     std::asin(std::max(-1.0, std::min(1.0, -Re(2, 0)))), std::atan2(Re(1, 0), Re(0, 0)));
    } else {
        std::fputs(",,,", file_);
    }
    std::fprintf(file_, "%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,", sonar.valid ? sonar.distance_m : NAN, s.gimbal_pitch(),
                 s.gimbal_yaw(), m.throttle[0], m.throttle[1], m.throttle[2], m.throttle[3]);
    std::fprintf(file_, "%.4f,%.4f,%.4f,%.4f,%.4f,", truck.position_ned.x(), truck.position_ned.y(),
                 truck.position_ned.z(), truck.velocity_ned.x(), truck.velocity_ned.y());
    if (trk && trk->initialised) {
        std::fprintf(file_, "%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.5f,", trk->position_m[0], trk->position_m[1],
                     trk->position_m[2], trk->velocity_m_s[0], trk->velocity_m_s[1], trk->velocity_m_s[2],
                     trk->var_position_m2[0]);
    } else {
        std::fputs(",,,,,,,", file_);
    }
    std::fprintf(file_, "%.4f,%.4f,%.4f,", plat.x(), plat.y(), plat.z());
    const Eigen::Quaterniond q(R);
    std::fprintf(file_, "%.9g,%.9g,%.9g,%.9g,", q.w(), q.x(), q.y(), q.z());
    if (att) {
        floats(file_, att->q, 4);
    } else {
        std::fputs(",,,,", file_);
    }
    optional(file_, err.tilt_rad, ",");
    optional(file_, err.yaw_rad, ",");
    optional(file_, err.position_m, ",");
    optional(file_, err.velocity_m_s, ",");
    optional(file_, err.nees_attitude, ",");
    optional(file_, err.nees_velocity, ",");
    optional(file_, err.nees_position, ",");
    if (in.imu) {
        std::fprintf(file_, "%llu,", static_cast<unsigned long long>(in.imu->timestamp_us));
        floats(file_, in.imu->gyro_rad_s, 3);
        floats(file_, in.imu->accel_m_s2, 3);
    } else {
        std::fputs(",,,,,,,", file_);
    }
    if (in.fix) {
        std::fprintf(file_, "%llu,%d,", static_cast<unsigned long long>(in.fix->timestamp_us), in.fix->valid ? 1 : 0);
        floats(file_, in.fix->position_m, 3);
        floats(file_, in.fix->velocity_m_s, 3);
        floats(file_, &in.fix->position_std_m, 1);
        floats(file_, &in.fix->velocity_std_m_s, 1);
    } else {
        std::fputs(",,,,,,,,,,", file_);
    }
    if (in.mag) {
        std::fprintf(file_, "%llu,%.9g,%.9g,%.9g", static_cast<unsigned long long>(in.mag->timestamp_us),
                     static_cast<double>(in.mag->field_gauss[0]), static_cast<double>(in.mag->field_gauss[1]),
                     static_cast<double>(in.mag->field_gauss[2]));
    } else {
        std::fputs(",,,", file_);
    }
    const Eigen::Vector3d& bed = truck.bed_top_centre_ned;
    std::fprintf(file_, ",%.4f,%.4f,%.4f,%.4f,%d,", bed.x(), bed.y(), bed.z(), (st.velocity_ned - truck.velocity_ned).norm(),
                 bed_in_view(s) ? 1 : 0);
    if (follower_aborts >= 0) std::fprintf(file_, "%d", follower_aborts);
    // The instants the referee scores the tracker at (a track only coasted is not).
    std::fprintf(file_, ",%d", trk && trk->valid ? 1 : 0);
    for (const Eigen::Vector3d& w : waypoints_) std::fprintf(file_, ",%.2f,%.2f,%.2f", w.x(), w.y(), w.z());
    std::fputc('\n', file_);
}

}  // namespace sitl
