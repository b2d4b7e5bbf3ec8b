#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "drivers/cyphal/heartbeat.hpp"
#include "sim_host/can/capture.hpp"
#include "sim_host/can_tool/can_log_reader.hpp"
#include "sim_host/can_tool/transfer_decoder.hpp"
#include "sim_host/can_tool/transfer_format.hpp"

using cantool::LoggedFrame;

namespace {
std::vector<uint8_t> bytes_of(std::FILE* f) {
    std::fflush(f);
    std::rewind(f);
    std::vector<uint8_t> out;
    int c;
    while ((c = std::fgetc(f)) != EOF) out.push_back(static_cast<uint8_t>(c));
    return out;
}
std::vector<hal::CanFrame> sample_frames() {
    std::vector<hal::CanFrame> v;
    hal::CanFrame hb;
    hb.id = 0x107D552A;
    hb.len = 8;
    hb.data[0] = 0x7B;
    hb.data[7] = 0xE3;
    hb.timestamp_us = 1500000;
    v.push_back(hb);
    hal::CanFrame s;
    s.id = 0x123;
    s.flags = 0;
    s.len = 2;
    s.data[0] = 0xAB;
    s.data[1] = 0xCD;
    s.timestamp_us = 2000001;
    v.push_back(s);
    hal::CanFrame r;
    r.id = 0x7FF;
    r.flags = hal::CanFrame::kRemoteFlag;
    r.len = 0;
    r.timestamp_us = 2000002;
    v.push_back(r);
    hal::CanFrame e;
    e.id = 0x8;
    e.flags = hal::CanFrame::kErrorFlag;
    e.len = 8;
    e.timestamp_us = 2000003;
    v.push_back(e);
    return v;
}
}  // namespace

TEST(CanCapture, PcapLayoutIsLinktype227BigEndianId) {
    std::FILE* f = std::tmpfile();
    simcan::PcapWriter w(f);
    w.write(sample_frames()[0]);
    const auto b = bytes_of(f);
    std::fclose(f);
    ASSERT_EQ(b.size(), 24u + 16u + 16u);
    EXPECT_EQ(b[0], 0xD4);  // a1b2c3d4 little-endian
    EXPECT_EQ(b[20], 227);
    // Record header: 1 s, 500000 us, 16 bytes captured.
    EXPECT_EQ(b[24], 1);
    EXPECT_EQ(b[28] | (b[29] << 8) | (b[30] << 16), 500000);
    EXPECT_EQ(b[32], 16);
    // CAN identifier word big-endian with the extended flag: 0x907D552A.
    EXPECT_EQ(b[40], 0x90);
    EXPECT_EQ(b[41], 0x7D);
    EXPECT_EQ(b[42], 0x55);
    EXPECT_EQ(b[43], 0x2A);
    EXPECT_EQ(b[44], 8);
    EXPECT_EQ(b[48], 0x7B);
    EXPECT_EQ(b[55], 0xE3);
}

TEST(CanCapture, CandumpLinesMatchCandumpFormat) {
    const auto v = sample_frames();
    EXPECT_EQ(simcan::format_candump_line(v[0], "vcan0"), "(1.500000) vcan0 107D552A#7B000000000000E3");
    EXPECT_EQ(simcan::format_candump_line(v[1], "can0"), "(2.000001) can0 123#ABCD");
    EXPECT_EQ(simcan::format_candump_line(v[2], "can0"), "(2.000002) can0 7FF#R");
    EXPECT_EQ(simcan::format_candump_line(v[3], "can0"), "(2.000003) can0 20000008#0000000000000000");
}

TEST(CanLogReader, PcapAndCandumpRoundTrip) {
    const auto frames = sample_frames();
    std::FILE* p = std::tmpfile();
    std::FILE* c = std::tmpfile();
    simcan::PcapWriter pw(p);
    simcan::CandumpWriter cw(c, "vcan0");
    for (const auto& f : frames) {
        pw.write(f);
        cw.write(f);
    }
    for (std::FILE* file : {p, c}) {
        const auto data = bytes_of(file);
        std::vector<LoggedFrame> got;
        const auto r = cantool::read_can_log(data.data(), data.size(), got);
        ASSERT_TRUE(r.ok) << r.error;
        ASSERT_EQ(got.size(), frames.size());
        for (size_t i = 0; i < frames.size(); ++i) {
            EXPECT_EQ(got[i].frame.id, frames[i].id) << i;
            EXPECT_EQ(got[i].frame.flags, frames[i].flags) << i;
            EXPECT_EQ(got[i].frame.len, frames[i].len) << i;
            EXPECT_EQ(got[i].frame.timestamp_us, frames[i].timestamp_us) << i;
            for (int k = 0; k < frames[i].len && !frames[i].remote(); ++k) EXPECT_EQ(got[i].frame.data[k], frames[i].data[k]);
        }
        std::fclose(file);
    }
}

TEST(CanLogReader, BigEndianNanosecondPcapFromAnotherWriter) {
    // Hand-built: magic a1b23c4d big-endian, linktype 227, one record at 3 s + 250000000 ns.
    std::vector<uint8_t> d = {0xA1, 0xB2, 0x3C, 0x4D, 0, 2, 0, 4, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 16, 0, 0, 0, 227,
                              0, 0, 0, 3, 0x0E, 0xE6, 0xB2, 0x80, 0, 0, 0, 13, 0, 0, 0, 13,
                              0x80, 0x00, 0x01, 0x23, 5, 0, 0, 0, 1, 2, 3, 4, 5};
    std::vector<LoggedFrame> got;
    const auto r = cantool::read_can_log(d.data(), d.size(), got);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0].frame.timestamp_us, 3250000u);
    EXPECT_TRUE(got[0].frame.extended());
    EXPECT_EQ(got[0].frame.id, 0x123u);
    EXPECT_EQ(got[0].frame.len, 5);
    EXPECT_EQ(got[0].frame.data[4], 5);
}

TEST(CanLogReader, ErrorsCarryOffsetAndFramesRead) {
    std::vector<LoggedFrame> got;
    std::vector<uint8_t> eth = {0xD4, 0xC3, 0xB2, 0xA1, 2, 0, 4, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0xFF, 0xFF, 0, 0, 1, 0, 0, 0};
    auto r = cantool::read_can_log(eth.data(), eth.size(), got);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("link type 1 is not CAN"), std::string::npos) << r.error;
    const std::string log =
        "(1436509052.249713) vcan0 18041A0A#D3FC000000000080\n"
        "(1436509052.249800) vcan0 123#11\n"
        "(1436509052.2498) vcan0 123#11\n";
    got.clear();
    r = cantool::read_can_log(reinterpret_cast<const uint8_t*>(log.data()), log.size(), got);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.frames_read, 2u);
    // Line 1 is 52 bytes with its newline, line 2 is 33: the bad line starts at 85.
    EXPECT_EQ(r.error_offset, 85u);
    EXPECT_NE(r.error.find("bad time stamp at offset 85 (2 frames read before it)"), std::string::npos) << r.error;
    ASSERT_EQ(got.size(), 2u);
    EXPECT_EQ(got[0].frame.id, 0x18041A0Au);
    EXPECT_EQ(got[0].frame.timestamp_us, 1436509052249713ull);
    EXPECT_EQ(got[0].interface_name, "vcan0");
    for (const char* bad : {"(1.000000) vcan0 1234#00", "(1.000000) vcan0 800#00", "(1.000000) vcan0 123#0",
                            "(1.000000) vcan0 123#001122334455667788", "(1.000000) vcan0 123##0112",
                            "1.000000 vcan0 123#00", "(1.000000) vcan0 123", "(1.000000)vcan0 123#00",
                            "(1.000000) vcan0 4FFFFFFF#00"}) {
        LoggedFrame lf;
        std::string why;
        EXPECT_FALSE(cantool::parse_candump_line(bad, lf, why)) << bad;
        EXPECT_FALSE(why.empty());
    }
}

TEST(CanToolDecoder, HeartbeatGoldenFrameDecodedWithFields) {
    hal::CanFrame hb;
    hb.id = 0x107D552A;
    hb.len = 8;
    hb.data[0] = 0x7B;
    hb.data[7] = 0xE3;
    hb.timestamp_us = 12345678;
    cantool::TransferDecoder dec;
    cantool::DecodedTransfer t;
    ASSERT_TRUE(dec.feed(hb, t));
    cantool::SubjectMap map;
    EXPECT_EQ(cantool::format_transfer(map, t),
              "12.345678  node  42  uavcan.node.Heartbeat.1.0 (7509) tid=3 uptime=123 s health=NOMINAL mode=OPERATIONAL vssc=0");
    hb.id = 0x10644401;  // 0x10644401 - 0x10000000 - 0x600000 = 0x44401: subject 0x444 = 1092, node 1
    hb.len = 3;
    hb.data[0] = 1;
    hb.data[1] = 2;
    hb.data[2] = 0xE0;
    ASSERT_TRUE(dec.feed(hb, t));
    EXPECT_EQ(cantool::format_transfer(map, t), "12.345678  node   1  subject 1092 (1092) tid=0 raw: 01 02");
}
