// libFuzzer target: the firmware's receive path. The input is a stream of frames (4 bytes id,
// 1 byte flags/length, the data, 2 bytes of time step) fed to a Node with subscriptions of
// several extents, the heartbeat/node table included, serviced between frames.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "drivers/cyphal/node.hpp"

namespace {
class FuzzBus : public hal::CanBus {
public:
    const uint8_t* data = nullptr;
    size_t size = 0;
    size_t pos = 0;
    uint64_t now_us = 0;
    bool have_pending = false;
    hal::CanFrame pending;

    bool next(hal::CanFrame& f) {
        if (size - pos < 5) return false;
        f = hal::CanFrame{};
        std::memcpy(&f.id, data + pos, 4);
        const uint8_t meta = data[pos + 4];
        pos += 5;
        f.flags = (meta & 0x80) ? 0u : hal::CanFrame::kExtendedFlag;
        if ((meta & 0x40) != 0) f.flags |= hal::CanFrame::kRemoteFlag;
        if ((meta & 0x20) != 0 && (meta & 0x10) != 0) f.flags |= hal::CanFrame::kErrorFlag;
        f.len = static_cast<uint8_t>(meta & 0x0F);  // up to 15: lengths over 8 must be refused
        const size_t n = f.len > 8 ? 8 : f.len;
        if (size - pos < n) return false;
        std::memcpy(f.data, data + pos, n);
        pos += n;
        if (size - pos >= 2) {
            now_us += static_cast<uint64_t>(data[pos] | (data[pos + 1] << 8)) * 37u;
            pos += 2;
        }
        f.timestamp_us = now_us;
        return true;
    }
    bool send(const hal::CanFrame&) override { return (pos & 3) != 0; }  // sometimes refuses
    bool receive(hal::CanFrame& f) override {
        // One frame per service() call so timeouts and the node table age between frames.
        if (have_pending) return false;
        have_pending = true;
        return next(f);
    }
    hal::CanBusCounters counters() const override { return {}; }
};

struct Sink {
    size_t extent = 0;
    static void handler(void* ctx, const cyphal::Transfer& t) {
        const auto* self = static_cast<Sink*>(ctx);
        if (t.size > self->extent || (t.size > 0 && t.payload == nullptr)) __builtin_trap();
        volatile uint8_t sum = 0;
        for (size_t i = 0; i < t.size; ++i) sum = static_cast<uint8_t>(sum + t.payload[i]);
        (void)sum;
    }
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    FuzzBus bus;
    bus.data = data;
    bus.size = size;
    cyphal::NodeConfig cfg;
    cfg.node_id = 1;
    cyphal::Node node(bus, cfg);
    Sink small{7}, mid{11}, big{cyphal::Node::kMaxPayload};
    node.subscribe(1100, 11, "range", &Sink::handler, &mid);
    node.subscribe(0, 7, "small", &Sink::handler, &small);
    node.subscribe(1234, cyphal::Node::kMaxPayload, "big", &Sink::handler, &big);
    const int pub = node.advertise(1200, "cmd");
    size_t guard = 0;
    while (bus.pos < size && guard++ < 100000) {
        bus.have_pending = false;
        const size_t before = bus.pos;
        node.service(bus.now_us);
        if (bus.pos == before) break;
        if ((bus.pos & 7) == 0) {
            const uint8_t p[8] = {1, 2, 3, 4, 5, 6, 7, 8};
            node.publish(pub, p, bus.pos % 9, bus.now_us);
        }
    }
    // Every counter the console reads stays readable.
    hal::CanErrorCounter c;
    for (size_t i = 0; i < node.error_counter_count(); ++i) node.error_counter(i, c);
    hal::CanNodeInfo info;
    for (size_t i = 0; i < node.node_count(); ++i) node.node(i, info);
    if (node.node_count() > cyphal::Node::kMaxNodes) __builtin_trap();
    return 0;
}
