#pragma once
#include <atomic>
#include <cstddef>
#include <cstdint>

namespace boards {

// The byte ring of a UART: single producer, single consumer (an interrupt handler on one side,
// the main loop on the other), as SpscRing, but over storage the board hands in, so each UART's
// buffers are sized for its link (a console, SLCAN, MAVLink) instead of one size for all. The
// storage's length must be a power of two (checked where the array's size is known); indices run
// freely, so full and empty are told apart without a spare byte.
class ByteRing {
public:
    template <size_t N>
    explicit ByteRing(uint8_t (&storage)[N]) : items_(storage), mask_(static_cast<uint32_t>(N - 1)) {
        static_assert(N >= 2 && N <= (1u << 31) && (N & (N - 1)) == 0, "a ring's storage must be a power of two");
    }
    ByteRing(const ByteRing&) = delete;
    ByteRing& operator=(const ByteRing&) = delete;

    // Producer side. False (and a counted overrun) when the ring is full.
    bool push(uint8_t item) {
        const uint32_t head = head_.load(std::memory_order_relaxed);
        const uint32_t tail = tail_.load(std::memory_order_acquire);
        if (head - tail > mask_) {
            overruns_.store(overruns_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
            return false;
        }
        items_[head & mask_] = item;
        head_.store(head + 1, std::memory_order_release);
        // The most ever held, for sizing the storage from a real flight.
        if (head + 1 - tail > high_water_.load(std::memory_order_relaxed)) {
            high_water_.store(head + 1 - tail, std::memory_order_relaxed);
        }
        return true;
    }

    // Consumer side. False when empty.
    bool pop(uint8_t& out) {
        const uint32_t tail = tail_.load(std::memory_order_relaxed);
        const uint32_t head = head_.load(std::memory_order_acquire);
        if (head == tail) return false;
        out = items_[tail & mask_];
        tail_.store(tail + 1, std::memory_order_release);
        return true;
    }

    // Either side; snapshots that may be stale by the time they are used (free() only grows
    // under the producer, so the producer may trust it).
    uint32_t size() const { return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire); }
    uint32_t free() const { return capacity() - size(); }
    uint32_t capacity() const { return mask_ + 1; }
    // Producer's counters: bytes refused while full, and the most bytes held at once.
    uint32_t overruns() const { return overruns_.load(std::memory_order_relaxed); }
    uint32_t high_water() const { return high_water_.load(std::memory_order_relaxed); }

private:
    uint8_t* items_;
    uint32_t mask_;
    std::atomic<uint32_t> head_{0};
    std::atomic<uint32_t> tail_{0};
    std::atomic<uint32_t> overruns_{0};
    std::atomic<uint32_t> high_water_{0};
};

}  // namespace boards
