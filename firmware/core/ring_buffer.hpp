#pragma once
#include <cstddef>

namespace core {

// Fixed-capacity FIFO of values, statically allocated. push() on a full buffer drops the oldest
// (and says so), because for a sensor history the newest sample is the one worth keeping.
template <typename T, size_t N>
class RingBuffer {
public:
    static constexpr size_t kCapacity = N;

    // False when the oldest value had to be dropped to make room.
    bool push(const T& v) {
        bool kept_all = true;
        if (count_ == N) {
            pop();
            kept_all = false;
        }
        items_[(head_ + count_) % N] = v;
        ++count_;
        return kept_all;
    }
    void pop() {
        if (count_ == 0) return;
        head_ = (head_ + 1) % N;
        --count_;
    }
    void clear() { head_ = count_ = 0; }
    const T& front() const { return items_[head_]; }
    const T& back() const { return items_[(head_ + count_ - 1) % N]; }
    // i = 0 is the oldest.
    const T& operator[](size_t i) const { return items_[(head_ + i) % N]; }
    size_t size() const { return count_; }
    bool empty() const { return count_ == 0; }
    bool full() const { return count_ == N; }

private:
    T items_[N] = {};
    size_t head_ = 0;
    size_t count_ = 0;
};

}  // namespace core
