#pragma once
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hal/can_bus.hpp"
#include "sim_host/can/frame_sink.hpp"
#include "sim_host/world/profiled.hpp"

namespace simcan {

struct VirtualBusConfig {
    uint32_t bitrate = 1000000;
    size_t tx_queue_frames = 32;   // per endpoint, like a controller's mailboxes plus a FIFO
    size_t rx_queue_frames = 256;  // per endpoint
    uint64_t bus_off_recovery_us = 50000;
    uint64_t load_window_us = 1000000;
};

// Faults injected on the wire; probabilities are per frame.
struct FaultConfig {
    double drop_rate = 0.0;                // the frame vanishes for every receiver (the sender thinks it went)
    double corrupt_rate = 0.0;             // bits corrupted and caught by the CAN CRC: error frame, retransmission
    double undetected_corrupt_rate = 0.0;  // one data bit flipped and delivered (tests the transfer CRC)
    bool babbling = false;                 // a phantom node sending back-to-back frames
    uint32_t babble_id = 0;                // 29-bit; 0 wins every arbitration
};

// What became of a frame that won arbitration; reported to observers (fault accounting in tests).
enum class FrameFate : uint8_t { Delivered,
                                 Dropped,
                                 CorruptedRetransmitted,
                                 CorruptedDelivered,
                                 FlushedBusOff,
                                 Babble };

class FrameObserver {
public:
    virtual ~FrameObserver() = default;
    // sender is the endpoint index, or -1 for the babbling phantom.
    virtual void on_frame(const hal::CanFrame& frame, int sender, FrameFate fate) = 0;
};

struct VirtualBusStats {
    uint64_t frames_delivered = 0;
    uint64_t frames_dropped = 0;
    uint64_t frames_corrupted = 0;  // caught by CAN, retransmitted
    uint64_t frames_corrupted_delivered = 0;
    uint64_t frames_flushed_bus_off = 0;
    uint64_t babble_frames = 0;
    uint64_t busy_ns = 0;         // total wire time used
    double load = 0.0;            // busy fraction over the last complete window
    uint64_t max_latency_us = 0;  // longest queue-to-wire delay of a delivered frame
};

// A classic CAN bus shared by any number of nodes, advanced in lockstep with the simulation.
// Between two advance_to() calls endpoints queue frames; advance_to(t) then plays the wire up to
// t: each frame that wins arbitration (lowest identifier among the queued ones) occupies the bus
// for its worst-case stuffed length at the configured bitrate, so a tick holds only as many
// frames as fit and the rest wait, as on a real overloaded bus. Randomness comes only from the
// generator passed in, so a seeded simulation is reproducible.
class VirtualBus {
public:
    class Endpoint : public hal::CanBus {
    public:
        bool send(const hal::CanFrame& frame) override;
        bool receive(hal::CanFrame& frame) override;
        hal::CanBusCounters counters() const override { return counters_; }
        const std::string& name() const { return name_; }
        size_t index() const { return index_; }
        size_t tx_pending() const { return tx_.size(); }

    private:
        friend class VirtualBus;
        struct Pending {
            hal::CanFrame frame;
            uint64_t queued_us;
            uint64_t order;
        };
        Endpoint(VirtualBus& bus, std::string name, size_t index) : bus_(bus), name_(std::move(name)), index_(index) {}
        VirtualBus& bus_;
        std::string name_;
        size_t index_;
        std::vector<Pending> tx_;  // kept sorted by (identifier, order): priority-ordered mailboxes
        std::deque<hal::CanFrame> rx_;
        hal::CanBusCounters counters_;
        uint64_t bus_off_until_us_ = 0;
    };

    // uniform01 returns doubles in [0, 1) from the simulation's one seeded generator.
    VirtualBus(std::function<double()> uniform01, const VirtualBusConfig& config = VirtualBusConfig{});
    VirtualBus(const VirtualBus&) = delete;
    VirtualBus& operator=(const VirtualBus&) = delete;

    // References stay valid for the bus's lifetime.
    Endpoint& add_endpoint(const std::string& name);
    size_t endpoint_count() const { return endpoints_.size(); }
    Endpoint& endpoint(size_t index) { return *endpoints_[index]; }

    void set_faults(const FaultConfig& faults) { faults_ = faults; }
    const FaultConfig& faults() const { return faults_; }

    // The endpoint goes bus-off now: its queue is lost, it neither sends nor receives until it
    // recovers after config.bus_off_recovery_us.
    void force_bus_off(Endpoint& endpoint) { force_bus_off(endpoint, config_.bus_off_recovery_us); }
    void force_bus_off(Endpoint& endpoint, uint64_t recovery_us);

    void add_observer(FrameObserver& observer) { observers_.push_back(&observer); }
    // Frames as they appear on the wire (delivered, corrupted-delivered, babble) and an error
    // frame for each CRC-caught corruption: what a capture on a real bus would show.
    void add_tap(FrameSink& sink) { taps_.push_back(&sink); }

    // Plays the wire from the previous call up to now_us (mission time, microseconds).
    SIM_PROFILED void advance_to(uint64_t now_us);

    const VirtualBusStats& stats() const { return stats_; }
    uint64_t now_us() const { return now_us_; }

private:
    struct InFlight {
        bool active = false;
        hal::CanFrame frame;
        int sender = -1;
        uint64_t queued_us = 0;
        uint64_t done_ns = 0;
        FrameFate fate = FrameFate::Delivered;
    };

    bool enqueue(Endpoint& ep, const hal::CanFrame& frame);
    bool start_next_frame();
    void finish_frame();
    void notify(const hal::CanFrame& frame, int sender, FrameFate fate);
    void tap(const hal::CanFrame& frame);
    void update_bus_off(uint64_t now_us);
    uint64_t frame_ns(const hal::CanFrame& frame) const;

    std::function<double()> uniform01_;
    VirtualBusConfig config_;
    FaultConfig faults_;
    std::vector<std::unique_ptr<Endpoint>> endpoints_;
    std::vector<FrameObserver*> observers_;
    std::vector<FrameSink*> taps_;
    InFlight in_flight_;
    uint64_t cursor_ns_ = 0;  // wire time: the bus is busy until here
    uint64_t now_us_ = 0;
    uint64_t order_ = 0;
    uint64_t window_start_us_ = 0;
    uint64_t window_busy_ns_ = 0;
    VirtualBusStats stats_;
};

}  // namespace simcan
