#pragma once
#include <cstdint>

#include "drivers/cyphal/node.hpp"
#include "drivers/cyphal_types/vector3_sample.hpp"
#include "hal/magnetometer.hpp"

namespace mag {

struct CyphalMagConfig {
    uint8_t source_node_id = 22;  // CAN_NAV_NODE: the magnetometer sits on the navigation node
    uint16_t subject_id = 1303;   // CAN_MAG_SUBJ: uavcan.si.sample.magnetic_field_strength.Vector3.1.0
    static constexpr uint8_t kAnySource = 0xFF;
};

// hal::MagSample (gauss) and the wire's Vector3 (tesla; 1 G = 1e-4 T): one mapping for the
// simulated node that publishes and the driver that receives.
cyphal::Vector3Sample to_message(const hal::MagSample& sample);
hal::MagSample from_message(const cyphal::Vector3Sample& message);

// hal::Magnetometer over Cyphal. The sample keeps the measurement time the sender stamped (the
// arrival time when it stamped none). A transfer shorter than the sealed 19-byte type is not a
// field with zeros in it: it is counted and dropped. One sample is held until read; a newer one
// replaces it and the loss is counted.
class CyphalMag : public hal::Magnetometer {
public:
    CyphalMag(cyphal::Node& node, const CyphalMagConfig& config);
    bool subscribed() const { return subscribed_; }

    bool read(hal::MagSample& out) override;

    uint32_t samples() const { return samples_; }
    uint32_t truncated() const { return truncated_; }
    uint32_t overwritten() const { return overwritten_; }
    uint32_t ignored_sources() const { return ignored_sources_; }

private:
    static void on_transfer(void* context, const cyphal::Transfer& transfer);

    CyphalMagConfig config_;
    bool subscribed_ = false;
    hal::MagSample latest_;
    bool fresh_ = false;
    uint32_t samples_ = 0;
    uint32_t truncated_ = 0;
    uint32_t overwritten_ = 0;
    uint32_t ignored_sources_ = 0;
};

}  // namespace mag
