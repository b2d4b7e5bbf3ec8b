#pragma once
#include <cstdint>
#include <map>
#include <string>

#include "sim_host/can_tool/transfer_decoder.hpp"

namespace cantool {

enum class PortType { Heartbeat,
                      LengthScalar,
                      GimbalCommand,
                      GimbalStatus };

// Which subject carries which type. The heartbeat's 7509 is fixed; the others default to the
// firmware parameters' defaults (CAN_SONAR_SUBJ, CAN_GMB_CMD_SUBJ, CAN_GMB_ST_SUBJ).
struct SubjectMap {
    std::map<uint16_t, PortType> types = {{7509, PortType::Heartbeat},
                                          {1100, PortType::LengthScalar},
                                          {1200, PortType::GimbalCommand},
                                          {1201, PortType::GimbalStatus}};
    void set(uint16_t subject, PortType type);
};

const char* port_type_name(PortType type);
// "uavcan.node.Heartbeat.1.0" for known subjects, "subject 4000" otherwise.
std::string port_name(const SubjectMap& map, const DecodedTransfer& t);
// One line: time, node(s), port name, fields with units (raw hex for unknown ports).
std::string format_transfer(const SubjectMap& map, const DecodedTransfer& t);

}  // namespace cantool
