#pragma once
#include <cstdint>

#include "drivers/can_sensors/sensor_driver.hpp"
#include "drivers/cyphal/node.hpp"
#include "hal/board.hpp"
#include "hal/range_finder.hpp"

namespace sonar {

struct CyphalSonarConfig {
    uint16_t subject_id = 1100;    // CAN_SONAR_SUBJ
    uint8_t source_node_id = 20;   // CAN_SONAR_NODE; kAnySource accepts every publisher
    uint64_t timeout_us = 200000;  // CAN_SONAR_TMO_MS
    float min_range_m = 0.02f;     // CAN_SONAR_MIN_M
    float max_range_m = 5.0f;      // CAN_SONAR_MAX_M
    static constexpr uint8_t kAnySource = 0xFF;
};

// hal::RangeFinder over Cyphal: subscribes to uavcan.si.sample.length.Scalar.1.0 on the node.
// The node delivers transfers during its own service(); this driver's service(now) only tracks
// time so that read() can tell a fresh reading from a stale one. A reading is valid when it is
// finite, inside [min, max] and younger than the timeout.
class CyphalSonar : public hal::RangeFinder, public hal::IoService {
public:
    CyphalSonar(cyphal::Node& node, const CyphalSonarConfig& config);
    bool subscribed() const { return subscribed_; }

    bool read(hal::RangeSample& out) override;
    void service(uint64_t now_us) override { now_us_ = now_us; }

    uint32_t readings() const { return readings_; }
    uint32_t ignored_sources() const { return ignored_sources_; }

private:
    static void on_transfer(void* context, const cyphal::Transfer& transfer);

    CyphalSonarConfig config_;
    bool subscribed_ = false;
    bool have_reading_ = false;
    float distance_m_ = 0.f;
    uint64_t received_us_ = 0;
    uint32_t readings_ = 0;
    uint32_t readings_at_last_read_ = 0;
    uint32_t ignored_sources_ = 0;
    uint64_t now_us_ = 0;
};

}  // namespace sonar

// The sonar in the registration (hal/can_sensors.hpp): its own driver (validity judged at read,
// range limits and timeout from CAN_SONAR_TMO_MS/_MIN_M/_MAX_M), its IDs as every sensor's.
namespace can_sensors {
template <>
struct SensorDriver<hal::RangeSample> {
    using Type = sonar::CyphalSonar;
    using Config = sonar::CyphalSonarConfig;
    static constexpr IdParam kNode{"CAN_SONAR_NODE", 20, kMaxNodeId, "node-ID of the CAN sonar"};
    static constexpr IdParam kSubject{"CAN_SONAR_SUBJ", 1100, kMaxSubjectId, "subject-ID of the sonar range (length.Scalar)"};
};
}  // namespace can_sensors
