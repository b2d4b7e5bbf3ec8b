// libFuzzer target: dronecourse-can's file reader and decoder on arbitrary bytes.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sim_host/can_tool/can_log_reader.hpp"
#include "sim_host/can_tool/capture_stats.hpp"
#include "sim_host/can_tool/transfer_decoder.hpp"
#include "sim_host/can_tool/transfer_format.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::vector<cantool::LoggedFrame> frames;
    const cantool::LogReadResult r = cantool::read_can_log(data, size, frames);
    if (r.frames_read != frames.size()) __builtin_trap();
    if (!r.ok && (r.error.empty() || r.error_offset > size)) __builtin_trap();
    cantool::TransferDecoder decoder;
    cantool::CaptureStats stats;
    cantool::SubjectMap map;
    cantool::DecodedTransfer t;
    for (const auto& lf : frames) {
        if (lf.frame.len > 8) __builtin_trap();
        stats.add_frame(lf.frame);
        if (decoder.feed(lf.frame, t)) {
            if (t.payload.size() > cantool::TransferDecoder::kMaxPayload) __builtin_trap();
            stats.add_transfer(t, cantool::port_name(map, t));
            (void)cantool::format_transfer(map, t);
        }
    }
    if (!frames.empty()) decoder.finish(frames.back().frame.timestamp_us);
    (void)stats.report(decoder.errors());
    return 0;
}
