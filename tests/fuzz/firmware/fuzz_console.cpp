// libFuzzer target: the console as a person (or line noise on the UART) types into it, any
// bytes: the line editor, the word splitter, and the commands behind it (param, listener, top,
// can, dronecourse, failsafe) on the flight application's own tables. One application is kept
// across inputs, as one console lives through a whole flight; `param save`/`load` go to a RAM
// store. Nothing may crash; the output goes nowhere.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "firmware/app/flight_app.hpp"
#include "hal/board.hpp"

namespace {

struct FuzzClock : hal::Clock {
    uint64_t now = 1000000;
    uint64_t now_us() const override { return now; }
    uint64_t profile_ns() const override { return now * 1000u; }
};

// The console's UART: reads the current input, drops what is written.
struct FuzzSerial : hal::Serial {
    const uint8_t* data = nullptr;
    size_t size = 0;
    size_t pos = 0;
    size_t read(uint8_t* out, size_t max_len) override {
        // A few bytes a poll, as a UART delivers them.
        size_t n = size - pos < max_len ? size - pos : max_len;
        if (n > 7) n = 7;
        std::memcpy(out, data + pos, n);
        pos += n;
        return n;
    }
    size_t write(const uint8_t*, size_t len) override { return len; }
};

struct RamStore : hal::ParamStore {
    uint8_t bytes[8192] = {};
    size_t length = 0;
    size_t capacity() const override { return sizeof bytes; }
    size_t read(uint8_t* dst, size_t max_len) override {
        const size_t n = length < max_len ? length : max_len;
        std::memcpy(dst, bytes, n);
        return n;
    }
    bool write(const uint8_t* src, size_t len) override {
        if (len > sizeof bytes) return false;
        std::memcpy(bytes, src, len);
        length = len;
        return true;
    }
};

// No sensor ever reads anything: the console is what is fuzzed, the vehicle stays on the ground.
struct NoDevices : hal::Imu, hal::PositionFix, hal::Motors, hal::Camera, hal::RangeFinder, hal::Gimbal, hal::IoService {
    bool read(hal::ImuSample&) override { return false; }
    bool read(hal::PositionFixSample&) override { return false; }
    void write(const hal::MotorCommand&) override {}
    bool read(hal::CameraDetection&) override { return false; }
    bool read(hal::RangeSample&) override { return false; }
    void command(float, float) override {}
    hal::GimbalStatus status() const override { return {}; }
    void service(uint64_t) override {}
};

FuzzClock g_clock;
NoDevices g_none;
hal::Devices g_devices = [] {
    hal::Devices d{g_none, g_none, g_none, g_none, g_none, g_none};
    d.sensors.sonar = &g_none;
    return d;
}();
FuzzSerial g_serial;
RamStore g_store;
hal::Platform g_platform{g_clock, g_serial, g_store, "fuzz"};

app::FlightApp& application() {
    static app::FlightApp* app = [] {
        static app::FlightApp a(g_platform);
        a.init();
        a.start(g_devices);
        return &a;
    }();
    return *app;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    app::FlightApp& app = application();
    g_serial.data = data;
    g_serial.size = size;
    g_serial.pos = 0;
    while (g_serial.pos < size) {
        app.console().poll();
        app.tick();  // the topics the listener prints move on
        g_clock.now += 4000;
    }
    app.console().execute("");  // a line left unterminated is finished by the next input
    return 0;
}
