#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace core {

// Where serialised messages go, a whole message or nothing: a writer asks reserve(n) first and,
// when it says yes, puts exactly n bytes, so a full sink drops messages, never half of one (a log
// cut in the middle of a message could not be read past it).
class ByteSink {
public:
    virtual bool reserve(size_t n) = 0;
    virtual void put(const void* data, size_t n) = 0;

protected:
    ~ByteSink() = default;
};

// A fixed FIFO of bytes, statically sized: the logger writes into it inside the flight loop and
// the host (or a board's writer) drains it outside, at its own pace.
template <size_t N>
class ByteRing final : public ByteSink {
public:
    static constexpr size_t kCapacity = N;

    bool reserve(size_t n) override { return n <= N - count_; }
    void put(const void* data, size_t n) override {
        const uint8_t* p = static_cast<const uint8_t*>(data);
        for (size_t k = 0; k < n && count_ < N; ++k) {
            bytes_[(head_ + count_) % N] = p[k];
            ++count_;
        }
    }
    // Moves up to max of the oldest bytes into out; returns how many.
    size_t read(uint8_t* out, size_t max) {
        size_t n = max < count_ ? max : count_;
        for (size_t k = 0; k < n; ++k) out[k] = bytes_[(head_ + k) % N];
        head_ = (head_ + n) % N;
        count_ -= n;
        return n;
    }
    size_t size() const { return count_; }

private:
    uint8_t bytes_[N] = {};
    size_t head_ = 0;
    size_t count_ = 0;
};

}  // namespace core
