#include "firmware/modules/mavlink/mission_protocol.hpp"

#include <cmath>

#include "firmware/core/format.hpp"
#include "firmware/modules/mavlink/frames.hpp"

namespace mavlink_link {
namespace {

constexpr uint16_t kNavWaypoint = 16;  // MAV_CMD_NAV_WAYPOINT
constexpr uint8_t kFrameGlobalRelativeAlt = 3;
constexpr uint8_t kFrameGlobalRelativeAltInt = 6;
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

bool within(const core::ParamDef& d, float v) { return std::isfinite(v) && v >= d.min_value && v <= d.max_value; }

}  // namespace

bool MissionProtocol::bind() {
    count_param_ = registry_.find("TRJ_WP_COUNT");
    bound_ = count_param_.valid();
    const char axes[3] = {'X', 'Y', 'Z'};
    for (size_t i = 0; i < kMaxItems; ++i) {
        for (size_t a = 0; a < 3; ++a) {
            char name[core::ParamRegistry::kMaxNameLength + 1];
            core::format(name, sizeof(name), "TRJ_WP%u_%c", static_cast<unsigned>(i + 1), axes[a]);
            wp_[i][a] = registry_.find(name);
            bound_ = bound_ && wp_[i][a].valid();
        }
    }
    return bound_;
}

size_t MissionProtocol::stored_count() const {
    if (!bound_) return 0;
    const float n = registry_.get_float(count_param_);
    return n > 0.f ? static_cast<size_t>(n) : 0;
}

MissionProtocol::Reply MissionProtocol::ack(uint8_t result) {
    Reply r;
    r.kind = Reply::Kind::Ack;
    r.ack.type = result;
    return r;
}

MissionProtocol::Reply MissionProtocol::refuse(uint8_t result) {
    count_ = expected_ = 0;
    ++refused_;
    return ack(result);
}

MissionProtocol::Reply MissionProtocol::request(uint16_t seq, uint64_t now_us) {
    Reply r;
    r.kind = Reply::Kind::Request;
    r.request.seq = seq;
    asked_us_ = now_us;
    return r;
}

MissionProtocol::Reply MissionProtocol::on_count(const mavlink::MissionCount& m, uint64_t now_us) {
    if (m.mission_type != 0) return refuse(mission_result::kUnsupported);  // no fence, no rally points
    if (!bound_) return refuse(mission_result::kError);
    if (m.count > kMaxItems) return refuse(mission_result::kNoSpace);
    // A new count restarts any upload in progress, as the protocol says.
    count_ = m.count;
    expected_ = 0;
    retries_ = 0;
    if (m.count == 0) {
        apply();
        ++accepted_;
        return ack(mission_result::kAccepted);
    }
    return request(0, now_us);
}

uint8_t MissionProtocol::convert(const mavlink::MissionItemInt& m, float ned[3]) const {
    if (m.command != kNavWaypoint) return mission_result::kUnsupported;
    if (m.frame == kFrameLocalNed) {
        ned[0] = static_cast<float>(m.x) * 1e-4f;
        ned[1] = static_cast<float>(m.y) * 1e-4f;
        ned[2] = m.z;
    } else if (m.frame == kFrameGlobalRelativeAltInt || m.frame == kFrameGlobalRelativeAlt) {
        const double lat = static_cast<double>(m.x) * 1e-7;
        const double lon = static_cast<double>(m.y) * 1e-7;
        ned[0] = static_cast<float>((lat - home_.lat_deg) * kDegToRad * kEarthRadiusM);
        ned[1] = static_cast<float>((lon - home_.lon_deg) * kDegToRad * kEarthRadiusM * std::cos(home_.lat_deg * kDegToRad));
        ned[2] = -m.z;  // altitude above home, up
    } else {
        return mission_result::kUnsupportedFrame;
    }
    if (!within(registry_.def(wp_[0][0]), ned[0])) return mission_result::kInvalidX;
    if (!within(registry_.def(wp_[0][1]), ned[1])) return mission_result::kInvalidY;
    if (!within(registry_.def(wp_[0][2]), ned[2])) return mission_result::kInvalidZ;
    return mission_result::kAccepted;
}

MissionProtocol::Reply MissionProtocol::on_item(const mavlink::MissionItemInt& m, uint64_t now_us) {
    if (!uploading() || m.mission_type != 0) return Reply{};
    // A repeated or early item (our request crossed it): ask again for the one we need.
    if (m.seq != expected_) return request(expected_, now_us);
    float ned[3];
    const uint8_t result = convert(m, ned);
    if (result != mission_result::kAccepted) return refuse(result);
    for (int a = 0; a < 3; ++a) staged_[expected_][a] = ned[a];
    ++expected_;
    retries_ = 0;
    if (expected_ < count_) return request(expected_, now_us);
    apply();
    ++accepted_;
    count_ = expected_ = 0;
    return ack(mission_result::kAccepted);
}

void MissionProtocol::apply() {
    for (size_t i = 0; i < count_; ++i) {
        for (int a = 0; a < 3; ++a) registry_.set(wp_[i][a], staged_[i][a]);
    }
    registry_.set(count_param_, static_cast<float>(count_));
}

MissionProtocol::Reply MissionProtocol::on_request_list(const mavlink::MissionTarget& m) const {
    Reply r;
    r.kind = Reply::Kind::Count;
    r.count.mission_type = m.mission_type;
    r.count.count = m.mission_type == 0 ? static_cast<uint16_t>(stored_count()) : 0;
    return r;
}

MissionProtocol::Reply MissionProtocol::on_request(const mavlink::MissionRequestInt& m) const {
    if (m.mission_type != 0 || m.seq >= stored_count()) {
        Reply r;
        r.kind = Reply::Kind::Ack;
        r.ack.type = mission_result::kInvalidSequence;
        return r;
    }
    Reply r;
    r.kind = Reply::Kind::Item;
    mavlink::MissionItemInt& it = r.item;
    it.seq = m.seq;
    it.command = kNavWaypoint;
    it.frame = kFrameLocalNed;
    it.current = m.seq == 0 ? 1 : 0;
    it.autocontinue = 1;
    it.x = static_cast<int32_t>(std::lround(registry_.get_float(wp_[m.seq][0]) * 1e4f));
    it.y = static_cast<int32_t>(std::lround(registry_.get_float(wp_[m.seq][1]) * 1e4f));
    it.z = registry_.get_float(wp_[m.seq][2]);
    return r;
}

MissionProtocol::Reply MissionProtocol::on_clear(const mavlink::MissionTarget& m) {
    if (m.mission_type != 0) return ack(mission_result::kUnsupported);
    if (!bound_) return ack(mission_result::kError);
    count_ = expected_ = 0;
    registry_.set(count_param_, 0.f);
    return ack(mission_result::kAccepted);
}

MissionProtocol::Reply MissionProtocol::poll(uint64_t now_us) {
    if (!uploading() || now_us < asked_us_ + kRetryUs) return Reply{};
    if (retries_ >= kRetries) return refuse(mission_result::kCancelled);
    ++retries_;
    return request(expected_, now_us);
}

}  // namespace mavlink_link
