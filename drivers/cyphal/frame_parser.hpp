#pragma once
#include "drivers/cyphal/errors.hpp"
#include "drivers/cyphal/rx_session.hpp"
#include "hal/can_bus.hpp"

namespace cyphal {

// Decodes identifier and tail byte of a received CAN frame. False (with the reason) for frames
// that cannot be Cyphal/CAN v1.0 at all; out.payload points into frame.data.
bool parse_frame(const hal::CanFrame& frame, RxFrame& out, Error& why);

}  // namespace cyphal
