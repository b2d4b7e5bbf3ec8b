// The link module on a fake stream: streams at their parameter rates, a ground station's
// command (bytes node-mavlink computed) published and acknowledged, log lines as STATUSTEXT,
// nothing at all without a stream.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "firmware/core/log.hpp"
#include "firmware/core/printer.hpp"
#include "firmware/mavlink/messages.hpp"
#include "firmware/mavlink/wire.hpp"
#include "firmware/modules/mavlink/commands.hpp"
#include "firmware/modules/mavlink/mavlink_module.hpp"
#include "tests/unit/mavlink/golden.hpp"
#include "tests/unit/module_support/module_fixture.hpp"

using namespace mavlink_link;

namespace {

struct FakeStream : hal::Serial {
    std::vector<uint8_t> input;
    size_t read_pos = 0;
    std::vector<uint8_t> output;
    // Bytes the "line" takes before the next refill (a UART's free ring); whole writes or none,
    // as a board's MAVLink UART takes them.
    size_t room = static_cast<size_t>(-1);
    size_t read(uint8_t* dst, size_t max_len) override {
        const size_t n = std::min(max_len, input.size() - read_pos);
        if (n == 0) return 0;  // memcpy from an empty vector's null data() is undefined
        std::memcpy(dst, input.data() + read_pos, n);
        read_pos += n;
        return n;
    }
    size_t write(const uint8_t* src, size_t len) override {
        if (len > room) return 0;
        room -= len;
        output.insert(output.end(), src, src + len);
        return len;
    }
};

struct Harness {
    test_support::ModuleFixture f;
    FakeStream stream;
    MavlinkModule module{f.context()};
    Harness() { EXPECT_TRUE(module.init()); }
    // Runs the task for seconds at its rate.
    void run(double seconds) {
        const int ticks = static_cast<int>(seconds * MavlinkModule::kRateHz);
        for (int k = 0; k < ticks; ++k) {
            module.update();
            f.clock.now += 1000000 / MavlinkModule::kRateHz;
        }
    }
    // What was written, parsed back into frames.
    std::vector<mavlink::Frame> sent() const {
        mavlink::Parser parser;
        std::vector<mavlink::Frame> frames;
        for (uint8_t b : stream.output) {
            if (parser.push(b)) frames.push_back(parser.frame());
        }
        EXPECT_EQ(parser.counters().bad_crc, 0u);
        return frames;
    }
    size_t count(uint32_t msgid) const {
        const std::vector<mavlink::Frame> frames = sent();
        return static_cast<size_t>(
            std::count_if(frames.begin(), frames.end(), [msgid](const mavlink::Frame& fr) { return fr.msgid == msgid; }));
    }
};

}  // namespace

TEST(MavlinkModule, WithoutAStreamNothingHappens) {
    Harness h;
    h.run(2.0);
    EXPECT_TRUE(h.stream.output.empty());
    EXPECT_FALSE(core::Log::has_tap(&h.module));
}

TEST(MavlinkModule, StreamsAtTheirParameterRates) {
    Harness h;
    h.f.topics.vehicle_attitude.publish(msg::VehicleAttitude{});
    msg::VehicleLocalPosition p;
    p.valid = true;
    h.f.topics.vehicle_local_position.publish(p);
    h.f.topics.distance_sensor.publish(msg::DistanceSensor{});
    h.module.attach(&h.stream, false);
    h.run(10.0);
    EXPECT_EQ(h.count(mavlink::kHeartbeat), 10u);
    EXPECT_EQ(h.count(mavlink::kSysStatus), 10u);
    EXPECT_EQ(h.count(mavlink::kAttitude), 100u);
    EXPECT_EQ(h.count(mavlink::kLocalPositionNed), 100u);
    EXPECT_EQ(h.count(mavlink::kGlobalPositionInt), 100u);
    EXPECT_EQ(h.count(mavlink::kDistanceSensor), 50u);
    EXPECT_EQ(h.count(mavlink::kGimbalDeviceAttitudeStatus), 0u);  // never published: not sent
    EXPECT_EQ(h.count(mavlink::kLandingTarget), 0u);               // no track
    h.f.params.set("MAV_POS_RATE", 2.f);
    h.stream.output.clear();
    h.run(10.0);
    EXPECT_EQ(h.count(mavlink::kAttitude), 20u);
}

TEST(MavlinkModule, GroundStationArmCommandPublishedAndAcked) {
    Harness h;
    h.module.attach(&h.stream, true);
    h.stream.input = mavlink_test::golden_bytes("command_long");  // node-mavlink: arm, to 1/1
    core::Subscription<msg::VehicleCommand> commands(h.f.topics.vehicle_command);
    h.run(0.02);
    msg::VehicleCommand vc;
    ASSERT_TRUE(commands.update(vc));
    EXPECT_EQ(vc.command, msg::VehicleCommand::Command::Arm);
    bool acked = false;
    for (const mavlink::Frame& fr : h.sent()) {
        if (fr.msgid != mavlink::kCommandAck) continue;
        mavlink::CommandAck ack;
        mavlink::unpack(fr, ack);
        EXPECT_EQ(ack.command, 400);
        EXPECT_EQ(ack.result, kResultAccepted);
        EXPECT_EQ(ack.target_system, 255);
        EXPECT_EQ(ack.target_component, 190);
        acked = true;
    }
    EXPECT_TRUE(acked);
    EXPECT_EQ(h.module.commands_received(), 1u);
}

TEST(MavlinkModule, CommandForAnotherSystemIgnored) {
    Harness h;
    h.f.params.set("MAV_SYS_ID", 7.f);
    h.module.attach(&h.stream, true);
    h.stream.input = mavlink_test::golden_bytes("command_long");  // to system 1
    h.run(0.02);
    EXPECT_EQ(h.module.commands_received(), 0u);
    EXPECT_EQ(h.count(mavlink::kCommandAck), 0u);
}

TEST(MavlinkModule, ParamSetRefusedAnswersUnchangedValueAndReason) {
    Harness h;
    h.module.attach(&h.stream, true);
    mavlink::ParamSet s;
    s.target_system = 1;
    s.target_component = 1;
    std::strcpy(s.id, "MAV_POS_RATE");
    s.value = 500.f;
    uint8_t payload[mavlink::kMaxPayload];
    uint8_t frame[mavlink::kMaxFrame];
    mavlink::Sender gcs{255, 190, 0};
    const size_t n = mavlink::encode_frame(gcs, mavlink::kParamSet, payload, mavlink::pack(s, payload), frame, sizeof frame);
    h.stream.input.assign(frame, frame + n);
    h.run(0.02);
    bool value_seen = false, reason_seen = false;
    for (const mavlink::Frame& fr : h.sent()) {
        if (fr.msgid == mavlink::kParamValue) {
            EXPECT_EQ(mavlink::get_f32(fr.payload, 0), 10.f);
            value_seen = true;
        }
        if (fr.msgid == mavlink::kStatustext) {
            char text[51];
            mavlink::get_chars(fr.payload, 1, 50, text);
            EXPECT_STREQ(text, "MAV_POS_RATE=500 refused: range [0, 50]");
            reason_seen = true;
        }
    }
    EXPECT_TRUE(value_seen);
    EXPECT_TRUE(reason_seen);
}

// A parameter list on a UART slower than the list (57600 baud: 115 bytes a 50 Hz run, three
// PARAM_VALUEs of 37 bytes): the values the line had no room for come in later runs, so every
// index arrives exactly once, in order, without the ground station asking again.
TEST(MavlinkModule, ParamListOverASlowUartLosesNoValue) {
    Harness h;
    h.f.params.set("MAV_HB_RATE", 0.f);  // only the list on the line
    h.f.params.set("MAV_POS_RATE", 0.f);
    h.f.params.set("MAV_SENS_RATE", 0.f);
    h.module.attach(&h.stream, false);
    const uint8_t payload[2] = {1, 1};  // PARAM_REQUEST_LIST: target system, target component
    uint8_t frame[mavlink::kMaxFrame];
    mavlink::Sender gcs{255, 190, 0};
    const size_t n = mavlink::encode_frame(gcs, mavlink::kParamRequestList, payload, sizeof payload, frame, sizeof frame);
    h.stream.input.assign(frame, frame + n);
    const size_t table = h.f.params.size();
    ASSERT_GT(table, 20u);  // the module's own parameters: many runs of three
    int runs = 0;
    for (; runs < 1000 && h.count(mavlink::kParamValue) < table; ++runs) {
        h.stream.room = 115;
        h.run(1.0 / MavlinkModule::kRateHz);
    }
    std::vector<int> indexes;
    for (const mavlink::Frame& fr : h.sent()) {
        if (fr.msgid == mavlink::kParamValue) indexes.push_back(mavlink::get_u16(fr.payload, 6));
    }
    ASSERT_EQ(indexes.size(), table);
    for (size_t k = 0; k < table; ++k) EXPECT_EQ(indexes[k], static_cast<int>(k));
    // Three values a run, so the list took a third of the table's size in runs, not one eighth.
    EXPECT_EQ(runs, static_cast<int>((table + 2) / 3));
}

TEST(MavlinkModule, BadFramesCountedNotActedOn) {
    Harness h;
    h.module.attach(&h.stream, true);
    std::vector<uint8_t> bad = mavlink_test::golden_bytes("command_long");
    bad[12] ^= 1;
    h.stream.input = bad;
    h.run(0.02);
    EXPECT_EQ(h.module.link().rx_counters().bad_crc, 1u);
    EXPECT_EQ(h.module.commands_received(), 0u);
}

TEST(MavlinkModule, LogLinesBecomeStatustextWhileAttached) {
    const core::LogTap* tap = nullptr;
    {
        Harness h;
        tap = &h.module;
        h.module.attach(&h.stream, false);
        EXPECT_TRUE(core::Log::has_tap(&h.module));
        DC_LOG_WARN("test", "a warning %d", 7);
        DC_LOG_DEBUG("test", "below MAV_TXT_LVL");
        const std::vector<mavlink::Frame> frames = h.sent();
        ASSERT_EQ(frames.size(), 1u);
        EXPECT_EQ(frames[0].msgid, mavlink::kStatustext);
        EXPECT_EQ(frames[0].payload[0], 4);  // MAV_SEVERITY_WARNING
        char text[51];
        mavlink::get_chars(frames[0].payload, 1, 50, text);
        EXPECT_STREQ(text, "test: a warning 7");
    }
    EXPECT_FALSE(core::Log::has_tap(tap));  // gone with the module
}

TEST(MavlinkModule, ConsoleCommandPrintsTheCounters) {
    Harness h;
    char text[1024];
    core::BufferPrinter out(text, sizeof text);
    core::Args args;
    args.word[0] = "mavlink";
    args.count = 1;
    const core::ConsoleCommand c = h.module.console_command();
    EXPECT_STREQ(c.name, "mavlink");
    EXPECT_TRUE(c.run(c.context, args, out));
    EXPECT_NE(std::strstr(text, "no link"), nullptr);
    out.clear();
    h.module.attach(&h.stream, true);
    std::vector<uint8_t> bad = mavlink_test::golden_bytes("command_long");
    bad[12] ^= 1;
    std::vector<uint8_t> unknown = {0xFD, 1, 0, 0, 0, 1, 1, 0x0F, 0x27, 0x00, 0x00, 0x12, 0x34};
    h.stream.input = bad;
    h.stream.input.insert(h.stream.input.end(), unknown.begin(), unknown.end());
    h.run(0.02);
    EXPECT_TRUE(c.run(c.context, args, out));
    EXPECT_NE(std::strstr(text, "bad_crc 1 unknown_msg 1 truncated 0 overlong 0"), nullptr) << text;
    EXPECT_NE(std::strstr(text, "system 1 component 1"), nullptr) << text;
    args.word[1] = "extra";
    args.count = 2;
    out.clear();
    EXPECT_FALSE(c.run(c.context, args, out));
}
