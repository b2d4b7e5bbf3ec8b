#pragma once
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "firmware/app/flight_app.hpp"
#include "firmware/core/byte_sink.hpp"

namespace sitl {

// --ulog FILE.ulg: the firmware's logger writes into a fixed ring, as it would on a board, and
// this drains the ring into the file after every tick, outside the flight loop.
class UlogFile {
public:
    // 64 KiB holds the definitions (every format and parameter, ~15 KiB) and many ticks of data.
    using Ring = core::ByteRing<65536>;

    UlogFile() = default;
    UlogFile(const UlogFile&) = delete;
    UlogFile& operator=(const UlogFile&) = delete;
    ~UlogFile();

    bool open(const std::string& path, std::string& error);
    // Starts the firmware's logger on the ring, with the run's seed and mission as information.
    bool start(app::FlightApp& app, uint64_t seed, const char* mission, std::string& error);
    void drain();
    // Drains, stops the logger and closes the file; false (with the reason) when anything was
    // lost or could not be written.
    bool finish(std::string& error);
    const char* path() const { return path_.c_str(); }

private:
    std::string path_;
    std::FILE* file_ = nullptr;
    std::unique_ptr<Ring> ring_ = std::make_unique<Ring>();
    app::FlightApp* app_ = nullptr;
    bool write_failed_ = false;
};

}  // namespace sitl
