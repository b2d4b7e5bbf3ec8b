#pragma once
#include "firmware/core/param_set.hpp"

namespace mps2 {

// CAN_LINK: which of the board's links carries the CAN bus, read at start like the CAN port
// parameters. 0: SLCAN lines on UART1 (what a user's SLCAN adapter or candump connects to);
// 1: CAN frames in Ethernet packets on the LAN9118 (drivers/ethcan: dronecourse-hil's fast link).
struct CanLinkParams {
    core::IntParam link;
};
extern const core::ParamField<CanLinkParams> kCanLinkParams[1];

class CanLinkSetting {
public:
    static constexpr int kSlcan = 0;
    static constexpr int kEthernet = 1;
    bool add(core::ParamRegistry& registry) { return binding_.add(registry, kCanLinkParams, p_); }
    bool ethernet() const { return binding_.get(p_.link) == kEthernet; }

private:
    core::ParamBinding binding_;
    CanLinkParams p_;
};

}  // namespace mps2
