#pragma once
#include <cstdint>

#include "boards/common/watchdog.hpp"

namespace mps2 {

// The CMSDK APB watchdog of the AN386 at 0x40008000 (ARM DDI0479C 3.9; QEMU models it). Its
// counter runs at SYSCLK from LOAD down to zero: the first time it raises its interrupt (the
// NMI on this board) and reloads, the second time, the interrupt still pending, it resets the
// board. Feeding clears the interrupt, which reloads the counter. So a timeout of T arms LOAD
// for T/2: the NMI at T/2 notes the cause, the reset follows at T.
class CmsdkWatchdog : public boards::Watchdog {
public:
    static constexpr uint32_t kBase = 0x40008000;

    explicit CmsdkWatchdog(uint32_t clock_hz) : clock_hz_(clock_hz) {}
    void start(uint32_t timeout_ms) override;
    void feed() override;

    // LOAD for a timeout (two counts of it make the reset).
    static constexpr uint32_t load_for(uint32_t clock_hz, uint32_t timeout_ms) {
        return static_cast<uint32_t>(static_cast<uint64_t>(clock_hz) * timeout_ms / 2000u);
    }

private:
    uint32_t clock_hz_;
};

}  // namespace mps2
