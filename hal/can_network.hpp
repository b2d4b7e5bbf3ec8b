#pragma once
#include <cstddef>
#include <cstdint>

#include "hal/can_bus.hpp"

namespace hal {

struct CanNodeInfo {
    uint8_t node_id = 0;
    uint8_t health = 0;  // uavcan.node.Health: 0 nominal .. 3 warning
    uint8_t mode = 0;    // uavcan.node.Mode: 0 operational .. 3 software update
    uint32_t uptime_s = 0;
    uint64_t last_seen_us = 0;
    bool online = false;
};

struct CanPortInfo {
    const char* name = "";  // e.g. "uavcan.node.Heartbeat.1.0"
    uint16_t port_id = 0;
    bool is_output = false;
    uint32_t transfers = 0;
    float rate_hz = 0.f;
    uint32_t errors = 0;
};

struct CanErrorCounter {
    const char* name = "";
    uint32_t count = 0;
};

// What the console's `can` command shows; the Cyphal node implements it.
class CanNetworkStatus {
public:
    virtual ~CanNetworkStatus() = default;
    virtual uint8_t local_node_id() const = 0;
    virtual CanBusCounters bus_counters() const = 0;
    virtual size_t node_count() const = 0;
    virtual bool node(size_t index, CanNodeInfo& out) const = 0;
    virtual size_t port_count() const = 0;
    virtual bool port(size_t index, CanPortInfo& out) const = 0;
    virtual size_t error_counter_count() const = 0;
    virtual bool error_counter(size_t index, CanErrorCounter& out) const = 0;
};

}  // namespace hal
