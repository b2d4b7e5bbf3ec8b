#include "sim_host/hil/hil_ulog.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "firmware/core/console.hpp"

namespace simhil {

namespace {

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

}  // namespace

bool HilUlog::prepare(const std::string& path, HilSetup& setup, std::string& error) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (f == nullptr) {
        error = "cannot write ULog '" + path + "': " + std::strerror(errno);
        return false;
    }
    std::fclose(f);
    const std::filesystem::path absolute = std::filesystem::absolute(path);
    path_ = path;
    name_ = absolute.filename().string();
    // The console splits words at blanks, and its line has room for the name and the
    // information that follows it (about 60 characters).
    if (name_.find_first_of(" \t") != std::string::npos || name_.size() > core::Console::kMaxLine - 80) {
        error = "ULog '" + path + "': the board's console takes a file name without blanks of at most " +
                std::to_string(core::Console::kMaxLine - 80) + " characters";
        return false;
    }
    setup.semihosting_dir = absolute.parent_path().string();
    return true;
}

bool HilUlog::start(HilVehicle& v, uint64_t seed, const char* mission, std::string& error) {
    const std::string line = "ulog start " + name_ + " sim_seed=" + std::to_string(seed) + " sim_mission=" + mission +
                             " ver_sw=dronecourse-hil";
    const std::string answer = v.ask(line, "nsh> ");
    if (answer.find("ulog: logging to") == std::string::npos) {
        error = "ULog '" + path_ + "': the board did not start its logger: " + first_line(answer);
        return false;
    }
    return true;
}

bool HilUlog::finish(HilVehicle& v, std::string& error) {
    // Generous: the board writes its last buffer and closes the file first.
    const std::string answer = v.ask("ulog stop", "nsh> ", 30.0);
    const size_t at = answer.find("ulog: stopped: ");
    unsigned long written = 0, dropped = 0, missed = 0;
    if (at == std::string::npos ||
        std::sscanf(answer.c_str() + at, "ulog: stopped: %lu data messages, %lu dropped, %lu missed", &written,
                    &dropped, &missed) != 3) {
        error = "ULog '" + path_ + "': the board did not close it: " + first_line(answer);
        return false;
    }
    if (dropped > 0 || missed > 0) {
        error = "ULog '" + path_ + "': " + std::to_string(dropped) + " messages could not be written, " +
                std::to_string(missed) + " publications were overwritten before the logger ran";
        return false;
    }
    std::fprintf(stderr, "ulog: %s: %lu data messages\n", path_.c_str(), written);
    std::fprintf(stderr, "ulog: on the board: %s\n", first_line(answer.substr(at + 6)).c_str());
    // `listener`: every topic and its publication count, "NAME COUNT RATE" a row under a header.
    const std::string listing = v.ask("listener", "nsh> ");
    size_t topics = 0;
    for (size_t pos = listing.find('\n'); pos != std::string::npos && pos + 1 < listing.size();) {
        const size_t end = listing.find('\n', pos + 1);
        const std::string row = listing.substr(pos + 1, end == std::string::npos ? std::string::npos : end - pos - 1);
        char name[64] = {};
        unsigned long count = 0;
        double rate = 0;
        if (std::sscanf(row.c_str(), "%63s %lu %lf", name, &count, &rate) == 3) {
            std::fprintf(stderr, "ulog: topic %s %lu\n", name, count);
            ++topics;
        }
        pos = end;
    }
    if (topics == 0) {
        error = "ULog '" + path_ + "': the board listed no topics";
        return false;
    }
    return true;
}

}  // namespace simhil
