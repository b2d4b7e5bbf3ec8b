// dronecourse-can: decodes a Cyphal/CAN capture (pcap LINKTYPE_CAN_SOCKETCAN or candump -L log)
// transfer by transfer, or summarises it with --stats.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "sim_host/can_tool/can_log_reader.hpp"
#include "sim_host/can_tool/capture_stats.hpp"
#include "sim_host/can_tool/transfer_decoder.hpp"
#include "sim_host/can_tool/transfer_format.hpp"

namespace {
void usage(std::FILE* out) {
    std::fprintf(out,
                 "usage: dronecourse-can [--stats] [--sonar-subj N] [--gimbal-cmd-subj N] [--gimbal-status-subj N]\n"
                 "                       [--bitrate BPS] FILE|-\n"
                 "Decodes a pcap (LINKTYPE_CAN_SOCKETCAN) or candump -L capture of a Cyphal/CAN bus.\n"
                 "Subject defaults follow the firmware parameters: sonar 1100, gimbal command 1200, status 1201.\n");
}

bool parse_u32(const char* text, uint32_t max, uint32_t& out) {
    char* end = nullptr;
    const unsigned long v = std::strtoul(text, &end, 10);
    if (end == text || *end != '\0' || v > max) return false;
    out = static_cast<uint32_t>(v);
    return true;
}

bool read_all(const std::string& path, std::vector<uint8_t>& data, std::string& error) {
    std::FILE* f = path == "-" ? stdin : std::fopen(path.c_str(), "rb");
    if (f == nullptr) {
        error = "cannot open '" + path + "': " + std::strerror(errno);
        return false;
    }
    uint8_t buf[65536];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) data.insert(data.end(), buf, buf + n);
    const bool failed = std::ferror(f) != 0;
    if (f != stdin) std::fclose(f);
    if (failed) error = "read error on '" + path + "'";
    return !failed;
}
}  // namespace

int main(int argc, char** argv) {
    bool stats = false;
    uint32_t bitrate = 1000000;
    std::string path;
    cantool::SubjectMap subjects;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        uint32_t v = 0;
        auto subject_arg = [&](cantool::PortType type) {
            if (i + 1 >= argc || !parse_u32(argv[i + 1], 8191, v)) {
                std::fprintf(stderr, "dronecourse-can: %s needs a subject-ID 0..8191\n", a.c_str());
                std::exit(2);
            }
            subjects.set(static_cast<uint16_t>(v), type);
            ++i;
        };
        if (a == "--stats") {
            stats = true;
        } else if (a == "--sonar-subj") {
            subject_arg(cantool::PortType::LengthScalar);
        } else if (a == "--gimbal-cmd-subj") {
            subject_arg(cantool::PortType::GimbalCommand);
        } else if (a == "--gimbal-status-subj") {
            subject_arg(cantool::PortType::GimbalStatus);
        } else if (a == "--bitrate") {
            if (i + 1 >= argc || !parse_u32(argv[i + 1], 10000000, bitrate) || bitrate == 0) {
                std::fprintf(stderr, "dronecourse-can: --bitrate needs a positive number of bit/s\n");
                return 2;
            }
            ++i;
        } else if (a == "-h" || a == "--help") {
            usage(stdout);
            return 0;
        } else if (a.size() > 1 && a[0] == '-') {
            std::fprintf(stderr, "dronecourse-can: unknown option '%s'\n", a.c_str());
            usage(stderr);
            return 2;
        } else if (path.empty()) {
            path = a;
        } else {
            std::fprintf(stderr, "dronecourse-can: one capture file at a time\n");
            return 2;
        }
    }
    if (path.empty()) {
        usage(stderr);
        return 2;
    }
    std::vector<uint8_t> data;
    std::string error;
    if (!read_all(path, data, error)) {
        std::fprintf(stderr, "dronecourse-can: %s\n", error.c_str());
        return 1;
    }
    std::vector<cantool::LoggedFrame> frames;
    const cantool::LogReadResult result = cantool::read_can_log(data.data(), data.size(), frames);

    cantool::TransferDecoder decoder;
    cantool::CaptureStats capture_stats(bitrate);
    cantool::DecodedTransfer t;
    for (const auto& lf : frames) {
        capture_stats.add_frame(lf.frame);
        if (lf.frame.error()) {
            if (!stats) {
                std::printf("%llu.%06llu  error frame (class 0x%08X)\n",
                            static_cast<unsigned long long>(lf.frame.timestamp_us / 1000000u),
                            static_cast<unsigned long long>(lf.frame.timestamp_us % 1000000u), lf.frame.id);
            }
        }
        if (!decoder.feed(lf.frame, t)) continue;
        const std::string name = cantool::port_name(subjects, t);
        capture_stats.add_transfer(t, name);
        if (!stats) std::printf("%s\n", cantool::format_transfer(subjects, t).c_str());
    }
    if (!frames.empty()) decoder.finish(frames.back().frame.timestamp_us);
    if (stats) std::printf("%s", capture_stats.report(decoder.errors()).c_str());
    if (!result.ok) {
        std::fflush(stdout);
        std::fprintf(stderr, "dronecourse-can: %s: %s\n", path.c_str(), result.error.c_str());
        return 1;
    }
    return 0;
}
