#pragma once
#include <cstdint>

#include "drivers/cyphal/node.hpp"
#include "drivers/cyphal_types/source_ts.hpp"
#include "hal/battery.hpp"

namespace battery {

struct CyphalBatteryConfig {
    uint8_t source_node_id = 24;  // CAN_BAT_NODE
    uint16_t subject_id = 1320;   // CAN_BAT_SUBJ: reg.udral.physics.electricity.SourceTs.0.1
    static constexpr uint8_t kAnySource = 0xFF;
};

// hal::Battery over Cyphal: the battery node's energy source (UDRAL). The sample keeps the
// measurement time the node stamped (the arrival time when it stamped none). A transfer shorter
// than the sealed 23-byte type, or one whose numbers cannot be a battery's (not finite, a
// negative voltage or energy, more energy than when full), is counted and dropped: the failsafe
// acts on the energy left, and a corrupt one must not look like a full or an empty pack. One
// sample is held until read; a newer one replaces it and the loss is counted.
class CyphalBattery : public hal::Battery {
public:
    CyphalBattery(cyphal::Node& node, const CyphalBatteryConfig& config);
    bool subscribed() const { return subscribed_; }

    bool read(hal::BatterySample& out) override;

    uint32_t samples() const { return samples_; }
    uint32_t truncated() const { return truncated_; }
    uint32_t implausible() const { return implausible_; }
    uint32_t overwritten() const { return overwritten_; }
    uint32_t ignored_sources() const { return ignored_sources_; }

private:
    static void on_transfer(void* context, const cyphal::Transfer& transfer);

    CyphalBatteryConfig config_;
    bool subscribed_ = false;
    hal::BatterySample latest_;
    bool fresh_ = false;
    uint32_t samples_ = 0;
    uint32_t truncated_ = 0;
    uint32_t implausible_ = 0;
    uint32_t overwritten_ = 0;
    uint32_t ignored_sources_ = 0;
};

// Whether the numbers can be a battery's (see CyphalBattery).
bool plausible(const hal::BatterySample& s);

}  // namespace battery
