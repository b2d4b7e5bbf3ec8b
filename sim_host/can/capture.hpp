#pragma once
#include <cstdint>
#include <cstdio>
#include <string>

#include "hal/can_bus.hpp"
#include "sim_host/can/frame_sink.hpp"

namespace simcan {

// A capture destination: a file, or standard output for "-" (so `... | tshark -r -` works live).
class CaptureOutput {
public:
    CaptureOutput() = default;
    ~CaptureOutput();
    CaptureOutput(const CaptureOutput&) = delete;
    CaptureOutput& operator=(const CaptureOutput&) = delete;
    // False with a one-line reason when the file cannot be created.
    bool open(const std::string& path, std::string& error);
    std::FILE* file() const { return file_; }
    void close();

private:
    std::FILE* file_ = nullptr;
    bool owned_ = false;
};

// pcap with LINKTYPE_CAN_SOCKETCAN (227): the Linux struct can_frame layout, identifier and
// flags big-endian, 8 data bytes always present (padding zero), as Linux itself captures.
// Timestamps are mission time plus epoch_offset_us.
class PcapWriter : public FrameSink {
public:
    static constexpr uint32_t kLinkTypeCanSocketCan = 227;
    explicit PcapWriter(std::FILE* out, uint64_t epoch_offset_us = 0, bool flush_each = true);
    void write(const hal::CanFrame& frame) override;
    uint64_t records() const { return records_; }

private:
    std::FILE* out_;
    uint64_t epoch_offset_us_;
    bool flush_each_;
    uint64_t records_ = 0;
};

// candump -L lines: "(1436509052.249713) vcan0 18041A0A#D3FC000000000080".
class CandumpWriter : public FrameSink {
public:
    explicit CandumpWriter(std::FILE* out, std::string interface_name = "can0", uint64_t epoch_offset_us = 0,
                           bool flush_each = true);
    void write(const hal::CanFrame& frame) override;
    uint64_t lines() const { return lines_; }

private:
    std::FILE* out_;
    std::string interface_;
    uint64_t epoch_offset_us_;
    bool flush_each_;
    uint64_t lines_ = 0;
};

// The SocketCAN identifier word of a frame: id with the EFF/RTR/ERR flags in the top bits.
uint32_t socketcan_id_word(const hal::CanFrame& frame);
// One candump -L line without the newline.
std::string format_candump_line(const hal::CanFrame& frame, const std::string& interface_name,
                                uint64_t epoch_offset_us = 0);

}  // namespace simcan
