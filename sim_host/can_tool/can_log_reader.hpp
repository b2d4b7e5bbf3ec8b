#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "hal/can_bus.hpp"

namespace cantool {

// A frame from a capture file; frame.timestamp_us is the file's time (microseconds since the
// epoch for real captures, mission time for the simulator's).
struct LoggedFrame {
    hal::CanFrame frame;
    std::string interface_name;  // candump logs only
};

struct LogReadResult {
    bool ok = true;
    std::string format;       // "pcap" or "candump"
    std::string error;        // one line when !ok
    size_t error_offset = 0;  // byte offset of the bad record or line
    size_t frames_read = 0;   // frames successfully read before the error
};

// Reads a whole pcap (LINKTYPE_CAN_SOCKETCAN, either byte order, micro- or nanosecond) or
// candump -L log from memory; the format is recognised by the pcap magic number. Frames read
// before an error are kept in out, so a truncated capture still shows its first part.
LogReadResult read_can_log(const uint8_t* data, size_t size, std::vector<LoggedFrame>& out);

// Parses one candump -L line ("(1436509052.249713) vcan0 18041A0A#D3FC"); false with a reason.
bool parse_candump_line(const std::string& line, LoggedFrame& out, std::string& why);

}  // namespace cantool
