#pragma once
#include <cstdio>
#include <string>

#include "sim_host/sitl/referee.hpp"
#include "sim_host/world/simulation.hpp"

namespace simhil {

// dronecourse-hil --log FILE.csv: a row a tick, the truth (t_s, armed, position, velocity) and
// then the sensor samples the simulator last sent the board, under the SITL log's column names
// (imu_t_us, gyro_*, acc_*, fix_*, mag_*; empty before the first sample) with every float
// printed so that it reads back exactly (%.9g): what the board received, so what its ULog must
// hold (tests/ulog/).
class HilCsv {
public:
    HilCsv() = default;
    HilCsv(const HilCsv&) = delete;
    HilCsv& operator=(const HilCsv&) = delete;
    ~HilCsv();

    bool open(const std::string& path, std::string& error);
    void write(const sitl::RefereeInput& in, const sim::Simulation& sim);

private:
    std::FILE* file_ = nullptr;
};

}  // namespace simhil
