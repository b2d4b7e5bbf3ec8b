// The codec against frames node-mavlink computed (golden_frames.inc): every golden frame parses,
// every message the vehicle sends encodes to the same bytes, and what the ground station sends
// decodes to the values it was built from.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "firmware/mavlink/crc_x25.hpp"
#include "firmware/mavlink/encoder.hpp"
#include "firmware/mavlink/messages.hpp"
#include "firmware/mavlink/wire.hpp"
#include "tests/unit/mavlink/golden.hpp"

using namespace mavlink;
using namespace mavlink_test;

namespace {

template <typename Message>
std::vector<uint8_t> encode(const Message& m, uint32_t msgid, uint8_t sysid, uint8_t compid, uint8_t seq) {
    uint8_t payload[kMaxPayload];
    size_t len = pack(m, payload);
    Sender sender{sysid, compid, seq};
    uint8_t out[kMaxFrame];
    size_t n = encode_frame(sender, msgid, payload, len, out, sizeof(out));
    return std::vector<uint8_t>(out, out + n);
}

template <typename Message>
void expect_golden(const char* name, const Message& m, uint32_t msgid) {
    const Golden& g = golden(name);
    ASSERT_STREQ(g.name, name);
    EXPECT_EQ(encode(m, msgid, g.sysid, g.compid, g.seq), from_hex(g.hex)) << name;
}

}  // namespace

TEST(MavlinkCrc, Mcrf4xxCheckValue) {
    // The CRC catalogue's check value of CRC-16/MCRF4XX over "123456789".
    const char* text = "123456789";
    EXPECT_EQ(crc_accumulate(reinterpret_cast<const uint8_t*>(text), 9, kCrcInit), 0x6F91);
}

TEST(MavlinkGolden, EveryFrameParsesWithItsHeader) {
    for (const Golden& g : kGolden) {
        Parser parser;
        ASSERT_EQ(feed(parser, from_hex(g.hex)), 1) << g.name;
        const Frame& f = parser.frame();
        EXPECT_EQ(f.version, g.version) << g.name;
        EXPECT_EQ(f.sysid, g.sysid) << g.name;
        EXPECT_EQ(f.compid, g.compid) << g.name;
        EXPECT_EQ(f.seq, g.seq) << g.name;
        EXPECT_EQ(parser.counters().bad_crc + parser.counters().unknown_msg + parser.counters().noise_bytes, 0u);
    }
}

TEST(MavlinkGolden, VehicleMessagesEncodeToNodeMavlinkBytes) {
    Heartbeat hb;
    hb.type = 2;
    hb.base_mode = 209;
    hb.custom_mode = 4;
    hb.system_status = 4;
    expect_golden("heartbeat", hb, kHeartbeat);

    SysStatus st;
    st.sensors_present = st.sensors_enabled = 0x802f;
    st.sensors_health = 0x2f;
    st.load = 125;
    expect_golden("sys_status", st, kSysStatus);

    Attitude at;
    at.time_boot_ms = 123456;
    at.roll = 0.125f;
    at.pitch = -0.25f;
    at.yaw = 3.0f;
    at.rollspeed = 0.01f;
    at.pitchspeed = -0.02f;
    at.yawspeed = 0.5f;
    expect_golden("attitude", at, kAttitude);

    LocalPositionNed lp;
    lp.time_boot_ms = 5000;
    lp.x = 35.5f;
    lp.y = -60.25f;
    lp.z = -8.f;
    lp.vx = 1.5f;
    lp.vz = -0.5f;
    expect_golden("local_position_ned", lp, kLocalPositionNed);

    GlobalPositionInt gp;
    gp.time_boot_ms = 5000;
    gp.lat = 465190000;
    gp.lon = 65660000;
    gp.alt = 380500;
    gp.relative_alt = 8000;
    gp.vx = -150;
    gp.vy = 20;
    gp.hdg = 9000;
    expect_golden("global_position_int", gp, kGlobalPositionInt);

    DistanceSensor ds;
    ds.time_boot_ms = 777;
    ds.min_distance = 2;
    ds.max_distance = 500;
    ds.current_distance = 123;
    expect_golden("distance_sensor", ds, kDistanceSensor);

    GimbalDeviceAttitudeStatus gs;
    gs.time_boot_ms = 888;
    const float q[4] = {0.9f, 0.1f, -0.2f, 0.3f};
    std::memcpy(gs.q, q, sizeof(q));
    gs.angular_velocity_y = 0.1f;
    gs.angular_velocity_z = -0.1f;
    gs.flags = 12;
    expect_golden("gimbal_device_attitude_status", gs, kGimbalDeviceAttitudeStatus);

    LandingTarget lt;
    lt.time_usec = 123456789;
    lt.distance = 12.5f;
    lt.x = 10.f;
    lt.y = -20.5f;
    lt.z = -1.2f;
    lt.position_valid = 1;
    expect_golden("landing_target", lt, kLandingTarget);

    Statustext tx;
    std::strcpy(tx.text, "mission: takeoff done");
    expect_golden("statustext", tx, kStatustext);

    ParamValue pv;
    pv.value = 2.5f;
    pv.count = 321;
    pv.index = 17;
    std::strcpy(pv.id, "MPC_XY_VEL_MAX");
    expect_golden("param_value", pv, kParamValue);
    // A 16-character name fills param_id with no terminator, as the specification allows.
    pv.value = -1.f;
    pv.index = 300;
    pv.type = 6;
    std::strcpy(pv.id, "ABCDEFGHIJKLMNOP");
    expect_golden("param_value_full_id", pv, kParamValue);

    CommandAck ack;
    ack.command = 400;
    ack.target_system = 255;
    ack.target_component = 190;
    expect_golden("command_ack", ack, kCommandAck);
}

TEST(MavlinkGolden, GroundStationMessagesDecode) {
    Parser parser;
    ASSERT_EQ(feed(parser, golden_bytes("param_set")), 1);
    ParamSet ps;
    unpack(parser.frame(), ps);
    EXPECT_EQ(ps.value, 3.25f);
    EXPECT_EQ(ps.target_system, 1);
    EXPECT_STREQ(ps.id, "FS_RTL_ALT");
    EXPECT_EQ(ps.type, 9);

    ASSERT_EQ(feed(parser, golden_bytes("param_request_read")), 1);
    ParamRequestRead rr;
    unpack(parser.frame(), rr);
    EXPECT_EQ(rr.index, -1);
    EXPECT_STREQ(rr.id, "SYS_LOG_LEVEL");

    ASSERT_EQ(feed(parser, golden_bytes("command_long")), 1);
    CommandLong cl;
    unpack(parser.frame(), cl);
    EXPECT_EQ(cl.command, 400);
    EXPECT_EQ(cl.param[0], 1.f);
    EXPECT_EQ(cl.confirmation, 0);  // truncated on the wire, zero-extended here
    EXPECT_EQ(parser.frame().wire_len, 32);

    // MAVLink 1 fallback: the same message in a v1 frame.
    ASSERT_EQ(feed(parser, golden_bytes("command_long_v1")), 1);
    unpack(parser.frame(), cl);
    EXPECT_EQ(parser.frame().version, 1);
    EXPECT_EQ(cl.command, 22);
    EXPECT_EQ(cl.param[6], 10.f);
    ASSERT_EQ(feed(parser, golden_bytes("heartbeat_v1")), 1);
    Heartbeat hb;
    unpack(parser.frame(), hb);
    EXPECT_EQ(hb.type, 6);
    EXPECT_EQ(hb.autopilot, 8);
    EXPECT_EQ(parser.counters().v1_frames, 2u);
    EXPECT_EQ(parser.counters().frames, 5u);
}

TEST(MavlinkGolden, TruncatedExtensionsReadAsZero) {
    Parser parser;
    // A long frame first: its bytes must not show through the shorter one's cut fields.
    ASSERT_EQ(feed(parser, golden_bytes("landing_target")), 1);
    ASSERT_EQ(feed(parser, golden_bytes("sys_status")), 1);
    const Frame& f = parser.frame();
    EXPECT_EQ(f.wire_len, 31);  // the extensions were all zero, so cut
    for (size_t k = 31; k < 43; ++k) EXPECT_EQ(f.payload[k], 0) << k;
    EXPECT_EQ(get_i16(f.payload, 16), -1);

    ASSERT_EQ(feed(parser, golden_bytes("statustext")), 1);
    char text[51];
    get_chars(parser.frame().payload, 1, 50, text);
    EXPECT_STREQ(text, "mission: takeoff done");
}

TEST(MavlinkEncoder, SequenceAdvancesAndTruncationKeepsOneByte) {
    Sender sender{7, 9, 254};
    uint8_t payload[kMaxPayload] = {};
    uint8_t out[kMaxFrame];
    ASSERT_EQ(encode_frame(sender, kParamRequestList, payload, 2, out, sizeof(out)), kHeaderLenV2 + 1 + 2);
    EXPECT_EQ(out[1], 1);  // an all-zero payload keeps its first byte
    EXPECT_EQ(out[4], 254);
    EXPECT_EQ(out[5], 7);
    EXPECT_EQ(out[6], 9);
    Parser parser;
    for (size_t k = 0; k < kHeaderLenV2 + 3; ++k) parser.push(out[k]);
    EXPECT_EQ(parser.counters().frames, 1u);
    ASSERT_GT(encode_frame(sender, kParamRequestList, payload, 2, out, sizeof(out)), 0u);
    EXPECT_EQ(out[4], 255);
    ASSERT_GT(encode_frame(sender, kParamRequestList, payload, 2, out, sizeof(out)), 0u);
    EXPECT_EQ(out[4], 0);  // wraps
}

TEST(MavlinkEncoder, RefusesWhatItCannotFrame) {
    Sender sender;
    uint8_t payload[kMaxPayload] = {1};
    uint8_t out[kMaxFrame];
    EXPECT_EQ(encode_frame(sender, 9999, payload, 4, out, sizeof(out)), 0u);         // unknown message
    EXPECT_EQ(encode_frame(sender, kHeartbeat, payload, 10, out, sizeof(out)), 0u);  // longer than it
    EXPECT_EQ(encode_frame(sender, kHeartbeat, payload, 9, out, 12), 0u);            // no room
    EXPECT_EQ(sender.seq, 0);
}

TEST(MavlinkRoundTrip, CommandLongAndAck) {
    CommandLong cl;
    for (int k = 0; k < 7; ++k) cl.param[k] = static_cast<float>(k) - 2.5f;
    cl.command = 300;
    cl.target_system = 1;
    cl.target_component = 1;
    cl.confirmation = 3;
    uint8_t payload[kMaxPayload];
    uint8_t out[kMaxFrame];
    Sender sender;
    size_t n = encode_frame(sender, kCommandLong, payload, pack(cl, payload), out, sizeof(out));
    Parser parser;
    ASSERT_EQ(feed(parser, std::vector<uint8_t>(out, out + n)), 1);
    CommandLong back;
    unpack(parser.frame(), back);
    for (int k = 0; k < 7; ++k) EXPECT_EQ(back.param[k], cl.param[k]);
    EXPECT_EQ(back.command, 300);
    EXPECT_EQ(back.confirmation, 3);

    CommandAck ack;
    ack.command = 176;
    ack.result = 4;
    ack.result_param2 = -7;
    n = encode_frame(sender, kCommandAck, payload, pack(ack, payload), out, sizeof(out));
    ASSERT_EQ(feed(parser, std::vector<uint8_t>(out, out + n)), 1);
    CommandAck ack_back;
    unpack(parser.frame(), ack_back);
    EXPECT_EQ(ack_back.command, 176);
    EXPECT_EQ(ack_back.result, 4);
    EXPECT_EQ(ack_back.result_param2, -7);
}

TEST(MavlinkGolden, MissionProtocolMessages) {
    mavlink::MissionRequestInt rq;
    rq.seq = 1;
    rq.target_system = 255;
    rq.target_component = 190;
    expect_golden("mission_request_int", rq, kMissionRequestInt);
    mavlink::MissionAck ack;
    ack.target_system = 255;
    ack.target_component = 190;
    ack.type = 4;
    expect_golden("mission_ack", ack, kMissionAck);
    mavlink::MissionCount count;
    count.count = 3;
    count.target_system = 255;
    count.target_component = 190;
    expect_golden("mission_count_download", count, kMissionCount);

    Parser parser;
    ASSERT_EQ(feed(parser, golden_bytes("mission_count")), 1);
    unpack(parser.frame(), count);
    EXPECT_EQ(count.count, 2);
    EXPECT_EQ(count.target_system, 1);
    ASSERT_EQ(feed(parser, golden_bytes("mission_item_int")), 1);
    mavlink::MissionItemInt item;
    unpack(parser.frame(), item);
    EXPECT_EQ(item.seq, 1);
    EXPECT_EQ(item.command, 16);
    EXPECT_EQ(item.frame, 1);
    EXPECT_EQ(item.x, 100000);
    EXPECT_EQ(item.y, -52500);
    EXPECT_EQ(item.z, -6.5f);
    EXPECT_EQ(item.param[1], 2.f);
    EXPECT_TRUE(std::isnan(item.param[3]));
    EXPECT_EQ(item.autocontinue, 1);
    EXPECT_EQ(item.mission_type, 0);  // truncated on the wire
}
