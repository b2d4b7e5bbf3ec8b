#pragma once
#include <cstdint>

#include "boards/common/watchdog.hpp"

namespace fmuv3 {

// The STM32F4's independent watchdog (RM0090 21): clocked by the 32 kHz LSI, so it keeps
// running whatever the main clock does; once started it cannot be stopped. A reset by it
// sets IWDGRSTF in RCC_CSR, which the next boot reads as the cause.
class Iwdg : public boards::Watchdog {
public:
    static constexpr uint32_t kLsiHz = 32000;
    static constexpr uint32_t kPrescaler = 32;  // PR = 3: 1 kHz, 1 ms a count
    static constexpr uint32_t kMaxReload = 0x0FFF;

    void start(uint32_t timeout_ms) override;
    void feed() override;

    // The reload value for a timeout at kPrescaler (clamped to the 12-bit counter: 4.095 s).
    static constexpr uint32_t reload_for(uint32_t timeout_ms) {
        const uint32_t counts = static_cast<uint32_t>(static_cast<uint64_t>(timeout_ms) * kLsiHz / kPrescaler / 1000u);
        return counts == 0 ? 1u : (counts > kMaxReload ? kMaxReload : counts);
    }
    // True once if the last reset was the watchdog's (the flag is cleared for the next boot).
    static bool take_reset_flag();
};

}  // namespace fmuv3
