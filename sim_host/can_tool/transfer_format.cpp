#include "sim_host/can_tool/transfer_format.hpp"

#include <cstdio>

#include "drivers/cyphal/heartbeat.hpp"
#include "drivers/cyphal/length_scalar.hpp"
#include "drivers/gimbal/gimbal_types.hpp"

namespace cantool {

void SubjectMap::set(uint16_t subject, PortType type) {
    for (auto it = types.begin(); it != types.end();) {
        it = it->second == type && type != PortType::Heartbeat ? types.erase(it) : std::next(it);
    }
    types[subject] = type;
}

const char* port_type_name(PortType type) {
    switch (type) {
        case PortType::Heartbeat: return "uavcan.node.Heartbeat.1.0";
        case PortType::LengthScalar: return "uavcan.si.sample.length.Scalar.1.0";
        case PortType::GimbalCommand: return "dronecourse.gimbal.AngularCommand.1.0";
        case PortType::GimbalStatus: return "dronecourse.gimbal.Status.1.0";
    }
    return "?";
}

std::string port_name(const SubjectMap& map, const DecodedTransfer& t) {
    if (t.id.kind != cyphal::FrameKind::Message) {
        return "service " + std::to_string(t.id.port_id) + (t.id.kind == cyphal::FrameKind::Request ? " request" : " response");
    }
    const auto it = map.types.find(t.id.port_id);
    if (it == map.types.end()) return "subject " + std::to_string(t.id.port_id);
    return port_type_name(it->second);
}

std::string format_transfer(const SubjectMap& map, const DecodedTransfer& t) {
    char buf[256];
    std::string line;
    std::snprintf(buf, sizeof buf, "%llu.%06llu  ", static_cast<unsigned long long>(t.timestamp_us / 1000000u),
                  static_cast<unsigned long long>(t.timestamp_us % 1000000u));
    line += buf;
    if (t.id.kind == cyphal::FrameKind::Message) {
        if (t.id.anonymous) {
            std::snprintf(buf, sizeof buf, "node anon  ");
        } else {
            std::snprintf(buf, sizeof buf, "node %3u  ", t.id.source_node_id);
        }
    } else {
        std::snprintf(buf, sizeof buf, "node %3u -> %u  ", t.id.source_node_id, t.id.destination_node_id);
    }
    line += buf;
    line += port_name(map, t);
    std::snprintf(buf, sizeof buf, " (%u) tid=%u ", t.id.port_id, t.transfer_id);
    line += buf;
    const auto it = t.id.kind == cyphal::FrameKind::Message ? map.types.find(t.id.port_id) : map.types.end();
    const uint8_t* p = t.payload.data();
    const size_t n = t.payload.size();
    if (it == map.types.end()) {
        line += "raw:";
        for (size_t i = 0; i < n; ++i) {
            std::snprintf(buf, sizeof buf, " %02X", p[i]);
            line += buf;
        }
        if (n == 0) line += " (empty)";
        return line;
    }
    switch (it->second) {
        case PortType::Heartbeat: {
            const cyphal::Heartbeat hb = cyphal::deserialize_heartbeat(p, n);
            std::snprintf(buf, sizeof buf, "uptime=%u s health=%s mode=%s vssc=%u", hb.uptime_s,
                          cyphal::health_name(hb.health), cyphal::mode_name(hb.mode), hb.vendor_specific_status_code);
            break;
        }
        case PortType::LengthScalar: {
            const cyphal::LengthScalar m = cyphal::deserialize_length_scalar(p, n);
            std::snprintf(buf, sizeof buf, "timestamp=%llu us meter=%.3f m", static_cast<unsigned long long>(m.timestamp_us),
                          static_cast<double>(m.meter));
            break;
        }
        case PortType::GimbalCommand:
        case PortType::GimbalStatus: {
            const gimbal::Angles a = gimbal::deserialize_angles(p, n);
            std::snprintf(buf, sizeof buf, "pitch=%.4f rad yaw=%.4f rad", static_cast<double>(a.pitch_rad),
                          static_cast<double>(a.yaw_rad));
            break;
        }
    }
    line += buf;
    return line;
}

}  // namespace cantool
