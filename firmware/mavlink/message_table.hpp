#pragma once
#include <cstddef>
#include <cstdint>

namespace mavlink {

// Message IDs this firmware sends or understands (common.xml, minimal.xml).
enum MessageId : uint32_t {
    kHeartbeat = 0,
    kSysStatus = 1,
    kParamRequestRead = 20,
    kParamRequestList = 21,
    kParamValue = 22,
    kParamSet = 23,
    kAttitude = 30,
    kLocalPositionNed = 32,
    kGlobalPositionInt = 33,
    kMissionRequestList = 43,
    kMissionCount = 44,
    kMissionClearAll = 45,
    kMissionAck = 47,
    kMissionRequestInt = 51,
    kMissionItemInt = 73,
    kCommandLong = 76,
    kCommandAck = 77,
    kDistanceSensor = 132,
    kLandingTarget = 149,
    kStatustext = 253,
    kGimbalDeviceAttitudeStatus = 285,
};

// What the framing needs of a message: its CRC_EXTRA (the checksum of its name and base fields,
// as the XML definitions give it), the length of its base fields (a MAVLink 1 frame carries
// exactly these) and the length with its extension fields (the most a MAVLink 2 frame carries).
struct MessageInfo {
    uint32_t id;
    uint8_t crc_extra;
    uint8_t base_len;
    uint8_t max_len;
};

// Null for a message not in the table: its checksum cannot be checked, so it is dropped.
const MessageInfo* find_message(uint32_t id);

// The longest payload of any message in the table: the receive buffer's size.
constexpr size_t kMaxPayload = 60;

}  // namespace mavlink
