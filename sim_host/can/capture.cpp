#include "sim_host/can/capture.hpp"

#include <cerrno>
#include <cstring>

namespace simcan {
namespace {
constexpr uint32_t kEffFlag = 0x80000000u;
constexpr uint32_t kRtrFlag = 0x40000000u;
constexpr uint32_t kErrFlag = 0x20000000u;

void put_le32(uint8_t* p, uint32_t v) {
    for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}
void put_le16(uint8_t* p, uint16_t v) {
    p[0] = static_cast<uint8_t>(v);
    p[1] = static_cast<uint8_t>(v >> 8);
}
}  // namespace

CaptureOutput::~CaptureOutput() { close(); }

bool CaptureOutput::open(const std::string& path, std::string& error) {
    close();
    if (path == "-") {
        file_ = stdout;
        owned_ = false;
        return true;
    }
    file_ = std::fopen(path.c_str(), "wb");
    if (file_ == nullptr) {
        error = "cannot create capture file '" + path + "': " + std::strerror(errno);
        return false;
    }
    owned_ = true;
    return true;
}

void CaptureOutput::close() {
    if (file_ != nullptr) {
        if (owned_) {
            std::fclose(file_);
        } else {
            std::fflush(file_);
        }
    }
    file_ = nullptr;
    owned_ = false;
}

uint32_t socketcan_id_word(const hal::CanFrame& f) {
    uint32_t word = f.extended() ? (f.id & 0x1FFFFFFFu) | kEffFlag : (f.id & 0x7FFu);
    if (f.error()) {
        word = (f.id & 0x1FFFFFFFu) | kErrFlag;
    }
    if (f.remote()) {
        word |= kRtrFlag;
    }
    return word;
}

PcapWriter::PcapWriter(std::FILE* out, uint64_t epoch_offset_us, bool flush_each)
    : out_(out), epoch_offset_us_(epoch_offset_us), flush_each_(flush_each) {
    uint8_t h[24];
    put_le32(h, 0xA1B2C3D4u);  // microsecond timestamps, written little-endian
    put_le16(h + 4, 2);
    put_le16(h + 6, 4);
    put_le32(h + 8, 0);    // thiszone
    put_le32(h + 12, 0);   // sigfigs
    put_le32(h + 16, 16);  // snaplen: a whole struct can_frame
    put_le32(h + 20, kLinkTypeCanSocketCan);
    std::fwrite(h, 1, sizeof h, out_);
    if (flush_each_) std::fflush(out_);
}

void PcapWriter::write(const hal::CanFrame& frame) {
    const uint64_t t = frame.timestamp_us + epoch_offset_us_;
    uint8_t r[16 + 16] = {};
    put_le32(r, static_cast<uint32_t>(t / 1000000u));
    put_le32(r + 4, static_cast<uint32_t>(t % 1000000u));
    put_le32(r + 8, 16);
    put_le32(r + 12, 16);
    const uint32_t word = socketcan_id_word(frame);
    r[16] = static_cast<uint8_t>(word >> 24);
    r[17] = static_cast<uint8_t>(word >> 16);
    r[18] = static_cast<uint8_t>(word >> 8);
    r[19] = static_cast<uint8_t>(word);
    const uint8_t len = frame.len > 8 ? 8 : frame.len;
    r[20] = len;
    std::memcpy(r + 24, frame.data, len);
    std::fwrite(r, 1, sizeof r, out_);
    if (flush_each_) std::fflush(out_);
    ++records_;
}

std::string format_candump_line(const hal::CanFrame& frame, const std::string& interface_name, uint64_t epoch_offset_us) {
    const uint64_t t = frame.timestamp_us + epoch_offset_us;
    char buf[96];
    int n = std::snprintf(buf, sizeof buf, "(%llu.%06llu) %s ", static_cast<unsigned long long>(t / 1000000u),
                          static_cast<unsigned long long>(t % 1000000u), interface_name.c_str());
    std::string line(buf, static_cast<size_t>(n));
    const uint32_t word = socketcan_id_word(frame);
    if (frame.extended() || frame.error()) {
        // candump prints error frames with the error flag inside the 8 hex digits.
        n = std::snprintf(buf, sizeof buf, "%08X#", frame.error() ? word : (word & 0x1FFFFFFFu));
    } else {
        n = std::snprintf(buf, sizeof buf, "%03X#", word & 0x7FFu);
    }
    line.append(buf, static_cast<size_t>(n));
    if (frame.remote()) {
        line += "R";
        return line;
    }
    const uint8_t len = frame.len > 8 ? 8 : frame.len;
    for (uint8_t i = 0; i < len; ++i) {
        n = std::snprintf(buf, sizeof buf, "%02X", frame.data[i]);
        line.append(buf, static_cast<size_t>(n));
    }
    return line;
}

CandumpWriter::CandumpWriter(std::FILE* out, std::string interface_name, uint64_t epoch_offset_us, bool flush_each)
    : out_(out), interface_(std::move(interface_name)), epoch_offset_us_(epoch_offset_us), flush_each_(flush_each) {}

void CandumpWriter::write(const hal::CanFrame& frame) {
    const std::string line = format_candump_line(frame, interface_, epoch_offset_us_);
    std::fprintf(out_, "%s\n", line.c_str());
    if (flush_each_) std::fflush(out_);
    ++lines_;
}

}  // namespace simcan
