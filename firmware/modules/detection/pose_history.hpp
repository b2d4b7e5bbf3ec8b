#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace detection {

// The vehicle's recent poses (attitude and position as the estimator published them), so that
// a detection, which arrives the camera's latency after its exposure, is turned into NED with
// the pose of its exposure: 0.1 s late in a 6 m/s turn the vehicle has moved 0.6 m and rolled,
// and the current pose puts every ray that far off. A fixed ring sampled at the detector's rate;
// between two samples the position is interpolated linearly and the attitude by slerp.
class PoseHistory {
public:
    static constexpr int kCapacity = 16;  // 0.8 s at 20 Hz: the longest camera delay (0.5 s) and margin

    struct Pose {
        uint64_t time_us = 0;
        Eigen::Quaternionf q_body_to_ned = Eigen::Quaternionf::Identity();
        Eigen::Vector3f position_ned = Eigen::Vector3f::Zero();
    };

    // Samples come in time order; one not newer than the newest is ignored.
    void push(const Pose& p) {
        if (size_ > 0 && p.time_us <= newest().time_us) return;
        if (size_ == kCapacity) {
            head_ = (head_ + 1) % kCapacity;
            --size_;
        }
        slots_[(head_ + size_) % kCapacity] = p;
        ++size_;
    }

    // The pose at t. A t after the newest sample gets the newest (it is at most one detector
    // period old); false for a t before the oldest, which the history no longer covers.
    bool at(uint64_t t_us, Pose& out) const {
        if (size_ == 0) return false;
        if (t_us >= newest().time_us) {
            out = newest();
            out.time_us = t_us;
            return true;
        }
        if (t_us < slot(0).time_us) return false;
        for (int i = size_ - 1; i > 0; --i) {
            const Pose& a = slot(i - 1);
            const Pose& b = slot(i);
            if (t_us < a.time_us) continue;
            const float w = static_cast<float>(t_us - a.time_us) / static_cast<float>(b.time_us - a.time_us);
            out.time_us = t_us;
            out.position_ned = a.position_ned + w * (b.position_ned - a.position_ned);
            out.q_body_to_ned = a.q_body_to_ned.slerp(w, b.q_body_to_ned);
            return true;
        }
        out = slot(0);
        return true;
    }

    int size() const { return size_; }
    void clear() { head_ = size_ = 0; }

private:
    const Pose& slot(int i) const { return slots_[(head_ + i) % kCapacity]; }
    const Pose& newest() const { return slot(size_ - 1); }

    Pose slots_[kCapacity];
    int head_ = 0;
    int size_ = 0;
};

}  // namespace detection
