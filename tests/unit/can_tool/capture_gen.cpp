// Writes a 3.5 s capture of the SITL's CAN network (flight controller node 1 with the sonar and
// gimbal drivers, simulated sonar node 20 and gimbal node 21, plus an unknown subject 4000) as
// pcap, candump log and a plain reference listing "seconds.micros id_hex ext len data_hex" made
// by a separate sink, so the real tools' readings can be compared frame for frame.
#include <cstdio>
#include <random>
#include <string>

#include "drivers/cyphal/io_service_group.hpp"
#include "drivers/cyphal/node.hpp"
#include "drivers/gimbal/cyphal_gimbal.hpp"
#include "drivers/sonar/cyphal_sonar.hpp"
#include "sim_host/can/capture.hpp"
#include "sim_host/can/sim_gimbal_node.hpp"
#include "sim_host/can/sim_sonar_node.hpp"
#include "sim_host/can/virtual_bus.hpp"

namespace {
class ListingSink : public simcan::FrameSink {
public:
    explicit ListingSink(std::FILE* f) : f_(f) {}
    void write(const hal::CanFrame& fr) override {
        std::fprintf(f_, "%llu.%06llu %X %d %u ", static_cast<unsigned long long>(fr.timestamp_us / 1000000u),
                     static_cast<unsigned long long>(fr.timestamp_us % 1000000u), fr.id, fr.extended() ? 1 : 0, fr.len);
        for (int i = 0; i < fr.len; ++i) std::fprintf(f_, "%02X", fr.data[i]);
        std::fprintf(f_, "\n");
    }

private:
    std::FILE* f_;
};
}  // namespace

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: can_capture_gen OUT.pcap OUT.log OUT.txt\n");
        return 2;
    }
    std::string error;
    simcan::CaptureOutput pcap_out, log_out, txt_out;
    if (!pcap_out.open(argv[1], error) || !log_out.open(argv[2], error) || !txt_out.open(argv[3], error)) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return 1;
    }
    // 2026-01-01 as the capture's epoch, so tools show a plausible date.
    const uint64_t epoch = 1767225600ull * 1000000ull;
    simcan::PcapWriter pcap(pcap_out.file(), epoch, false);
    simcan::CandumpWriter candump(log_out.file(), "vcan0", epoch, false);
    struct Shift : simcan::FrameSink {
        simcan::FrameSink& inner;
        uint64_t offset;
        Shift(simcan::FrameSink& s, uint64_t o) : inner(s), offset(o) {}
        void write(const hal::CanFrame& f) override {
            hal::CanFrame g = f;
            g.timestamp_us += offset;
            inner.write(g);
        }
    };
    ListingSink listing(txt_out.file());
    Shift shifted_listing(listing, epoch);

    std::mt19937_64 g(2026);
    simcan::VirtualBus bus([&g] { return std::uniform_real_distribution<double>(0.0, 1.0)(g); });
    bus.add_tap(pcap);
    bus.add_tap(candump);
    bus.add_tap(shifted_listing);
    cyphal::Node fc(bus.add_endpoint("fc"), cyphal::NodeConfig{});
    sonar::CyphalSonar sonar(fc, sonar::CyphalSonarConfig{});
    gimbal::CyphalGimbal gimbal(fc, gimbal::CyphalGimbalConfig{});
    const int unknown = fc.advertise(4000, "test.unknown");
    cyphal::IoServiceGroup<3> io;
    io.add(fc);
    io.add(sonar);
    io.add(gimbal);
    simcan::SimSonarNode sim_sonar(bus.add_endpoint("sonar"), simcan::SimSonarNodeConfig{});
    simcan::SimGimbalNode sim_gimbal(bus.add_endpoint("gimbal"), simcan::SimGimbalNodeConfig{});
    gimbal.command(-0.5f, 0.25f);
    sim_gimbal.set_status(-0.5f, 0.25f);
    for (uint64_t t = 0; t <= 3500000; t += 4000) {
        sim_sonar.set_distance(1.0f + static_cast<float>(t) * 1e-6f);
        bus.advance_to(t);
        sim_sonar.service(t);
        sim_gimbal.service(t);
        io.service(t);
        if (t % 500000 == 0) {
            const uint8_t raw[3] = {0xDE, 0xAD, static_cast<uint8_t>(t / 500000)};
            fc.publish(unknown, raw, sizeof raw, t);
        }
    }
    bus.advance_to(3600000);
    return 0;
}
