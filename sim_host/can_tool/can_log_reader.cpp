#include "sim_host/can_tool/can_log_reader.hpp"

#include <cstring>

namespace cantool {
namespace {
constexpr uint32_t kEffFlag = 0x80000000u;
constexpr uint32_t kRtrFlag = 0x40000000u;
constexpr uint32_t kErrFlag = 0x20000000u;
constexpr uint32_t kLinkTypeCanSocketCan = 227;
constexpr size_t kMaxRecord = 72;  // struct canfd_frame; larger records cannot be CAN

uint32_t rd32(const uint8_t* p, bool big) {
    return big ? (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3]
               : (uint32_t{p[3]} << 24) | (uint32_t{p[2]} << 16) | (uint32_t{p[1]} << 8) | p[0];
}

int hex_value(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    return -1;
}

hal::CanFrame from_socketcan_word(uint32_t word) {
    hal::CanFrame f;
    if ((word & kErrFlag) != 0) {
        f.flags = hal::CanFrame::kErrorFlag;
        f.id = word & 0x1FFFFFFFu;
    } else if ((word & kEffFlag) != 0) {
        f.flags = hal::CanFrame::kExtendedFlag;
        f.id = word & 0x1FFFFFFFu;
    } else {
        f.flags = 0;
        f.id = word & 0x7FFu;
    }
    if ((word & kRtrFlag) != 0) f.flags |= hal::CanFrame::kRemoteFlag;
    return f;
}

LogReadResult fail(LogReadResult r, size_t offset, const std::string& what) {
    r.ok = false;
    r.error_offset = offset;
    r.error = what + " at offset " + std::to_string(offset) + " (" + std::to_string(r.frames_read) +
              " frames read before it)";
    return r;
}

LogReadResult read_pcap(const uint8_t* data, size_t size, std::vector<LoggedFrame>& out) {
    LogReadResult r;
    r.format = "pcap";
    if (size < 24) return fail(r, 0, "truncated pcap global header");
    const uint32_t magic_le = rd32(data, false);
    bool big = false;
    bool nanos = false;
    if (magic_le == 0xA1B2C3D4u || magic_le == 0xA1B23C4Du) {
        nanos = magic_le == 0xA1B23C4Du;
    } else {
        big = true;
        const uint32_t magic_be = rd32(data, true);
        nanos = magic_be == 0xA1B23C4Du;
    }
    const uint32_t linktype = rd32(data + 20, big) & 0x0FFFFFFFu;  // upper bits: FCS info
    if (linktype != kLinkTypeCanSocketCan) {
        return fail(r, 20, "pcap link type " + std::to_string(linktype) + " is not CAN (227, LINKTYPE_CAN_SOCKETCAN)");
    }
    size_t pos = 24;
    while (pos < size) {
        if (size - pos < 16) return fail(r, pos, "truncated pcap record header");
        const uint64_t sec = rd32(data + pos, big);
        const uint64_t frac = rd32(data + pos + 4, big);
        const uint32_t incl = rd32(data + pos + 8, big);
        if (incl < 8 || incl > kMaxRecord) {
            return fail(r, pos, "corrupt pcap record (captured length " + std::to_string(incl) + ")");
        }
        if (size - pos - 16 < incl) return fail(r, pos, "truncated pcap record");
        if ((nanos && frac >= 1000000000u) || (!nanos && frac >= 1000000u)) {
            return fail(r, pos, "corrupt pcap record (sub-second field " + std::to_string(frac) + ")");
        }
        const uint8_t* rec = data + pos + 16;
        LoggedFrame lf;
        lf.frame = from_socketcan_word(rd32(rec, true));  // the CAN header is big-endian always
        const uint8_t len = rec[4];
        if (len > 8) {
            return fail(r, pos, "CAN length " + std::to_string(len) + " (CAN FD is not supported)");
        }
        if (!lf.frame.remote() && incl - 8 < len) return fail(r, pos, "pcap record shorter than its CAN length");
        lf.frame.len = len;
        if (!lf.frame.remote()) std::memcpy(lf.frame.data, rec + 8, len);
        lf.frame.timestamp_us = sec * 1000000u + (nanos ? frac / 1000u : frac);
        out.push_back(lf);
        ++r.frames_read;
        pos += 16 + incl;
    }
    return r;
}

LogReadResult read_candump(const uint8_t* data, size_t size, std::vector<LoggedFrame>& out) {
    LogReadResult r;
    r.format = "candump";
    size_t pos = 0;
    while (pos < size) {
        size_t end = pos;
        while (end < size && data[end] != '\n') ++end;
        std::string line(reinterpret_cast<const char*>(data + pos), end - pos);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (!line.empty()) {
            LoggedFrame lf;
            std::string why;
            if (!parse_candump_line(line, lf, why)) return fail(r, pos, "bad candump line: " + why);
            out.push_back(lf);
            ++r.frames_read;
        }
        pos = end + 1;
    }
    return r;
}
}  // namespace

bool parse_candump_line(const std::string& line, LoggedFrame& out, std::string& why) {
    for (char c : line) {
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t') {
            why = "control character (not a text log?)";
            return false;
        }
    }
    if (line.size() < 3 || line[0] != '(') {
        why = "expected '(seconds.microseconds)'";
        return false;
    }
    const size_t close = line.find(')');
    const size_t dot = line.find('.');
    if (close == std::string::npos || dot == std::string::npos || dot > close || dot == 1 || close - dot - 1 != 6) {
        why = "bad time stamp";
        return false;
    }
    uint64_t sec = 0, usec = 0;
    for (size_t i = 1; i < dot; ++i) {
        if (line[i] < '0' || line[i] > '9' || sec > 1844674407370ull) {
            why = "bad time stamp";
            return false;
        }
        sec = sec * 10 + static_cast<uint64_t>(line[i] - '0');
    }
    for (size_t i = dot + 1; i < close; ++i) {
        if (line[i] < '0' || line[i] > '9') {
            why = "bad time stamp";
            return false;
        }
        usec = usec * 10 + static_cast<uint64_t>(line[i] - '0');
    }
    size_t p = close + 1;
    if (p >= line.size() || line[p] != ' ') {
        why = "expected a space after the time stamp";
        return false;
    }
    ++p;
    const size_t space = line.find(' ', p);
    if (space == std::string::npos || space == p) {
        why = "expected 'INTERFACE ID#DATA'";
        return false;
    }
    out.interface_name = line.substr(p, space - p);
    const std::string frame = line.substr(space + 1);
    const size_t hash = frame.find('#');
    if (hash == std::string::npos) {
        why = "no '#' between identifier and data";
        return false;
    }
    if (hash + 1 < frame.size() && frame[hash + 1] == '#') {
        why = "CAN FD frames are not supported";
        return false;
    }
    if (hash != 3 && hash != 8) {
        why = "identifier must have 3 or 8 hex digits";
        return false;
    }
    uint32_t id = 0;
    for (size_t i = 0; i < hash; ++i) {
        const int v = hex_value(frame[i]);
        if (v < 0) {
            why = "identifier is not hex";
            return false;
        }
        id = (id << 4) | static_cast<uint32_t>(v);
    }
    hal::CanFrame f;
    if (hash == 8) {
        if ((id & 0x20000000u) != 0) {
            f.flags = hal::CanFrame::kErrorFlag;
        } else if (id > 0x1FFFFFFFu) {
            why = "29-bit identifier out of range";
            return false;
        } else {
            f.flags = hal::CanFrame::kExtendedFlag;
        }
        f.id = id & 0x1FFFFFFFu;
    } else {
        if (id > 0x7FFu) {
            why = "11-bit identifier out of range";
            return false;
        }
        f.flags = 0;
        f.id = id;
    }
    const std::string payload = frame.substr(hash + 1);
    if (!payload.empty() && (payload[0] == 'R' || payload[0] == 'r')) {
        f.flags |= hal::CanFrame::kRemoteFlag;
        f.len = payload.size() == 2 && payload[1] >= '0' && payload[1] <= '8' ? static_cast<uint8_t>(payload[1] - '0') : 0;
    } else {
        if (payload.size() % 2 != 0 || payload.size() > 16) {
            why = "data must be 0..8 bytes of two hex digits";
            return false;
        }
        for (size_t i = 0; i < payload.size(); i += 2) {
            const int hi = hex_value(payload[i]);
            const int lo = hex_value(payload[i + 1]);
            if (hi < 0 || lo < 0) {
                why = "data is not hex";
                return false;
            }
            f.data[i / 2] = static_cast<uint8_t>(hi * 16 + lo);
        }
        f.len = static_cast<uint8_t>(payload.size() / 2);
    }
    f.timestamp_us = sec * 1000000u + usec;
    out.frame = f;
    return true;
}

LogReadResult read_can_log(const uint8_t* data, size_t size, std::vector<LoggedFrame>& out) {
    if (size >= 4) {
        const uint32_t le = rd32(data, false);
        const uint32_t be = rd32(data, true);
        if (le == 0xA1B2C3D4u || le == 0xA1B23C4Du || be == 0xA1B2C3D4u || be == 0xA1B23C4Du) {
            return read_pcap(data, size, out);
        }
        if (le == 0x0A0D0D0Au) {
            LogReadResult r;
            r.format = "pcapng";
            return fail(r, 0, "pcapng is not supported (convert with 'editcap -F pcap IN OUT')");
        }
    }
    return read_candump(data, size, out);
}

}  // namespace cantool
