#pragma once
#include <cstdint>
#include <map>
#include <string>

#include "hal/can_bus.hpp"
#include "sim_host/can_tool/transfer_decoder.hpp"

namespace cantool {

// What --stats prints: per-port transfer counts and rates, bus load from the worst-case frame
// lengths at the given bitrate over the capture's duration, and every non-zero error counter.
class CaptureStats {
public:
    explicit CaptureStats(uint32_t bitrate = 1000000) : bitrate_(bitrate) {}
    void add_frame(const hal::CanFrame& frame);
    void add_transfer(const DecodedTransfer& t, const std::string& port_name);

    double duration_s() const;
    double bus_load() const;  // 0..1
    uint64_t frames() const { return frames_; }
    struct Port {
        std::string name;
        uint64_t transfers = 0;
        std::map<uint8_t, uint64_t> per_source;
    };
    const std::map<std::pair<int, uint16_t>, Port>& ports() const { return ports_; }
    std::string report(const cyphal::ErrorCounters& errors) const;

private:
    uint32_t bitrate_;
    uint64_t frames_ = 0;
    uint64_t bits_ = 0;
    uint64_t first_us_ = 0;
    uint64_t last_us_ = 0;
    std::map<std::pair<int, uint16_t>, Port> ports_;
};

}  // namespace cantool
