#include "boards/mps2-an386/can_link.hpp"

namespace mps2 {

const core::ParamField<CanLinkParams> kCanLinkParams[1] = {
    core::param(&CanLinkParams::link, "CAN_LINK", 0.f, 0.f, 1.f, "",
                "the CAN bus's link: 0 SLCAN on UART1, 1 Ethernet (LAN9118, the HIL's fast link); next start"),
};

}  // namespace mps2
