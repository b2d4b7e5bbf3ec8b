// The mission protocol over the trajectory's waypoint parameters: uploads, refusals that leave
// the old waypoints, lost items asked again, downloads.
#include <gtest/gtest.h>

#include "firmware/modules/mavlink/mission_protocol.hpp"

using namespace mavlink_link;
using Kind = MissionProtocol::Reply::Kind;

namespace {

// The trajectory's table as firmware/modules/position_control/trajectory_module.cpp has it.
const core::ParamDef kTrajectory[] = {
    {"TRJ_WP_COUNT", core::ParamType::Float, 3.f, 0.f, 4.f, "", ""},
    {"TRJ_WP1_X", core::ParamType::Float, 35.f, -1e4f, 1e4f, "m", ""},
    {"TRJ_WP1_Y", core::ParamType::Float, 60.f, -1e4f, 1e4f, "m", ""},
    {"TRJ_WP1_Z", core::ParamType::Float, -8.f, -500.f, 0.f, "m", ""},
    {"TRJ_WP2_X", core::ParamType::Float, 0.f, -1e4f, 1e4f, "m", ""},
    {"TRJ_WP2_Y", core::ParamType::Float, 80.f, -1e4f, 1e4f, "m", ""},
    {"TRJ_WP2_Z", core::ParamType::Float, -15.f, -500.f, 0.f, "m", ""},
    {"TRJ_WP3_X", core::ParamType::Float, -35.f, -1e4f, 1e4f, "m", ""},
    {"TRJ_WP3_Y", core::ParamType::Float, 55.f, -1e4f, 1e4f, "m", ""},
    {"TRJ_WP3_Z", core::ParamType::Float, -13.f, -500.f, 0.f, "m", ""},
    {"TRJ_WP4_X", core::ParamType::Float, 0.f, -1e4f, 1e4f, "m", ""},
    {"TRJ_WP4_Y", core::ParamType::Float, 0.f, -1e4f, 1e4f, "m", ""},
    {"TRJ_WP4_Z", core::ParamType::Float, -10.f, -500.f, 0.f, "m", ""},
};

struct Vehicle {
    core::ParamRegistry registry;
    MissionProtocol protocol{registry};
    Vehicle() {
        registry.add(kTrajectory, sizeof(kTrajectory) / sizeof(kTrajectory[0]));
        EXPECT_TRUE(protocol.bind());
    }
    float get(const char* name) const { return registry.get_float(registry.find(name)); }
};

mavlink::MissionCount count_of(uint16_t n) {
    mavlink::MissionCount c;
    c.count = n;
    return c;
}

mavlink::MissionItemInt local(uint16_t seq, float n, float e, float d) {
    mavlink::MissionItemInt it;
    it.seq = seq;
    it.command = 16;
    it.frame = 1;
    it.x = static_cast<int32_t>(n * 1e4f);
    it.y = static_cast<int32_t>(e * 1e4f);
    it.z = d;
    return it;
}

}  // namespace

TEST(MavlinkMission, TwoWaypointUpload) {
    Vehicle v;
    MissionProtocol::Reply r = v.protocol.on_count(count_of(2), 0);
    ASSERT_EQ(r.kind, Kind::Request);
    EXPECT_EQ(r.request.seq, 0);
    r = v.protocol.on_item(local(0, 10.f, 0.f, -5.f), 10);
    ASSERT_EQ(r.kind, Kind::Request);
    EXPECT_EQ(r.request.seq, 1);
    EXPECT_EQ(v.get("TRJ_WP_COUNT"), 3.f);  // nothing changes before the last item
    r = v.protocol.on_item(local(1, 10.f, -5.25f, -6.5f), 20);
    ASSERT_EQ(r.kind, Kind::Ack);
    EXPECT_EQ(r.ack.type, mission_result::kAccepted);
    EXPECT_EQ(v.get("TRJ_WP_COUNT"), 2.f);
    EXPECT_EQ(v.get("TRJ_WP1_X"), 10.f);
    EXPECT_EQ(v.get("TRJ_WP2_Y"), -5.25f);
    EXPECT_EQ(v.get("TRJ_WP2_Z"), -6.5f);
    EXPECT_EQ(v.protocol.uploads_accepted(), 1u);
}

TEST(MavlinkMission, LimitsRefusedOldWaypointsKept) {
    Vehicle v;
    MissionProtocol::Reply r = v.protocol.on_count(count_of(5), 0);
    ASSERT_EQ(r.kind, Kind::Ack);
    EXPECT_EQ(r.ack.type, mission_result::kNoSpace);
    v.protocol.on_count(count_of(2), 0);
    v.protocol.on_item(local(0, 1.f, 2.f, -3.f), 0);
    r = v.protocol.on_item(local(1, 1.f, 2.f, 3.f), 0);  // underground
    EXPECT_EQ(r.ack.type, mission_result::kInvalidZ);
    v.protocol.on_count(count_of(1), 0);
    mavlink::MissionItemInt body = local(0, 1.f, 2.f, -3.f);
    body.frame = 8;  // MAV_FRAME_BODY_NED
    EXPECT_EQ(v.protocol.on_item(body, 0).ack.type, mission_result::kUnsupportedFrame);
    v.protocol.on_count(count_of(1), 0);
    mavlink::MissionItemInt land = local(0, 1.f, 2.f, -3.f);
    land.command = 21;  // MAV_CMD_NAV_LAND
    EXPECT_EQ(v.protocol.on_item(land, 0).ack.type, mission_result::kUnsupported);
    mavlink::MissionCount fence = count_of(1);
    fence.mission_type = 1;
    EXPECT_EQ(v.protocol.on_count(fence, 0).ack.type, mission_result::kUnsupported);
    EXPECT_EQ(v.get("TRJ_WP_COUNT"), 3.f);
    EXPECT_EQ(v.get("TRJ_WP1_X"), 35.f);
    EXPECT_EQ(v.protocol.uploads_refused(), 5u);
}

TEST(MavlinkMission, LostItemAskedAgainThenGivenUp) {
    Vehicle v;
    v.protocol.on_count(count_of(2), 0);
    MissionProtocol::Reply r = v.protocol.on_item(local(1, 0, 0, -1), 5);  // out of order
    ASSERT_EQ(r.kind, Kind::Request);
    EXPECT_EQ(r.request.seq, 0);
    EXPECT_EQ(v.protocol.poll(500000).kind, Kind::None);
    for (int k = 1; k <= MissionProtocol::kRetries; ++k) {
        r = v.protocol.poll(k * 1100000ull);
        ASSERT_EQ(r.kind, Kind::Request) << k;
        EXPECT_EQ(r.request.seq, 0);
    }
    r = v.protocol.poll(10000000);
    ASSERT_EQ(r.kind, Kind::Ack);
    EXPECT_EQ(r.ack.type, mission_result::kCancelled);
    EXPECT_FALSE(v.protocol.uploading());
}

TEST(MavlinkMission, GlobalRelativeAltitudeAboutHome) {
    Vehicle v;
    v.protocol.set_home(Home{46.0, 6.0, 400.f});
    v.protocol.on_count(count_of(1), 0);
    mavlink::MissionItemInt it;
    it.command = 16;
    it.frame = 6;  // MAV_FRAME_GLOBAL_RELATIVE_ALT_INT
    it.x = 460010000;
    it.y = 60000000;
    it.z = 12.f;  // up
    EXPECT_EQ(v.protocol.on_item(it, 0).ack.type, mission_result::kAccepted);
    EXPECT_NEAR(v.get("TRJ_WP1_X"), 111.195f, 0.01f);
    EXPECT_NEAR(v.get("TRJ_WP1_Y"), 0.f, 1e-3f);
    EXPECT_EQ(v.get("TRJ_WP1_Z"), -12.f);
}

TEST(MavlinkMission, DownloadGivesTheStoredWaypoints) {
    Vehicle v;
    MissionProtocol::Reply r = v.protocol.on_request_list(mavlink::MissionTarget{});
    ASSERT_EQ(r.kind, Kind::Count);
    EXPECT_EQ(r.count.count, 3);
    mavlink::MissionRequestInt rq;
    rq.seq = 1;
    r = v.protocol.on_request(rq);
    ASSERT_EQ(r.kind, Kind::Item);
    EXPECT_EQ(r.item.seq, 1);
    EXPECT_EQ(r.item.frame, 1);
    EXPECT_EQ(r.item.command, 16);
    EXPECT_EQ(r.item.x, 0);
    EXPECT_EQ(r.item.y, 800000);
    EXPECT_EQ(r.item.z, -15.f);
    rq.seq = 3;
    EXPECT_EQ(v.protocol.on_request(rq).ack.type, mission_result::kInvalidSequence);
    EXPECT_EQ(v.protocol.on_clear(mavlink::MissionTarget{}).ack.type, mission_result::kAccepted);
    EXPECT_EQ(v.protocol.on_request_list(mavlink::MissionTarget{}).count.count, 0);
}

TEST(MavlinkMission, NoTrajectoryNoUploads) {
    core::ParamRegistry empty;
    MissionProtocol p(empty);
    EXPECT_FALSE(p.bind());
    EXPECT_EQ(p.on_count(count_of(1), 0).ack.type, mission_result::kError);
    EXPECT_EQ(p.on_request_list(mavlink::MissionTarget{}).count.count, 0);
}
