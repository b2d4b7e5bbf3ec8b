#pragma once
#include <cstddef>
#include <cstdint>

#include "drivers/can_sensors/sensor_driver.hpp"
#include "drivers/cyphal/node.hpp"
#include "drivers/cyphal_types/sample_time.hpp"
#include "hal/board.hpp"
#include "hal/sample_source.hpp"

namespace can_sensors {

// A wire format, for the generic driver and the simulated node: one sealed message on one
// subject, the sample being the message.
//   using Sample = hal::...;               // with a uint64_t timestamp_us, the measurement time
//   static constexpr const char* kPortName;  // the DSDL type, shown by `can`
//   static constexpr size_t kSize;          // bytes, sealed
//   static constexpr IdParam kNode, kSubject;
//   static constexpr uint64_t kTimeoutUs;   // a sample older than this is stale
//   static size_t serialize(const Sample&, uint8_t* out, size_t capacity);  // 0: no room
//   static Sample deserialize(const uint8_t* data, size_t size);           // size >= kSize
//   static bool plausible(const Sample&);   // numbers a real sensor could give
template <class Wire>
struct SensorConfig {
    uint8_t source_node_id = static_cast<uint8_t>(Wire::kNode.default_value);  // kAnySource: every publisher
    uint16_t subject_id = Wire::kSubject.default_value;
    uint64_t timeout_us = Wire::kTimeoutUs;
    static constexpr uint8_t kAnySource = 0xFF;
};

// A sensor over Cyphal that sends one message a sample. A transfer from another node, one
// shorter than the sealed type, or one whose numbers the sensor cannot give, is counted and
// dropped: bad input never reaches the firmware. The sample keeps the measurement time its node
// stamped (the arrival time when it stamped none). One sample is held until read; a newer one
// replaces it (the loss counted), and one held past the timeout is stale: not handed over,
// counted. service() only tracks time.
template <class Wire>
class CyphalSensor : public hal::SampleSource<typename Wire::Sample>, public hal::IoService {
public:
    using Sample = typename Wire::Sample;
    using Config = SensorConfig<Wire>;
    using WireFormat = Wire;

    CyphalSensor(cyphal::Node& node, const Config& config) : config_(config) {
        subscribed_ = node.subscribe(config.subject_id, Wire::kSize, Wire::kPortName, &CyphalSensor::on_transfer, this);
    }
    bool subscribed() const { return subscribed_; }

    bool read(Sample& out) override {
        if (!fresh_) return false;
        fresh_ = false;
        if (expired()) {
            ++stale_;
            return false;
        }
        out = latest_;
        return true;
    }
    void service(uint64_t now_us) override { now_us_ = now_us; }

    // No sample yet, or none within the timeout.
    bool stale() const { return samples_ == 0 || expired(); }
    uint32_t samples() const { return samples_; }
    uint32_t truncated() const { return truncated_; }
    uint32_t implausible() const { return implausible_; }
    uint32_t overwritten() const { return overwritten_; }
    uint32_t stale_dropped() const { return stale_; }
    uint32_t ignored_sources() const { return ignored_sources_; }

private:
    // Written so that a receive time ahead of the last service() is young, not a wrap-around.
    bool expired() const { return now_us_ > received_us_ + config_.timeout_us; }

    static void on_transfer(void* context, const cyphal::Transfer& t) {
        auto* self = static_cast<CyphalSensor*>(context);
        if (self->config_.source_node_id != Config::kAnySource && t.source_node_id != self->config_.source_node_id) {
            ++self->ignored_sources_;
            return;
        }
        if (t.size < Wire::kSize) {
            ++self->truncated_;
            return;
        }
        Sample s = Wire::deserialize(t.payload, t.size);
        if (!Wire::plausible(s)) {
            ++self->implausible_;
            return;
        }
        if (self->fresh_) ++self->overwritten_;
        s.timestamp_us = cyphal::measurement_time_us(s.timestamp_us, t.timestamp_us);
        self->latest_ = s;
        self->received_us_ = t.timestamp_us;
        self->fresh_ = true;
        ++self->samples_;
    }

    Config config_;
    bool subscribed_ = false;
    Sample latest_{};
    bool fresh_ = false;
    uint64_t received_us_ = 0;
    uint64_t now_us_ = 0;
    uint32_t samples_ = 0;
    uint32_t truncated_ = 0;
    uint32_t implausible_ = 0;
    uint32_t overwritten_ = 0;
    uint32_t stale_ = 0;
    uint32_t ignored_sources_ = 0;
};

// SensorDriver<Sample> of a sensor whose driver is CyphalSensor<Wire>.
template <class Wire>
struct GenericDriver {
    using Type = CyphalSensor<Wire>;
    using Config = SensorConfig<Wire>;
    static constexpr IdParam kNode = Wire::kNode;
    static constexpr IdParam kSubject = Wire::kSubject;
};

}  // namespace can_sensors
