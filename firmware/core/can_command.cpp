#include "firmware/core/builtin_commands.hpp"

namespace core {

bool run_can_command(void* context, const Args&, Printer& out) {
    BuiltinContext& c = *static_cast<BuiltinContext*>(context);
    if (c.can == nullptr) {
        out.print("can: this board has no CAN network\n");
        return false;
    }
    hal::CanNetworkStatus& can = *c.can;
    hal::CanBusCounters b = can.bus_counters();
    out.printf("local node %u; tx %lu rx %lu tx_dropped %lu rx_overruns %lu error_frames %lu bus_off %lu%s\n",
               can.local_node_id(), static_cast<unsigned long>(b.tx_frames), static_cast<unsigned long>(b.rx_frames),
               static_cast<unsigned long>(b.tx_dropped), static_cast<unsigned long>(b.rx_overruns),
               static_cast<unsigned long>(b.error_frames), static_cast<unsigned long>(b.bus_off_events),
               b.bus_off ? " (BUS OFF)" : "");
    out.printf("%-5s %-7s %-6s %-6s %10s %12s\n", "node", "status", "health", "mode", "uptime_s", "last_seen_s");
    for (size_t k = 0; k < can.node_count(); ++k) {
        hal::CanNodeInfo n;
        if (!can.node(k, n)) continue;
        out.printf("%-5u %-7s %-6u %-6u %10lu %12.3f\n", n.node_id, n.online ? "online" : "LOST", n.health, n.mode,
                   static_cast<unsigned long>(n.uptime_s), static_cast<double>(n.last_seen_us) * 1e-6);
    }
    out.printf("%-36s %-4s %5s %10s %8s %7s\n", "port", "dir", "id", "transfers", "rate_hz", "errors");
    for (size_t k = 0; k < can.port_count(); ++k) {
        hal::CanPortInfo p;
        if (!can.port(k, p)) continue;
        out.printf("%-36s %-4s %5u %10lu %8.1f %7lu\n", p.name, p.is_output ? "out" : "in", p.port_id,
                   static_cast<unsigned long>(p.transfers), static_cast<double>(p.rate_hz),
                   static_cast<unsigned long>(p.errors));
    }
    for (size_t k = 0; k < can.error_counter_count(); ++k) {
        hal::CanErrorCounter e;
        if (can.error_counter(k, e) && e.count > 0) out.printf("  %s: %lu\n", e.name, static_cast<unsigned long>(e.count));
    }
    return true;
}

}  // namespace core
