#include "firmware/mavlink/message_table.hpp"

namespace mavlink {
namespace {

// From message_definitions/v1.0/common.xml (and minimal.xml for HEARTBEAT): CRC_EXTRA, base and
// full payload lengths. Sorted by ID for the search.
constexpr MessageInfo kTable[] = {
    {kHeartbeat, 50, 9, 9},
    {kSysStatus, 124, 31, 43},
    {kParamRequestRead, 214, 20, 20},
    {kParamRequestList, 159, 2, 2},
    {kParamValue, 220, 25, 25},
    {kParamSet, 168, 23, 23},
    {kAttitude, 39, 28, 28},
    {kLocalPositionNed, 185, 28, 28},
    {kGlobalPositionInt, 104, 28, 28},
    {kMissionRequestList, 132, 2, 3},
    {kMissionCount, 221, 4, 9},
    {kMissionClearAll, 232, 2, 3},
    {kMissionAck, 153, 3, 8},
    {kMissionRequestInt, 196, 4, 5},
    {kMissionItemInt, 38, 37, 38},
    {kCommandLong, 152, 33, 33},
    {kCommandAck, 143, 3, 10},
    {kDistanceSensor, 85, 14, 39},
    {kLandingTarget, 200, 30, 60},
    {kStatustext, 83, 51, 54},
    {kGimbalDeviceAttitudeStatus, 137, 40, 49},
};

constexpr bool sorted_and_fits() {
    for (size_t k = 0; k < sizeof(kTable) / sizeof(kTable[0]); ++k) {
        if (kTable[k].max_len > kMaxPayload || kTable[k].base_len > kTable[k].max_len) return false;
        if (k > 0 && kTable[k - 1].id >= kTable[k].id) return false;
    }
    return true;
}
static_assert(sorted_and_fits(), "message table sorted by ID, every payload within kMaxPayload");

}  // namespace

const MessageInfo* find_message(uint32_t id) {
    size_t lo = 0;
    size_t hi = sizeof(kTable) / sizeof(kTable[0]);
    while (lo < hi) {
        size_t mid = (lo + hi) / 2;
        if (kTable[mid].id == id) return &kTable[mid];
        if (kTable[mid].id < id) {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    return nullptr;
}

}  // namespace mavlink
