#pragma once
#include "firmware/core/console.hpp"

namespace boards {

// `reboot`: a system reset through the Armv7-M AIRCR (SYSRESETREQ), as PX4's `reboot`. A
// saved parameter store (flash, or RAM kept across warm resets) is loaded again at boot,
// which is how parameters that take effect at the next start are applied.
core::ConsoleCommand reboot_command();

}  // namespace boards
