#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "firmware/core/byte_sink.hpp"

namespace boards {

// A ByteSink that never runs out of room: its fixed buffer goes to a writer each time it fills,
// so a log much larger than the buffer (the ULog's ~15 KiB of definitions at its first tick)
// passes through a few hundred bytes of RAM. For a writer that is synchronous and costs per
// call rather than per byte (a semihosting trap): one call per buffer, not per message. A
// message may straddle two writes; the file gets every byte in order. Once a write fails, the
// sink refuses every message (the logger counts them dropped) rather than leave a gap.
class FlushingSink : public core::ByteSink {
public:
    // True when all n bytes were written.
    using WriteFn = bool (*)(void* context, const uint8_t* data, size_t n);

    FlushingSink(uint8_t* buffer, size_t capacity) : buffer_(buffer), capacity_(capacity) {}
    FlushingSink(const FlushingSink&) = delete;
    FlushingSink& operator=(const FlushingSink&) = delete;

    // Starts empty on a writer, with the counters at zero.
    void open(WriteFn write, void* context) {
        write_ = write;
        context_ = context;
        fill_ = 0;
        bytes_ = writes_ = 0;
        failed_ = false;
    }
    // What is buffered, to the writer now; false once any write failed.
    bool flush() {
        if (write_ == nullptr) return false;
        if (fill_ > 0 && !failed_) {
            ++writes_;
            if (!write_(context_, buffer_, fill_)) failed_ = true;
            fill_ = 0;
        }
        return !failed_;
    }
    // Flushes and detaches the writer.
    bool close() {
        const bool ok = flush();
        write_ = nullptr;
        return ok;
    }

    bool reserve(size_t) override { return write_ != nullptr && !failed_; }
    void put(const void* data, size_t n) override {
        const uint8_t* p = static_cast<const uint8_t*>(data);
        while (n > 0 && write_ != nullptr && !failed_) {
            const size_t room = capacity_ - fill_;
            const size_t k = n < room ? n : room;
            std::memcpy(buffer_ + fill_, p, k);
            fill_ += k;
            bytes_ += static_cast<uint32_t>(k);
            p += k;
            n -= k;
            if (fill_ == capacity_) flush();
        }
    }

    bool failed() const { return failed_; }
    uint32_t bytes() const { return bytes_; }    // put since open(), written or buffered
    uint32_t writes() const { return writes_; }  // writer calls since open()

protected:
    ~FlushingSink() = default;

private:
    uint8_t* buffer_;
    size_t capacity_;
    size_t fill_ = 0;
    WriteFn write_ = nullptr;
    void* context_ = nullptr;
    uint32_t bytes_ = 0;
    uint32_t writes_ = 0;
    bool failed_ = false;
};

// The sink with its buffer, statically sized.
template <size_t N>
class FlushingBuffer final : public FlushingSink {
public:
    FlushingBuffer() : FlushingSink(storage_, N) {}

private:
    uint8_t storage_[N] = {};
};

}  // namespace boards
