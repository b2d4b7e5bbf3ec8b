#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "drivers/socketcan/socketcan_bus.hpp"

namespace {
// Tries to make vcan0 the way the error message tells a user to; quietly, it may not be allowed.
bool ensure_vcan0(std::string& why) {
    char error[256];
    socketcan::SocketCanBus probe;
    if (probe.open("vcan0", error, sizeof error)) return true;
    (void)std::system("(modprobe vcan; ip link add dev vcan0 type vcan; ip link set up vcan0) >/dev/null 2>&1");
    if (probe.open("vcan0", error, sizeof error)) return true;
    why = error;
    return false;
}
}  // namespace

TEST(SocketCan, MissingInterfaceGivesOneActionableLine) {
    socketcan::SocketCanBus bus;
    char error[256] = {};
    ASSERT_FALSE(bus.open("dcnoexist0", error, sizeof error));
    const std::string msg = error;
    EXPECT_EQ(msg.find('\n'), std::string::npos);
    EXPECT_EQ(msg.rfind("socketcan: ", 0), 0u) << msg;
    // Either the kernel lacks CAN (then the fix is modprobe) or the interface is missing (then
    // the fix is ip link add with its name); both say what to do.
    const bool no_kernel = msg.find("no CAN support") != std::string::npos && msg.find("modprobe") != std::string::npos;
    const bool no_iface = msg.find("'dcnoexist0'") != std::string::npos &&
                          msg.find("ip link add dev dcnoexist0 type vcan") != std::string::npos;
    EXPECT_TRUE(no_kernel || no_iface) << msg;
    EXPECT_FALSE(bus.is_open());
    hal::CanFrame f;
    EXPECT_FALSE(bus.send(f));
    EXPECT_EQ(bus.counters().tx_dropped, 1u);
    EXPECT_FALSE(bus.receive(f));
}

TEST(SocketCan, FramesCrossVcan0BothWays) {
    std::string why;
    if (!ensure_vcan0(why)) GTEST_SKIP() << "no vcan0: " << why;
    char error[256];
    socketcan::SocketCanBus a, b;
    ASSERT_TRUE(a.open("vcan0", error, sizeof error)) << error;
    ASSERT_TRUE(b.open("vcan0", error, sizeof error)) << error;
    hal::CanFrame f;
    while (b.receive(f)) {
    }
    hal::CanFrame out;
    out.id = 0x107D552A;
    out.len = 8;
    const uint8_t data[8] = {0x7B, 0, 0, 0, 0, 0, 0, 0xE3};
    std::memcpy(out.data, data, 8);
    ASSERT_TRUE(a.send(out));
    hal::CanFrame std_frame;
    std_frame.id = 0x123;
    std_frame.flags = 0;
    std_frame.len = 1;
    std_frame.data[0] = 0x42;
    ASSERT_TRUE(a.send(std_frame));
    hal::CanFrame in;
    ASSERT_TRUE(b.receive(in));
    EXPECT_TRUE(in.extended());
    EXPECT_EQ(in.id, 0x107D552Au);
    EXPECT_EQ(std::memcmp(in.data, data, 8), 0);
    EXPECT_GT(in.timestamp_us, 0u);  // kernel receive time
    ASSERT_TRUE(b.receive(in));
    EXPECT_FALSE(in.extended());
    EXPECT_EQ(in.id, 0x123u);
    EXPECT_EQ(in.data[0], 0x42);
    EXPECT_FALSE(b.receive(in));  // non-blocking: returns at once when empty
    EXPECT_EQ(a.counters().tx_frames, 2u);
    EXPECT_EQ(b.counters().rx_frames, 2u);
}
