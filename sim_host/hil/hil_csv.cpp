#include "sim_host/hil/hil_csv.hpp"

#include <cerrno>
#include <cstring>

namespace simhil {

namespace {

void floats(std::FILE* f, const float* v, int n) {
    for (int i = 0; i < n; ++i) std::fprintf(f, ",%.9g", static_cast<double>(v[i]));
}

void stamp(std::FILE* f, uint64_t t_us) { std::fprintf(f, ",%llu", static_cast<unsigned long long>(t_us)); }

}  // namespace

HilCsv::~HilCsv() {
    if (file_ != nullptr) std::fclose(file_);
}

bool HilCsv::open(const std::string& path, std::string& error) {
    file_ = std::fopen(path.c_str(), "w");
    if (file_ == nullptr) {
        error = "cannot write log '" + path + "': " + std::strerror(errno);
        return false;
    }
    std::fputs(
        "t_s,armed,x,y,z,vx,vy,vz,imu_t_us,gyro_x,gyro_y,gyro_z,acc_x,acc_y,acc_z,"
        "fix_t_us,fix_valid,fix_x,fix_y,fix_z,fix_vx,fix_vy,fix_vz,fix_pos_std,fix_vel_std,mag_t_us,mag_x,mag_y,mag_z\n",
        file_);
    return true;
}

void HilCsv::write(const sitl::RefereeInput& in, const sim::Simulation& sim) {
    if (file_ == nullptr) return;
    std::fprintf(file_, "%.3f,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f", in.t_s, in.armed ? 1 : 0, in.position_ned.x(),
                 in.position_ned.y(), in.position_ned.z(), in.velocity_ned.x(), in.velocity_ned.y(), in.velocity_ned.z());
    const hal::ImuSample& imu = sim.imu().sample;
    if (imu.timestamp_us > 0) {
        stamp(file_, imu.timestamp_us);
        floats(file_, imu.gyro_rad_s, 3);
        floats(file_, imu.accel_m_s2, 3);
    } else {
        std::fputs(",,,,,,,", file_);
    }
    const hal::PositionFixSample& fix = sim.position_fix().sample;
    if (fix.timestamp_us > 0) {
        stamp(file_, fix.timestamp_us);
        std::fprintf(file_, ",%d", fix.valid ? 1 : 0);
        floats(file_, fix.position_m, 3);
        floats(file_, fix.velocity_m_s, 3);
        floats(file_, &fix.position_std_m, 1);
        floats(file_, &fix.velocity_std_m_s, 1);
    } else {
        std::fputs(",,,,,,,,,,", file_);
    }
    const hal::MagSample& mag = sim.magnetometer().sample;
    if (mag.timestamp_us > 0) {
        stamp(file_, mag.timestamp_us);
        floats(file_, mag.field_gauss, 3);
    } else {
        std::fputs(",,,,", file_);
    }
    std::fputc('\n', file_);
}

}  // namespace simhil
