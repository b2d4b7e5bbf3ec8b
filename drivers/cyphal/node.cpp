#include "drivers/cyphal/node.hpp"

#include "drivers/cyphal/frame_parser.hpp"

namespace cyphal {

Node::Node(hal::CanBus& bus, const NodeConfig& config) : bus_(bus), config_(config) {
    config_.node_id = static_cast<uint8_t>(config_.node_id & kMaxNodeId);
    heartbeat_publication_ = advertise(Heartbeat::kFixedSubjectId, "uavcan.node.Heartbeat.1.0");
    subscribe(Heartbeat::kFixedSubjectId, Heartbeat::kExtent, "uavcan.node.Heartbeat.1.0", &Node::heartbeat_handler,
              this);
}

bool Node::subscribe(uint16_t subject_id, size_t extent, const char* name, TransferHandler handler, void* context) {
    if (subscription_count_ >= kMaxSubscriptions || subject_id > kMaxSubjectId || extent > kMaxPayload ||
        handler == nullptr) {
        return false;
    }
    for (size_t i = 0; i < subscription_count_; ++i) {
        if (subscriptions_[i].subject_id == subject_id) {
            return false;  // one handler per subject keeps dispatch a single lookup
        }
    }
    Subscription& sub = subscriptions_[subscription_count_];
    sub.subject_id = subject_id;
    sub.extent = extent;
    sub.name = name != nullptr ? name : "";
    sub.handler = handler;
    sub.context = context;
    ++subscription_count_;
    return true;
}

int Node::advertise(uint16_t subject_id, const char* name, Priority priority) {
    if (publication_count_ >= kMaxPublications || subject_id > kMaxSubjectId) {
        return -1;
    }
    Publication& pub = publications_[publication_count_];
    pub.subject_id = subject_id;
    pub.name = name != nullptr ? name : "";
    pub.priority = priority;
    return static_cast<int>(publication_count_++);
}

bool Node::publish(int publication, const uint8_t* payload, size_t size, uint64_t now_us) {
    if (publication < 0 || static_cast<size_t>(publication) >= publication_count_) {
        return false;
    }
    if (size > kMaxPayload) {
        errors_.add(Error::TxTooLarge);
        return false;
    }
    const size_t needed = frames_for_payload(size);
    if (tx_size_ + needed > kTxQueueFrames) {
        errors_.add(Error::TxQueueFull);
        return false;
    }
    Publication& pub = publications_[publication];
    hal::CanFrame frames[frames_for_payload(kMaxPayload)];
    const uint32_t can_id = encode_message_id(pub.priority, pub.subject_id, config_.node_id);
    const size_t n = split_transfer(can_id, pub.next_transfer_id, payload, size, now_us, frames,
                                    sizeof frames / sizeof frames[0]);
    for (size_t i = 0; i < n; ++i) {
        enqueue_tx(frames[i], now_us + config_.tx_deadline_us);
    }
    pub.next_transfer_id = static_cast<uint8_t>((pub.next_transfer_id + 1) % kTransferIdModulo);
    ++pub.stats.transfers;
    ++transfers_sent_;
    flush_tx(now_us);
    return true;
}

void Node::enqueue_tx(const hal::CanFrame& frame, uint64_t deadline_us) {
    // After every queued frame with an identifier <= this one: lowest identifier first, FIFO
    // among equals.
    size_t pos = tx_size_;
    while (pos > 0 && tx_queue_[pos - 1].frame.id > frame.id) {
        tx_queue_[pos] = tx_queue_[pos - 1];
        --pos;
    }
    tx_queue_[pos].frame = frame;
    tx_queue_[pos].deadline_us = deadline_us;
    ++tx_size_;
}

void Node::flush_tx(uint64_t now_us) {
    size_t kept = 0;
    for (size_t i = 0; i < tx_size_; ++i) {
        if (now_us > tx_queue_[i].deadline_us) {
            errors_.add(Error::TxExpired);
        } else {
            tx_queue_[kept++] = tx_queue_[i];
        }
    }
    tx_size_ = kept;
    size_t sent = 0;
    while (sent < tx_size_ && bus_.send(tx_queue_[sent].frame)) {
        ++sent;  // stops at the first refusal: the controller is full or bus-off, retry later
    }
    for (size_t i = sent; i < tx_size_; ++i) {
        tx_queue_[i - sent] = tx_queue_[i];
    }
    tx_size_ -= sent;
}

RxSession* Node::session_for(Subscription& sub, uint8_t source) {
    const size_t sub_index = static_cast<size_t>(&sub - subscriptions_);
    RxSession* reuse = nullptr;
    for (size_t i = 0; i < kSessionsPerSubscription; ++i) {
        RxSession& s = sub.sessions[i];
        if (s.in_use() && s.source_node_id() == source) {
            return &s;
        }
    }
    for (size_t i = 0; i < kSessionsPerSubscription && reuse == nullptr; ++i) {
        if (!sub.sessions[i].in_use()) {
            reuse = &sub.sessions[i];
        }
    }
    if (reuse == nullptr) {
        // A slot whose source has been quiet past the timeout may be taken by a new source.
        for (RxSession& s : sub.sessions) {
            if (!s.in_progress() && now_us_ > s.last_activity_us() + config_.transfer_id_timeout_us &&
                (reuse == nullptr || s.last_activity_us() < reuse->last_activity_us())) {
                reuse = &s;
            }
        }
    }
    if (reuse == nullptr) {
        return nullptr;
    }
    reuse->init(rx_buffers_[sub_index][reuse - sub.sessions], sub.extent, source);
    return reuse;
}

void Node::process_frame(const hal::CanFrame& frame) {
    RxFrame rx;
    Error why = Error::Count;
    if (!parse_frame(frame, rx, why)) {
        errors_.add(why);
        return;
    }
    // Timeouts and the node table need frame times on the clock of service(). A backend without
    // timestamps (0) or on another time base (kernel epoch time, ahead of mission time) gets the
    // time of this service() call, at most one I/O period late.
    if (rx.timestamp_us == 0 || rx.timestamp_us > now_us_) {
        rx.timestamp_us = now_us_;
    }
    if (rx.id.kind != FrameKind::Message) {
        errors_.add(Error::ServiceIgnored);
        return;
    }
    // Controllers do not receive their own frames, so this source is a second node with our ID:
    // its transfers would corrupt our sessions' view of "self"; drop and make it visible.
    if (!rx.id.anonymous && rx.id.source_node_id == config_.node_id) {
        errors_.add(Error::NodeIdConflict);
        return;
    }
    Subscription* sub = nullptr;
    for (size_t i = 0; i < subscription_count_; ++i) {
        if (subscriptions_[i].subject_id == rx.id.port_id) {
            sub = &subscriptions_[i];
            break;
        }
    }
    if (sub == nullptr) {
        errors_.add(Error::NoSubscriber);
        return;
    }
    Transfer t;
    t.port_id = rx.id.port_id;
    t.priority = rx.id.priority;
    t.transfer_id = rx.tail.transfer_id;
    if (rx.id.anonymous) {
        // Anonymous transfers are single-frame by rule and have no session to track.
        if (rx.size > sub->extent) {
            errors_.add(Error::Oversize);
            ++sub->stats.errors;
            return;
        }
        t.source_node_id = kAnonymousSource;
        t.timestamp_us = rx.timestamp_us;
        t.payload = rx.payload;
        t.size = rx.size;
    } else {
        RxSession* session = session_for(*sub, rx.id.source_node_id);
        if (session == nullptr) {
            errors_.add(Error::NoSessionSlot);
            ++sub->stats.errors;
            return;
        }
        const uint32_t errors_before = errors_.abandoned_transfers();
        const bool complete = session->accept(rx, config_.transfer_id_timeout_us, errors_);
        sub->stats.errors += errors_.abandoned_transfers() - errors_before;
        if (!complete) {
            return;
        }
        t.source_node_id = rx.id.source_node_id;
        t.timestamp_us = session->start_timestamp_us();
        t.payload = session->payload();
        t.size = session->size();
    }
    ++sub->stats.transfers;
    ++transfers_received_;
    sub->handler(sub->context, t);
}

void Node::heartbeat_handler(void* context, const Transfer& transfer) {
    static_cast<Node*>(context)->on_heartbeat(transfer);
}

void Node::on_heartbeat(const Transfer& transfer) {
    if (transfer.source_node_id == kAnonymousSource) {
        return;
    }
    const Heartbeat hb = deserialize_heartbeat(transfer.payload, transfer.size);
    hal::CanNodeInfo* entry = nullptr;
    for (size_t i = 0; i < node_count_; ++i) {
        if (nodes_[i].node_id == transfer.source_node_id) {
            entry = &nodes_[i];
        }
    }
    if (entry == nullptr) {
        if (node_count_ >= kMaxNodes) {
            errors_.add(Error::NodeTableFull);
            return;
        }
        entry = &nodes_[node_count_++];
        entry->node_id = transfer.source_node_id;
    }
    entry->health = static_cast<uint8_t>(hb.health);
    entry->mode = static_cast<uint8_t>(hb.mode);
    entry->uptime_s = hb.uptime_s;
    entry->last_seen_us = transfer.timestamp_us;
    entry->online = true;
}

void Node::send_heartbeat(uint64_t now_us) {
    Heartbeat hb;
    hb.uptime_s = static_cast<uint32_t>((now_us - start_us_) / 1000000u);
    hb.health = health_;
    hb.mode = mode_;
    hb.vendor_specific_status_code = vendor_status_;
    uint8_t buffer[Heartbeat::kSize];
    const size_t n = serialize(hb, buffer, sizeof buffer);
    publish(heartbeat_publication_, buffer, n, now_us);
}

void Node::update_rates(uint64_t now_us) {
    const uint64_t elapsed = now_us - window_start_us_;
    if (elapsed < config_.rate_window_us) {
        return;
    }
    const float seconds = static_cast<float>(elapsed) * 1e-6f;
    for (size_t i = 0; i < subscription_count_; ++i) {
        PortStats& s = subscriptions_[i].stats;
        s.rate_hz = static_cast<float>(s.transfers - s.window_start_transfers) / seconds;
        s.window_start_transfers = s.transfers;
    }
    for (size_t i = 0; i < publication_count_; ++i) {
        PortStats& s = publications_[i].stats;
        s.rate_hz = static_cast<float>(s.transfers - s.window_start_transfers) / seconds;
        s.window_start_transfers = s.transfers;
    }
    window_start_us_ = now_us;
}

void Node::service(uint64_t now_us) {
    if (!started_) {
        started_ = true;
        start_us_ = now_us;
        next_heartbeat_us_ = now_us;
        window_start_us_ = now_us;
    }
    now_us_ = now_us;
    hal::CanFrame frame;
    for (size_t i = 0; i < kMaxFramesPerService && bus_.receive(frame); ++i) {
        process_frame(frame);
    }
    for (size_t i = 0; i < subscription_count_; ++i) {
        for (RxSession& s : subscriptions_[i].sessions) {
            const uint32_t before = errors_[Error::Timeout];
            s.expire(now_us, config_.transfer_id_timeout_us, errors_);
            subscriptions_[i].stats.errors += errors_[Error::Timeout] - before;
        }
    }
    if (now_us >= next_heartbeat_us_) {
        send_heartbeat(now_us);
        // Keep the 1 Hz grid even when service() runs late, without bursts to catch up.
        next_heartbeat_us_ += config_.heartbeat_period_us;
        if (next_heartbeat_us_ <= now_us) {
            next_heartbeat_us_ = now_us + config_.heartbeat_period_us;
        }
    }
    for (size_t i = 0; i < node_count_; ++i) {
        if (nodes_[i].online && now_us > nodes_[i].last_seen_us + config_.node_lost_timeout_us) {
            nodes_[i].online = false;
        }
    }
    update_rates(now_us);
    flush_tx(now_us);
}

size_t Node::online_node_count() const {
    size_t n = 0;
    for (size_t i = 0; i < node_count_; ++i) {
        n += nodes_[i].online ? 1u : 0u;
    }
    return n;
}

bool Node::find_node(uint8_t node_id, hal::CanNodeInfo& out) const {
    for (size_t i = 0; i < node_count_; ++i) {
        if (nodes_[i].node_id == node_id) {
            out = nodes_[i];
            return true;
        }
    }
    return false;
}

bool Node::node(size_t index, hal::CanNodeInfo& out) const {
    if (index >= node_count_) {
        return false;
    }
    out = nodes_[index];
    return true;
}

bool Node::port(size_t index, hal::CanPortInfo& out) const {
    const PortStats* stats = nullptr;
    if (index < subscription_count_) {
        const Subscription& s = subscriptions_[index];
        out.name = s.name;
        out.port_id = s.subject_id;
        out.is_output = false;
        stats = &s.stats;
    } else if (index < subscription_count_ + publication_count_) {
        const Publication& p = publications_[index - subscription_count_];
        out.name = p.name;
        out.port_id = p.subject_id;
        out.is_output = true;
        stats = &p.stats;
    } else {
        return false;
    }
    out.transfers = stats->transfers;
    out.rate_hz = stats->rate_hz;
    out.errors = stats->errors;
    return true;
}

bool Node::error_counter(size_t index, hal::CanErrorCounter& out) const {
    if (index >= kErrorCount) {
        return false;
    }
    out.name = error_name(static_cast<Error>(index));
    out.count = errors_.count[index];
    return true;
}

}  // namespace cyphal
