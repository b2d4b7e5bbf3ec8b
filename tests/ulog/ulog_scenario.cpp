// Writes a small ULog whose every content is known (two topics, one published faster than the
// logger runs, a parameter changed once in flight, a logged string), for ulog_check.js to read
// back with @foxglove/ulog: ulog_scenario OUT.ulg COUNTS.txt
#include <cstdio>

#include "firmware/core/byte_sink.hpp"
#include "firmware/core/log.hpp"
#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/core/ulog_logger.hpp"
#include "firmware/msg/phase_report.hpp"
#include "firmware/msg/vehicle_local_position.hpp"
#include "hal/clock.hpp"

namespace {

struct Clock : hal::Clock {
    uint64_t now = 1000;
    uint64_t now_us() const override { return now; }
    uint64_t profile_ns() const override { return now * 1000; }
};

const core::ParamDef kDefs[] = {
    {"TST_GAIN", core::ParamType::Float, 1.5f, 0.f, 10.f, "", "a float"},
    {"TST_COUNT", core::ParamType::Int32, 3.f, 0.f, 100.f, "", "an integer"},
};

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: ulog_scenario OUT.ulg COUNTS.txt\n");
        return 2;
    }
    Clock clock;
    core::TopicList list;
    core::Topic<msg::VehicleLocalPosition> position(list, "vehicle_local_position");
    core::Topic<msg::PhaseReport> report(list, "trajectory_status");
    core::ParamRegistry params;
    params.add(kDefs, 2);
    static core::ByteRing<65536> ring;
    core::UlogLogger logger(list, params, clock);
    if (!logger.start(ring, "scenario") || !logger.info("sim_seed", 7u)) return 1;
    std::FILE* out = std::fopen(argv[1], "wb");
    if (out == nullptr) return 1;
    for (int tick = 0; tick < 100; ++tick) {
        clock.now += 4000;
        msg::VehicleLocalPosition p;
        p.timestamp_us = clock.now;
        p.position_m[0] = static_cast<float>(tick);
        p.valid = tick > 10;
        position.publish(p);
        // Three publications a tick: the logger still writes each one (the topic keeps four).
        for (int k = 0; k < 3; ++k) {
            msg::PhaseReport r;
            r.timestamp_us = clock.now;
            r.state_name = "climbing";
            r.progress[0] = static_cast<float>(3 * tick + k);
            report.publish(r);
        }
        if (tick == 50) {
            params.set("TST_GAIN", 2.25f);
            DC_LOG_WARN("scenario", "gain changed to %.2f", 2.25);
        }
        logger.update();
        uint8_t chunk[4096];
        for (size_t n = ring.read(chunk, sizeof(chunk)); n > 0; n = ring.read(chunk, sizeof(chunk))) {
            std::fwrite(chunk, 1, n, out);
        }
    }
    logger.stop();
    std::fclose(out);
    std::FILE* counts = std::fopen(argv[2], "w");
    if (counts == nullptr) return 1;
    for (const core::TopicBase* t = list.first(); t != nullptr; t = t->next()) {
        std::fprintf(counts, "ulog: topic %s %lu\n", t->name(), static_cast<unsigned long>(t->generation()));
    }
    std::fclose(counts);
    return logger.dropped() == 0 && logger.missed() == 0 ? 0 : 1;
}
