#pragma once
#include <Eigen/Core>
#include <cstdint>

namespace tracking {

// A detection waiting for the tracker's delayed horizon to reach its exposure time.
struct PendingDetection {
    uint64_t exposure_us = 0;
    Eigen::Vector3f position = Eigen::Vector3f::Zero();
    Eigen::Matrix3f covariance = Eigen::Matrix3f::Identity();
};

// Detections in arrival order (which is exposure order: one camera, one latency), held until the
// horizon passes them. Fixed capacity: at 30 Hz with 0.5 s of delay no more than a few are ever
// waiting (a detection waits out one detector period and one tracker tick past the camera's
// latency: 0.07 s, three at 30 Hz); a full queue hands its oldest back to be fused at once rather
// than lose it. Four, because the board's RAM is counted in bytes.
class DetectionQueue {
public:
    static constexpr int kCapacity = 4;

    // False when the queue was full: evicted then holds the oldest, which the caller fuses now.
    bool push(const PendingDetection& d, PendingDetection& evicted) {
        bool room = true;
        if (size_ == kCapacity) {
            evicted = slots_[head_];
            head_ = (head_ + 1) % kCapacity;
            --size_;
            room = false;
        }
        slots_[(head_ + size_) % kCapacity] = d;
        ++size_;
        return room;
    }

    // The oldest detection exposed at or before horizon_us, removed; false when none.
    bool pop_due(uint64_t horizon_us, PendingDetection& out) {
        if (size_ == 0 || slots_[head_].exposure_us > horizon_us) return false;
        out = slots_[head_];
        head_ = (head_ + 1) % kCapacity;
        --size_;
        return true;
    }

    // The newest one, removed with all the others (a new track starts from the latest).
    bool take_newest(PendingDetection& out) {
        if (size_ == 0) return false;
        out = slots_[(head_ + size_ - 1) % kCapacity];
        clear();
        return true;
    }

    void clear() { head_ = size_ = 0; }
    int size() const { return size_; }

private:
    PendingDetection slots_[kCapacity];
    int head_ = 0;
    int size_ = 0;
};

}  // namespace tracking
