#pragma once
#include <cstdint>

namespace fmuv3 {

// The FMUv3 clock tree: a 24 MHz crystal (HSE) into the PLL, 168 MHz core, APB1 42 MHz (UART7,
// bxCAN), APB2 84 MHz, 48 MHz for USB. If the crystal does not start, the same PLL ratios run
// from the 16 MHz internal oscillator (HSI) instead, so the frequencies do not change.
struct PllConfig {
    uint32_t input_hz;
    uint32_t m, n, p, q;
    constexpr uint32_t vco_in_hz() const { return input_hz / m; }
    constexpr uint32_t vco_hz() const { return vco_in_hz() * n; }
    constexpr uint32_t sysclk_hz() const { return vco_hz() / p; }
    constexpr uint32_t usb_hz() const { return vco_hz() / q; }
};

constexpr uint32_t kHseHz = 24000000;
constexpr uint32_t kHsiHz = 16000000;
constexpr PllConfig kPllFromHse{kHseHz, 24, 336, 2, 7};
constexpr PllConfig kPllFromHsi{kHsiHz, 16, 336, 2, 7};

constexpr uint32_t kSysclkHz = 168000000;
constexpr uint32_t kApb1Hz = kSysclkHz / 4;
constexpr uint32_t kApb2Hz = kSysclkHz / 2;

// RM0090 6.3.2: VCO input 1-2 MHz, VCO output 100-432 MHz, USB exactly 48 MHz; APB1 at most
// 45 MHz and APB2 90 MHz.
static_assert(kPllFromHse.vco_in_hz() >= 1000000 && kPllFromHse.vco_in_hz() <= 2000000, "VCO input");
static_assert(kPllFromHse.vco_hz() >= 100000000 && kPllFromHse.vco_hz() <= 432000000, "VCO output");
static_assert(kPllFromHse.sysclk_hz() == kSysclkHz && kPllFromHsi.sysclk_hz() == kSysclkHz, "core clock");
static_assert(kPllFromHse.usb_hz() == 48000000 && kPllFromHsi.usb_hz() == 48000000, "USB clock");
static_assert(kApb1Hz <= 45000000 && kApb2Hz <= 90000000, "APB limits");

struct ClockTreeStatus {
    bool crystal = false;      // false: the PLL runs from HSI
    bool pll_running = false;  // false: the core stayed on HSI at 16 MHz and every rate is wrong
};

// Sets up regulator, flash wait states, PLL and bus prescalers and switches the core to the
// PLL. Every wait is bounded, so a dead oscillator is reported instead of hanging the boot.
ClockTreeStatus configure_clock_tree();

}  // namespace fmuv3
