#pragma once
#include <cstdint>

namespace mavlink_link {

// MAV_FRAME_LOCAL_NED: positions in metres from home, north, east, down.
constexpr uint8_t kFrameLocalNed = 1;
// The mean Earth radius of MAVLink's global frames: the local NED plane around home is the
// tangent plane of a sphere of this radius (metres).
constexpr double kEarthRadiusM = 6371000.0;

}  // namespace mavlink_link
