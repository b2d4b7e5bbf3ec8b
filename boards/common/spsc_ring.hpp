#pragma once
#include <atomic>
#include <cstddef>
#include <cstdint>

namespace boards {

// Single-producer single-consumer ring for handing data from an interrupt handler to the main
// loop (or back) without locks. The producer alone writes head_, the consumer alone writes
// tail_; each publishes with release order and reads the other's index with acquire order, so
// an element is fully written before the consumer can see it. Capacity is a power of two and
// indices run freely (wrapping uint32_t), so full and empty are told apart without a spare slot.
template <class T, uint32_t Capacity>
class SpscRing {
    static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0, "capacity must be a power of two");

public:
    // Producer side. False (and a counted overrun) when the ring is full.
    bool push(const T& item) {
        const uint32_t head = head_.load(std::memory_order_relaxed);
        const uint32_t tail = tail_.load(std::memory_order_acquire);
        if (head - tail == Capacity) {
            overruns_.store(overruns_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
            return false;
        }
        items_[head & (Capacity - 1)] = item;
        head_.store(head + 1, std::memory_order_release);
        return true;
    }

    // Consumer side. False when empty.
    bool pop(T& out) {
        const uint32_t tail = tail_.load(std::memory_order_relaxed);
        const uint32_t head = head_.load(std::memory_order_acquire);
        if (head == tail) return false;
        out = items_[tail & (Capacity - 1)];
        tail_.store(tail + 1, std::memory_order_release);
        return true;
    }

    // Either side; a snapshot that may be stale by the time it is used.
    uint32_t size() const {
        return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire);
    }
    bool empty() const { return size() == 0; }
    static constexpr uint32_t capacity() { return Capacity; }
    // Items refused because the ring was full (written by the producer only).
    uint32_t overruns() const { return overruns_.load(std::memory_order_relaxed); }

private:
    T items_[Capacity] = {};
    std::atomic<uint32_t> head_{0};
    std::atomic<uint32_t> tail_{0};
    std::atomic<uint32_t> overruns_{0};
};

}  // namespace boards
