#include "sim_host/sitl/ulog_file.hpp"

#include <cerrno>
#include <cstring>

namespace sitl {

UlogFile::~UlogFile() {
    if (app_ != nullptr) app_->logger().stop();
    if (file_ != nullptr) std::fclose(file_);
}

bool UlogFile::open(const std::string& path, std::string& error) {
    path_ = path;
    file_ = std::fopen(path.c_str(), "wb");
    if (file_ == nullptr) {
        error = "cannot write ULog '" + path + "': " + std::strerror(errno);
        return false;
    }
    return true;
}

bool UlogFile::start(app::FlightApp& app, uint64_t seed, const char* mission, std::string& error) {
    core::UlogLogger& logger = app.logger();
    if (!logger.start(*ring_, app.board_name()) || !logger.info("sim_seed", static_cast<uint32_t>(seed)) ||
        !logger.info("sim_mission", mission) || !logger.info("ver_sw", "dronecourse-sitl")) {
        error = "ULog '" + path_ + "': the logger refused to start";
        return false;
    }
    app_ = &app;
    drain();
    return true;
}

void UlogFile::drain() {
    uint8_t chunk[4096];
    for (size_t n = ring_->read(chunk, sizeof(chunk)); n > 0; n = ring_->read(chunk, sizeof(chunk))) {
        if (std::fwrite(chunk, 1, n, file_) != n) write_failed_ = true;
    }
}

bool UlogFile::finish(std::string& error) {
    if (app_ == nullptr) return true;
    drain();
    core::UlogLogger& logger = app_->logger();
    logger.stop();
    const uint32_t dropped = logger.dropped();
    app_ = nullptr;
    const bool closed = std::fclose(file_) == 0;
    file_ = nullptr;
    if (write_failed_ || !closed) {
        error = "ULog '" + path_ + "': write failed: " + std::strerror(errno);
        return false;
    }
    if (dropped > 0 || logger.missed() > 0) {
        error = "ULog '" + path_ + "': " + std::to_string(dropped) + " messages did not fit the ring, " +
                std::to_string(logger.missed()) + " publications were overwritten before the logger ran";
        return false;
    }
    return true;
}

}  // namespace sitl
