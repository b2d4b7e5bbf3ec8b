#include "sim_host/can/virtual_bus.hpp"

#include <algorithm>

#include "sim_host/can/frame_timing.hpp"

namespace simcan {
namespace {
// CAN arbitration compares the identifier bits as they go on the wire: the 11 base bits, then
// SRR/IDE (recessive for extended frames, so a standard frame wins a tie), then the 18 extension
// bits. A lower key wins.
uint64_t arbitration_key(const hal::CanFrame& f) {
    if (f.extended()) {
        const uint32_t id = f.id & 0x1FFFFFFFu;
        return (static_cast<uint64_t>(id >> 18) << 19) | (1u << 18) | (id & 0x3FFFFu);
    }
    return static_cast<uint64_t>(f.id & 0x7FFu) << 19;
}

constexpr uint32_t kCanErrProt = 0x00000008u;  // linux/can/error.h: protocol violation class
}  // namespace

bool VirtualBus::Endpoint::send(const hal::CanFrame& frame) { return bus_.enqueue(*this, frame); }

bool VirtualBus::Endpoint::receive(hal::CanFrame& frame) {
    if (rx_.empty()) {
        return false;
    }
    frame = rx_.front();
    rx_.pop_front();
    return true;
}

VirtualBus::VirtualBus(std::function<double()> uniform01, const VirtualBusConfig& config)
    : uniform01_(std::move(uniform01)), config_(config) {}

VirtualBus::Endpoint& VirtualBus::add_endpoint(const std::string& name) {
    endpoints_.emplace_back(new Endpoint(*this, name, endpoints_.size()));
    return *endpoints_.back();
}

bool VirtualBus::enqueue(Endpoint& ep, const hal::CanFrame& frame) {
    if (ep.counters_.bus_off || ep.tx_.size() >= config_.tx_queue_frames || frame.len > 8) {
        ++ep.counters_.tx_dropped;
        return false;
    }
    Endpoint::Pending p{frame, now_us_, order_++};
    const uint64_t key = arbitration_key(frame);
    auto pos = std::upper_bound(ep.tx_.begin(), ep.tx_.end(), key, [](uint64_t k, const Endpoint::Pending& q) {
        return k < arbitration_key(q.frame);
    });
    ep.tx_.insert(pos, p);
    return true;
}

uint64_t VirtualBus::frame_ns(const hal::CanFrame& frame) const {
    return static_cast<uint64_t>(worst_case_frame_bits(frame)) * 1000000000ull / config_.bitrate;
}

void VirtualBus::force_bus_off(Endpoint& ep, uint64_t recovery_us) {
    for (const auto& p : ep.tx_) {
        ++stats_.frames_flushed_bus_off;
        notify(p.frame, static_cast<int>(ep.index_), FrameFate::FlushedBusOff);
    }
    ep.tx_.clear();
    ep.rx_.clear();
    if (!ep.counters_.bus_off) {
        ++ep.counters_.bus_off_events;
    }
    ep.counters_.bus_off = true;
    ep.bus_off_until_us_ = now_us_ + recovery_us;
}

void VirtualBus::update_bus_off(uint64_t now_us) {
    for (auto& ep : endpoints_) {
        if (ep->counters_.bus_off && now_us >= ep->bus_off_until_us_) {
            ep->counters_.bus_off = false;
        }
    }
}

void VirtualBus::notify(const hal::CanFrame& frame, int sender, FrameFate fate) {
    for (FrameObserver* o : observers_) {
        o->on_frame(frame, sender, fate);
    }
}

void VirtualBus::tap(const hal::CanFrame& frame) {
    for (FrameSink* s : taps_) {
        s->write(frame);
    }
}

bool VirtualBus::start_next_frame() {
    Endpoint* best = nullptr;
    for (auto& ep : endpoints_) {
        if (ep->counters_.bus_off || ep->tx_.empty()) {
            continue;
        }
        if (best == nullptr || arbitration_key(ep->tx_.front().frame) < arbitration_key(best->tx_.front().frame)) {
            best = ep.get();
        }
    }
    InFlight& f = in_flight_;
    if (faults_.babbling) {
        hal::CanFrame babble;
        babble.id = faults_.babble_id & 0x1FFFFFFFu;
        babble.flags = hal::CanFrame::kExtendedFlag;
        babble.len = 8;
        for (uint8_t& b : babble.data) b = 0xFF;
        if (best == nullptr || arbitration_key(babble) <= arbitration_key(best->tx_.front().frame)) {
            f.active = true;
            f.frame = babble;
            f.sender = -1;
            f.queued_us = now_us_;
            f.fate = FrameFate::Babble;
            f.done_ns = cursor_ns_ + frame_ns(babble);
            window_busy_ns_ += f.done_ns - cursor_ns_;
            stats_.busy_ns += f.done_ns - cursor_ns_;
            return true;
        }
    }
    if (best == nullptr) {
        return false;
    }
    const Endpoint::Pending head = best->tx_.front();
    f.active = true;
    f.frame = head.frame;
    f.sender = static_cast<int>(best->index_);
    f.queued_us = head.queued_us;
    uint64_t duration = frame_ns(head.frame);
    // Draw only for enabled faults, so a bus without faults leaves the generator untouched.
    if (faults_.corrupt_rate > 0.0 && uniform01_() < faults_.corrupt_rate) {
        f.fate = FrameFate::CorruptedRetransmitted;  // stays queued: the controller retries
        duration += static_cast<uint64_t>(kErrorFrameBits) * 1000000000ull / config_.bitrate;
    } else {
        best->tx_.erase(best->tx_.begin());
        if (faults_.drop_rate > 0.0 && uniform01_() < faults_.drop_rate) {
            f.fate = FrameFate::Dropped;
        } else if (faults_.undetected_corrupt_rate > 0.0 && f.frame.len > 0 &&
                   uniform01_() < faults_.undetected_corrupt_rate) {
            const uint32_t bits = 8u * f.frame.len;
            const uint32_t bit = std::min(bits - 1u, static_cast<uint32_t>(uniform01_() * bits));
            f.frame.data[bit / 8] = static_cast<uint8_t>(f.frame.data[bit / 8] ^ (1u << (bit % 8)));
            f.fate = FrameFate::CorruptedDelivered;
        } else {
            f.fate = FrameFate::Delivered;
        }
    }
    f.done_ns = cursor_ns_ + duration;
    window_busy_ns_ += duration;
    stats_.busy_ns += duration;
    return true;
}

void VirtualBus::finish_frame() {
    InFlight& f = in_flight_;
    f.active = false;
    f.frame.timestamp_us = f.done_ns / 1000u;
    Endpoint* sender = f.sender >= 0 ? endpoints_[static_cast<size_t>(f.sender)].get() : nullptr;
    switch (f.fate) {
        case FrameFate::CorruptedRetransmitted: {
            ++stats_.frames_corrupted;
            for (auto& ep : endpoints_) {
                if (!ep->counters_.bus_off) {
                    ++ep->counters_.error_frames;
                }
            }
            hal::CanFrame err;
            err.timestamp_us = f.frame.timestamp_us;
            err.id = kCanErrProt;
            err.flags = hal::CanFrame::kErrorFlag;
            err.len = 8;
            tap(err);
            notify(f.frame, f.sender, f.fate);
            return;
        }
        case FrameFate::Dropped:
            ++stats_.frames_dropped;
            if (sender != nullptr) ++sender->counters_.tx_frames;
            notify(f.frame, f.sender, f.fate);
            return;
        case FrameFate::Babble:
            ++stats_.babble_frames;
            break;
        case FrameFate::CorruptedDelivered:
            ++stats_.frames_corrupted_delivered;
            break;
        default:
            ++stats_.frames_delivered;
            break;
    }
    if (sender != nullptr) {
        ++sender->counters_.tx_frames;
        stats_.max_latency_us = std::max(stats_.max_latency_us, f.frame.timestamp_us - std::min(f.queued_us, f.frame.timestamp_us));
    }
    for (auto& ep : endpoints_) {
        if (ep.get() == sender || ep->counters_.bus_off) {
            continue;
        }
        if (ep->rx_.size() >= config_.rx_queue_frames) {
            ++ep->counters_.rx_overruns;
            continue;
        }
        ep->rx_.push_back(f.frame);
        ++ep->counters_.rx_frames;
    }
    tap(f.frame);
    notify(f.frame, f.sender, f.fate);
}

void VirtualBus::advance_to(uint64_t now_us) {
    if (now_us < now_us_) {
        return;
    }
    update_bus_off(now_us_);
    const uint64_t tick_start_ns = now_us_ * 1000u;
    const uint64_t end_ns = now_us * 1000u;
    for (;;) {
        if (in_flight_.active) {
            if (in_flight_.done_ns > end_ns) {
                break;
            }
            cursor_ns_ = in_flight_.done_ns;
            finish_frame();
            continue;
        }
        // An idle bus picks up frames queued since the last call from the start of this tick.
        cursor_ns_ = std::max(cursor_ns_, tick_start_ns);
        if (cursor_ns_ >= end_ns || !start_next_frame()) {
            break;
        }
    }
    now_us_ = now_us;
    update_bus_off(now_us);
    if (now_us >= window_start_us_ + config_.load_window_us) {
        stats_.load = static_cast<double>(window_busy_ns_) / (static_cast<double>(now_us - window_start_us_) * 1000.0);
        window_busy_ns_ = 0;
        window_start_us_ = now_us;
    }
}

}  // namespace simcan
