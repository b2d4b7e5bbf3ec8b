#include "firmware/core/ulog_logger.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "firmware/core/ulog_writer.hpp"
#include "firmware/msg/phase_report.hpp"
#include "firmware/msg/vehicle_local_position.hpp"

namespace {

struct Clock : hal::Clock {
    uint64_t now = 0;
    uint64_t now_us() const override { return now; }
    uint64_t profile_ns() const override { return now * 1000; }
};

struct NoFields {
    uint64_t timestamp_us = 0;
};
void print_fields(const NoFields&, core::Printer&) {}

const core::ParamDef kDefs[] = {{"TST_GAIN", core::ParamType::Float, 1.5f, 0.f, 10.f, "", ""}};

// The message types after the 16-byte header, walking the size fields: a sink never holds half
// a message, so the walk ends exactly at the end.
template <size_t N>
std::string message_types(core::ByteRing<N>& ring, bool& whole) {
    std::vector<uint8_t> bytes(ring.size());
    ring.read(bytes.data(), bytes.size());
    std::string types;
    size_t at = 16;
    while (at + 3 <= bytes.size()) {
        const size_t size = bytes[at] | (bytes[at + 1] << 8);
        types += static_cast<char>(bytes[at + 2]);
        at += 3 + size;
    }
    whole = at == bytes.size();
    return types;
}

}  // namespace

TEST(UlogFields, FormatFromVisitFields) {
    core::ByteRing<512> ring;
    core::ulog::FormatVisitor out(&ring);
    core::ulog::write_format<msg::VehicleLocalPosition>(out);
    std::string text(ring.size(), '\0');
    ring.read(reinterpret_cast<uint8_t*>(&text[0]), text.size());
    EXPECT_EQ(text, "uint64_t timestamp;float[3] position_m;float[3] velocity_m_s;float[3] acceleration_m_s2;bool valid;");
    EXPECT_EQ(core::ulog::message_size<msg::VehicleLocalPosition>(), 8u + 36u + 1u);
    // Enums as their integer, names as char[16].
    EXPECT_EQ(core::ulog::message_size<msg::PhaseReport>(), 8u + 1u + 4u + 1u + 16u + 12u + 1u + 1u);
    EXPECT_EQ(core::ulog::message_size<NoFields>(), 0u);  // not described: not logged
}

TEST(UlogFields, TopicGivesEachKeptPublicationAndNoOther) {
    core::Topic<msg::VehicleLocalPosition, 4> topic("p");
    core::ByteRing<1024> ring;
    EXPECT_FALSE(topic.log_message(1, ring));  // nothing published
    for (int k = 1; k <= 6; ++k) {
        msg::VehicleLocalPosition m;
        m.timestamp_us = static_cast<uint64_t>(k);
        topic.publish(m);
    }
    EXPECT_FALSE(topic.log_message(2, ring));  // overwritten
    EXPECT_FALSE(topic.log_message(7, ring));  // not yet published
    EXPECT_EQ(ring.size(), 0u);
    ASSERT_TRUE(topic.log_message(3, ring));
    uint64_t t = 0;
    ring.read(reinterpret_cast<uint8_t*>(&t), sizeof(t));
    EXPECT_EQ(t, 3u);
}

TEST(ByteRing, ReservesWholeMessagesAndKeepsOrder) {
    core::ByteRing<8> ring;
    EXPECT_TRUE(ring.reserve(8));
    EXPECT_FALSE(ring.reserve(9));
    const uint8_t a[6] = {1, 2, 3, 4, 5, 6};
    ring.put(a, 6);
    EXPECT_FALSE(ring.reserve(3));
    uint8_t out[8] = {};
    EXPECT_EQ(ring.read(out, 4), 4u);
    ring.put(a, 6);  // wraps
    EXPECT_EQ(ring.read(out, 8), 8u);
    EXPECT_EQ(out[0], 5);
    EXPECT_EQ(out[2], 1);
    EXPECT_EQ(out[7], 6);
}

TEST(UlogLogger, IdleUntilStarted) {
    Clock clock;
    core::TopicList list;
    core::Topic<msg::VehicleLocalPosition> topic(list, "p");
    core::ParamRegistry params;
    core::UlogLogger logger(list, params, clock);
    topic.publish({});
    logger.update();
    EXPECT_FALSE(logger.running());
    EXPECT_EQ(logger.written(), 0u);
}

TEST(UlogLogger, DefinitionsThenDataThenOneChange) {
    Clock clock;
    core::TopicList list;
    core::Topic<msg::VehicleLocalPosition> topic(list, "p");
    core::Topic<NoFields> silent(list, "silent");
    core::ParamRegistry params;
    ASSERT_TRUE(params.add(kDefs, 1));
    core::ByteRing<4096> ring;
    core::UlogLogger logger(list, params, clock);
    ASSERT_TRUE(logger.start(ring, "test"));
    topic.publish({});
    silent.publish({});
    logger.update();
    params.set("TST_GAIN", 2.f);
    DC_LOG_WARN("test", "a line");
    topic.publish({});
    topic.publish({});
    logger.update();
    logger.stop();
    DC_LOG_WARN("test", "after the stop: not logged");
    bool whole = false;
    // Flag bits, sys_name and ver_hw, one format (the silent topic has none), the parameter, the
    // subscription, data; then the line (written as it is logged), the change and two data
    // messages (at the next run).
    EXPECT_EQ(message_types(ring, whole), "BIIFPADLPDD");
    EXPECT_TRUE(whole);
    EXPECT_EQ(logger.written(), 3u);
    EXPECT_EQ(logger.dropped(), 0u);
}

TEST(UlogLogger, CountsWhatDidNotFitAndWhatWasOverwritten) {
    Clock clock;
    core::TopicList list;
    core::Topic<msg::VehicleLocalPosition, 2> topic(list, "p");
    core::ParamRegistry params;
    core::ByteRing<200> ring;
    core::UlogLogger logger(list, params, clock);
    ASSERT_TRUE(logger.start(ring, "test"));
    logger.update();
    for (int k = 0; k < 5; ++k) topic.publish({});
    logger.update();
    EXPECT_EQ(logger.missed(), 3u);  // depth 2: the first three were gone
    for (int k = 0; k < 10; ++k) {
        topic.publish({});
        logger.update();
    }
    EXPECT_GT(logger.dropped(), 0u);  // 200 bytes, never drained
    bool whole = false;
    message_types(ring, whole);
    EXPECT_TRUE(whole);
}

TEST(UlogWriter, RefusesWhatTheFormatCannotHold) {
    core::ByteRing<1024> ring;
    EXPECT_FALSE(core::ulog::write_param_float(ring, "A_NAME_FAR_LONGER_THAN_ANY_PARAMETER_CAN_BE_XXXXXXX", 1.f));
    EXPECT_EQ(ring.size(), 0u);
}
