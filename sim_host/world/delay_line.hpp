#pragma once
#include <array>
#include <cstddef>
#include <cstdint>

namespace sim {

// Samples taken now and handed on later: a fixed ring of (due time, sample), in the order they
// were taken. A sensor's latency is a constant, so samples fall due in that same order. No
// allocation after construction; a full ring drops its oldest sample and counts it (the
// parameter ranges keep it from filling: 0.5 s of a 100 Hz fix is 50 samples).
template <class Sample, size_t Capacity>
class DelayLine {
public:
    void push(uint64_t due_us, const Sample& sample) {
        if (size_ == Capacity) {
            head_ = (head_ + 1) % Capacity;
            --size_;
            ++dropped_;
        }
        slots_[(head_ + size_) % Capacity] = Slot{due_us, sample};
        ++size_;
    }

    // The oldest sample due at or before now, removed from the ring; false when none is due.
    bool pop_due(uint64_t now_us, Sample& out) {
        if (size_ == 0 || slots_[head_].due_us > now_us) return false;
        out = slots_[head_].sample;
        head_ = (head_ + 1) % Capacity;
        --size_;
        return true;
    }

    size_t size() const { return size_; }
    uint32_t dropped() const { return dropped_; }

private:
    struct Slot {
        uint64_t due_us = 0;
        Sample sample{};
    };
    std::array<Slot, Capacity> slots_{};
    size_t head_ = 0;
    size_t size_ = 0;
    uint32_t dropped_ = 0;
};

}  // namespace sim
