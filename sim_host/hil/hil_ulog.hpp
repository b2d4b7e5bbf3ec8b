#pragma once
#include <cstdint>
#include <string>

#include "sim_host/hil/hil_vehicle.hpp"

namespace simhil {

// dronecourse-hil --ulog FILE.ulg: the board writes the ULog itself, its logger's bytes going
// out by semihosting (boards/common/ulog_command.hpp) into FILE. QEMU runs in FILE's directory,
// so only the file's name crosses the console. The host starts and stops the board's logger
// and reports on stderr, as dronecourse-sitl does, what the ULog should hold, from each topic's
// own publication counter (the board's `listener`), not from the logger.
class HilUlog {
public:
    // Checks that FILE can be written and points the setup's semihosting at its directory;
    // false with the reason.
    bool prepare(const std::string& path, HilSetup& setup, std::string& error);
    // `ulog start` with the run's seed and mission as information, before the first tick.
    bool start(HilVehicle& v, uint64_t seed, const char* mission, std::string& error);
    // `ulog stop` (the board logs the rest and closes the file), then the counts on stderr; false
    // with the reason when anything was lost or the board did not answer.
    bool finish(HilVehicle& v, std::string& error);

private:
    std::string path_;
    std::string name_;
};

}  // namespace simhil
