#pragma once
#include <cstddef>
#include <cstdint>

#include "drivers/cyphal/can_id.hpp"
#include "drivers/cyphal/errors.hpp"
#include "drivers/cyphal/heartbeat.hpp"
#include "drivers/cyphal/rx_session.hpp"
#include "drivers/cyphal/transfer.hpp"
#include "hal/board.hpp"
#include "hal/can_bus.hpp"
#include "hal/can_network.hpp"

namespace cyphal {

using TransferHandler = void (*)(void* context, const Transfer& transfer);

struct NodeConfig {
    uint8_t node_id = 1;                        // 0..127
    uint64_t heartbeat_period_us = 1000000;     // Heartbeat.1.0 at 1 Hz
    uint64_t transfer_id_timeout_us = 2000000;  // specification's default
    uint64_t node_lost_timeout_us = 3000000;    // a node silent this long is lost
    uint64_t tx_deadline_us = 500000;           // queued frames older than this are dropped
    uint64_t rate_window_us = 1000000;          // per-port rate measurement window

    // This node-ID with every other setting at its default (simulated peripherals, tests).
    static NodeConfig with_id(uint8_t id) {
        NodeConfig c;
        c.node_id = id;
        return c;
    }
};

// A Cyphal/CAN node on one hal::CanBus, static memory only: fixed tables of subscriptions (each
// with its own reassembly slots, one per source), publications (each with its transfer-ID
// counter), a transmit queue and a node table fed by heartbeats. It publishes its own heartbeat.
// service() is its only entry from the I/O task: it drains the bus, dispatches transfers to the
// subscribers' handlers, sends the heartbeat when due, ages the node table and flushes the queue.
class Node : public hal::CanNetworkStatus, public hal::IoService {
public:
    static constexpr size_t kMaxSubscriptions = 12;  // a HIL board uses all 12: heartbeat, sonar, gimbal, IMU x2, fix, magnetometer, battery, barometer, camera, ESC readiness, HIL time
    static constexpr size_t kSessionsPerSubscription = 4;
    static constexpr size_t kMaxPublications = 12;
    static constexpr size_t kMaxPayload = 64;  // largest extent a port may have
    static constexpr size_t kMaxNodes = 16;
    static constexpr size_t kTxQueueFrames = 48;
    static constexpr size_t kMaxFramesPerService = 256;  // bounds the work a babbling bus causes

    Node(hal::CanBus& bus, const NodeConfig& config);
    Node(const Node&) = delete;
    Node& operator=(const Node&) = delete;

    // Registers a subject. extent is the largest payload accepted (<= kMaxPayload); name is
    // shown by the console. Returns false when the table is full or the arguments are invalid.
    bool subscribe(uint16_t subject_id, size_t extent, const char* name, TransferHandler handler, void* context);

    // Registers an output subject; returns its index for publish(), or -1.
    int advertise(uint16_t subject_id, const char* name, Priority priority = Priority::Nominal);

    // Queues one transfer (all its frames or none) and sends what the bus accepts now.
    bool publish(int publication, const uint8_t* payload, size_t size, uint64_t now_us);

    void service(uint64_t now_us) override;

    void set_health(Health health) { health_ = health; }
    void set_mode(Mode mode) { mode_ = mode; }
    void set_vendor_status(uint8_t code) { vendor_status_ = code; }

    const ErrorCounters& errors() const { return errors_; }
    uint32_t transfers_received() const { return transfers_received_; }
    uint32_t transfers_sent() const { return transfers_sent_; }
    uint8_t node_id() const { return config_.node_id; }
    // Online nodes in the table (not counting this one).
    size_t online_node_count() const;
    // The node table entry of node_id, if it ever sent a heartbeat.
    bool find_node(uint8_t node_id, hal::CanNodeInfo& out) const;

    // hal::CanNetworkStatus
    uint8_t local_node_id() const override { return config_.node_id; }
    hal::CanBusCounters bus_counters() const override { return bus_.counters(); }
    size_t node_count() const override { return node_count_; }
    bool node(size_t index, hal::CanNodeInfo& out) const override;
    size_t port_count() const override { return subscription_count_ + publication_count_; }
    bool port(size_t index, hal::CanPortInfo& out) const override;
    size_t error_counter_count() const override { return kErrorCount; }
    bool error_counter(size_t index, hal::CanErrorCounter& out) const override;

private:
    struct PortStats {
        uint32_t transfers = 0;
        uint32_t window_start_transfers = 0;
        float rate_hz = 0.f;
        uint32_t errors = 0;
    };
    struct Subscription {
        uint16_t subject_id = 0;
        size_t extent = 0;
        const char* name = "";
        TransferHandler handler = nullptr;
        void* context = nullptr;
        RxSession sessions[kSessionsPerSubscription];
        PortStats stats;
    };
    struct Publication {
        uint16_t subject_id = 0;
        const char* name = "";
        Priority priority = Priority::Nominal;
        uint8_t next_transfer_id = 0;
        PortStats stats;
    };
    struct QueuedFrame {
        hal::CanFrame frame;
        uint64_t deadline_us = 0;
    };

    void process_frame(const hal::CanFrame& frame);
    RxSession* session_for(Subscription& sub, uint8_t source);
    void flush_tx(uint64_t now_us);
    void enqueue_tx(const hal::CanFrame& frame, uint64_t deadline_us);
    void send_heartbeat(uint64_t now_us);
    void update_rates(uint64_t now_us);
    void on_heartbeat(const Transfer& transfer);
    static void heartbeat_handler(void* context, const Transfer& transfer);

    hal::CanBus& bus_;
    NodeConfig config_;
    Health health_ = Health::Nominal;
    Mode mode_ = Mode::Operational;
    uint8_t vendor_status_ = 0;

    Subscription subscriptions_[kMaxSubscriptions];
    size_t subscription_count_ = 0;
    uint8_t rx_buffers_[kMaxSubscriptions][kSessionsPerSubscription][kMaxPayload + kCrcSize] = {};
    Publication publications_[kMaxPublications];
    size_t publication_count_ = 0;
    int heartbeat_publication_ = -1;

    // Kept sorted by CAN identifier (stable, so a transfer's frames keep their order): the most
    // urgent frame is always offered to the controller first, and a low-priority transfer
    // queued earlier never delays a high-priority one (no inner priority inversion).
    QueuedFrame tx_queue_[kTxQueueFrames];
    size_t tx_size_ = 0;

    hal::CanNodeInfo nodes_[kMaxNodes];
    size_t node_count_ = 0;

    ErrorCounters errors_;
    uint32_t transfers_received_ = 0;
    uint32_t transfers_sent_ = 0;
    bool started_ = false;
    uint64_t start_us_ = 0;
    uint64_t next_heartbeat_us_ = 0;
    uint64_t window_start_us_ = 0;
    uint64_t now_us_ = 0;
};

}  // namespace cyphal
