#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/core/params.hpp"
#include "firmware/mavlink/messages.hpp"
#include "firmware/modules/mavlink/telemetry.hpp"

namespace mavlink_link {

// MAV_MISSION_RESULT values (common.xml).
namespace mission_result {
constexpr uint8_t kAccepted = 0, kError = 1, kUnsupportedFrame = 2, kUnsupported = 3, kNoSpace = 4,
                  kInvalidX = 10, kInvalidY = 11, kInvalidZ = 12, kInvalidSequence = 13,
                  kCancelled = 15;
}

// The MAVLink mission protocol mapped onto the trajectory's waypoints (TRJ_WP_COUNT,
// TRJ_WPn_X/Y/Z: at most 4, local NED metres). An upload is MISSION_COUNT, then this side asks
// for each item (MISSION_REQUEST_INT) and answers the last with MISSION_ACK; the waypoints change
// only once every item was received and valid, so a refused or abandoned upload leaves the old
// ones. Items are MAV_CMD_NAV_WAYPOINT in MAV_FRAME_LOCAL_NED (x, y in metres x 1e4, z down) or
// a relative-altitude global frame (converted about the home position). A download is
// MISSION_REQUEST_LIST, MISSION_COUNT, then MISSION_ITEM_INT for each MISSION_REQUEST_INT.
class MissionProtocol {
public:
    static constexpr size_t kMaxItems = 4;
    static constexpr uint64_t kRetryUs = 1000000;  // an item not come: asked again, 3 times
    static constexpr int kRetries = 3;

    // What to send back: at most one message per event.
    struct Reply {
        enum class Kind : uint8_t { None,
                                    Count,
                                    Request,
                                    Item,
                                    Ack } kind = Kind::None;
        mavlink::MissionCount count;
        mavlink::MissionRequestInt request;
        mavlink::MissionItemInt item;
        mavlink::MissionAck ack;
    };

    explicit MissionProtocol(core::ParamRegistry& registry) : registry_(registry) {}
    // Finds the trajectory's parameters; false when the vehicle has none (every upload refused).
    bool bind();
    void set_home(const Home& home) { home_ = home; }

    Reply on_count(const mavlink::MissionCount& m, uint64_t now_us);
    Reply on_item(const mavlink::MissionItemInt& m, uint64_t now_us);
    Reply on_request_list(const mavlink::MissionTarget& m) const;
    Reply on_request(const mavlink::MissionRequestInt& m) const;
    Reply on_clear(const mavlink::MissionTarget& m);
    // An upload waiting for an item: the request again, or the upload given up.
    Reply poll(uint64_t now_us);

    bool uploading() const { return expected_ < count_; }
    uint32_t uploads_accepted() const { return accepted_; }
    uint32_t uploads_refused() const { return refused_; }

private:
    Reply request(uint16_t seq, uint64_t now_us);
    static Reply ack(uint8_t result);
    Reply refuse(uint8_t result);
    uint8_t convert(const mavlink::MissionItemInt& m, float ned[3]) const;
    void apply();
    size_t stored_count() const;

    core::ParamRegistry& registry_;
    core::ParamHandle count_param_;
    core::ParamHandle wp_[kMaxItems][3];
    bool bound_ = false;
    Home home_;
    float staged_[kMaxItems][3] = {};
    uint16_t count_ = 0;     // items of the upload in progress
    uint16_t expected_ = 0;  // the next one asked for (== count_: no upload in progress)
    uint64_t asked_us_ = 0;
    int retries_ = 0;
    uint32_t accepted_ = 0;
    uint32_t refused_ = 0;
};

}  // namespace mavlink_link
