#include "sim_host/can_tool/capture_stats.hpp"

#include <cstdio>

#include "sim_host/can/frame_timing.hpp"

namespace cantool {

void CaptureStats::add_frame(const hal::CanFrame& frame) {
    if (frames_ == 0) first_us_ = frame.timestamp_us;
    last_us_ = frame.timestamp_us > last_us_ ? frame.timestamp_us : last_us_;
    ++frames_;
    if (!frame.error()) bits_ += simcan::worst_case_frame_bits(frame);
}

void CaptureStats::add_transfer(const DecodedTransfer& t, const std::string& port_name) {
    Port& p = ports_[{static_cast<int>(t.id.kind), t.id.port_id}];
    p.name = port_name;
    ++p.transfers;
    ++p.per_source[t.id.source_node_id];
}

double CaptureStats::duration_s() const { return frames_ < 2 ? 0.0 : static_cast<double>(last_us_ - first_us_) * 1e-6; }

double CaptureStats::bus_load() const {
    const double d = duration_s();
    return d > 0.0 ? static_cast<double>(bits_) / (d * bitrate_) : 0.0;
}

std::string CaptureStats::report(const cyphal::ErrorCounters& errors) const {
    std::string out;
    char buf[256];
    const double d = duration_s();
    std::snprintf(buf, sizeof buf, "frames %llu over %.3f s, bus load %.2f %% of %u bit/s (worst-case stuffing)\n",
                  static_cast<unsigned long long>(frames_), d, 100.0 * bus_load(), bitrate_);
    out += buf;
    out += "port                                          id   transfers    rate   sources\n";
    for (const auto& kv : ports_) {
        const Port& p = kv.second;
        std::string sources;
        for (const auto& s : p.per_source) {
            if (!sources.empty()) sources += ",";
            sources += std::to_string(s.first);
        }
        std::snprintf(buf, sizeof buf, "%-40s %7u %11llu %7.2f Hz  %s\n", p.name.c_str(), kv.first.second,
                      static_cast<unsigned long long>(p.transfers), d > 0.0 ? static_cast<double>(p.transfers) / d : 0.0,
                      sources.c_str());
        out += buf;
    }
    bool any = false;
    for (size_t i = 0; i < cyphal::kErrorCount; ++i) {
        if (errors.count[i] == 0) continue;
        if (!any) out += "errors:";
        any = true;
        std::snprintf(buf, sizeof buf, " %s=%u", cyphal::error_name(static_cast<cyphal::Error>(i)), errors.count[i]);
        out += buf;
    }
    out += any ? "\n" : "errors: none\n";
    return out;
}

}  // namespace cantool
