#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/core/byte_sink.hpp"
#include "firmware/core/log.hpp"
#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "hal/clock.hpp"

namespace core {

// The logger task: writes a ULog of the whole vehicle into a ByteSink (a fixed ring that the host
// or a board's writer drains). Heap-free, and idle until start(): a board with nowhere to drain
// a ring to keeps none. On its first run after start() it writes the format of every topic
// whose message describes its fields, every parameter and the subscriptions; then, each run,
// a data message for every publication since the last run (a topic keeps its last few, so a
// topic published several times a tick loses nothing), each parameter change, and the log
// lines as logged strings.
class UlogLogger final : public LogTap {
public:
    // The flight stack has 29; a topic past this is not logged, and the start says so. RAM is
    // what bounds it (4 bytes a topic, on a board with ~1.4 KiB left).
    static constexpr size_t kMaxTopics = 32;

    UlogLogger(const TopicList& topics, const ParamRegistry& params, const hal::Clock& clock)
        : topics_(topics), params_(params), clock_(clock) {}
    UlogLogger(const UlogLogger&) = delete;
    UlogLogger& operator=(const UlogLogger&) = delete;
    ~UlogLogger() { stop(); }

    // Header, flag bits and the firmware's information (sys_name, ver_hw: the board); false when
    // the sink cannot hold them. More information (the simulator's seed) may follow with info()
    // before the first update().
    bool start(ByteSink& sink, const char* board_name);
    bool info(const char* key, const char* text);
    bool info(const char* key, uint32_t value);
    void update();
    void stop();  // detaches the sink and the log tap; the sink keeps what was written

    bool running() const { return sink_ != nullptr; }
    uint32_t dropped() const { return dropped_; }  // messages the sink had no room for
    uint32_t missed() const { return missed_; }    // publications overwritten before the logger ran
    uint32_t written() const { return written_; }  // data messages

    void line(LogLevel level, const char* line) override;

private:
    void write_definitions();
    void write_params(uint32_t generation);
    void write_param(ParamHandle h);
    void count(bool ok) {
        if (!ok) ++dropped_;
    }

    const TopicList& topics_;
    const ParamRegistry& params_;
    const hal::Clock& clock_;
    ByteSink* sink_ = nullptr;
    bool defined_ = false;
    uint32_t param_generation_ = 0;
    uint32_t seen_[kMaxTopics] = {};  // the last publication written, per topic in list order
    uint32_t dropped_ = 0;
    uint32_t missed_ = 0;
    uint32_t written_ = 0;
};

}  // namespace core
