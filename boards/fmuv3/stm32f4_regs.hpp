#pragma once
#include <cstdint>

// STM32F427 peripheral registers used by this board, from the reference manual RM0090: own
// definitions of the few we touch, no vendor headers.
namespace stm32 {

inline volatile uint32_t& reg(uint32_t address) { return *reinterpret_cast<volatile uint32_t*>(address); }

// Reset and clock control (RM0090 7.3).
namespace rcc {
constexpr uint32_t kBase = 0x40023800;
constexpr uint32_t kCr = kBase + 0x00;
constexpr uint32_t kPllcfgr = kBase + 0x04;
constexpr uint32_t kCfgr = kBase + 0x08;
constexpr uint32_t kAhb1enr = kBase + 0x30;
constexpr uint32_t kApb1enr = kBase + 0x40;
constexpr uint32_t kApb1rstr = kBase + 0x20;

constexpr uint32_t kCrHsion = 1u << 0;
constexpr uint32_t kCrHsirdy = 1u << 1;
constexpr uint32_t kCrHseon = 1u << 16;
constexpr uint32_t kCrHserdy = 1u << 17;
constexpr uint32_t kCrPllon = 1u << 24;
constexpr uint32_t kCrPllrdy = 1u << 25;
constexpr uint32_t kPllcfgrSrcHse = 1u << 22;
constexpr uint32_t kCfgrSwMask = 3u << 0;
constexpr uint32_t kCfgrSwPll = 2u << 0;
constexpr uint32_t kCfgrSwsMask = 3u << 2;
constexpr uint32_t kCfgrSwsPll = 2u << 2;
constexpr uint32_t kCfgrPpre1Div4 = 5u << 10;
constexpr uint32_t kCfgrPpre2Div2 = 4u << 13;

constexpr uint32_t kAhb1GpiodEn = 1u << 3;
constexpr uint32_t kAhb1GpioeEn = 1u << 4;
constexpr uint32_t kApb1Usart2En = 1u << 17;
constexpr uint32_t kApb1Can1En = 1u << 25;
constexpr uint32_t kApb1PwrEn = 1u << 28;
constexpr uint32_t kApb1Uart7En = 1u << 30;
}  // namespace rcc

// Power control: regulator scale 1 is needed above 144 MHz (RM0090 5.4.1).
namespace pwr {
constexpr uint32_t kCr = 0x40007000;
constexpr uint32_t kCrVosScale1 = 3u << 14;
}  // namespace pwr

// Embedded flash interface (RM0090 3.9).
namespace flash {
constexpr uint32_t kBase = 0x40023C00;
constexpr uint32_t kAcr = kBase + 0x00;
constexpr uint32_t kKeyr = kBase + 0x04;
constexpr uint32_t kSr = kBase + 0x0C;
constexpr uint32_t kCr = kBase + 0x10;

constexpr uint32_t kAcrLatencyMask = 0xFu;
constexpr uint32_t kAcrPrften = 1u << 8;
constexpr uint32_t kAcrIcen = 1u << 9;
constexpr uint32_t kAcrDcen = 1u << 10;
constexpr uint32_t kAcrDcrst = 1u << 12;

constexpr uint32_t kKey1 = 0x45670123;
constexpr uint32_t kKey2 = 0xCDEF89AB;

constexpr uint32_t kSrEop = 1u << 0;
constexpr uint32_t kSrOperr = 1u << 1;
constexpr uint32_t kSrWrperr = 1u << 4;
constexpr uint32_t kSrPgaerr = 1u << 5;
constexpr uint32_t kSrPgperr = 1u << 6;
constexpr uint32_t kSrPgserr = 1u << 7;
constexpr uint32_t kSrBsy = 1u << 16;
constexpr uint32_t kSrErrors = kSrOperr | kSrWrperr | kSrPgaerr | kSrPgperr | kSrPgserr;

constexpr uint32_t kCrPg = 1u << 0;
constexpr uint32_t kCrSer = 1u << 1;
constexpr uint32_t kCrSnbShift = 3;
constexpr uint32_t kCrSnbMask = 0x1Fu << 3;
constexpr uint32_t kCrPsizeX32 = 2u << 8;
constexpr uint32_t kCrStrt = 1u << 16;
constexpr uint32_t kCrLock = 1u << 31;
}  // namespace flash

// General-purpose I/O (RM0090 8.4).
namespace gpio {
constexpr uint32_t kPortD = 0x40020C00;
constexpr uint32_t kPortE = 0x40021000;
constexpr uint32_t kModer = 0x00;
constexpr uint32_t kOspeedr = 0x08;
constexpr uint32_t kPupdr = 0x0C;
constexpr uint32_t kAfrl = 0x20;
constexpr uint32_t kAfrh = 0x24;

// Routes one pin to an alternate function, high speed, with a pull-up (idle-high UART and CAN
// lines).
inline void set_alternate(uint32_t port, uint32_t pin, uint32_t af) {
    reg(port + kModer) = (reg(port + kModer) & ~(3u << (2 * pin))) | (2u << (2 * pin));
    reg(port + kOspeedr) |= 3u << (2 * pin);
    reg(port + kPupdr) = (reg(port + kPupdr) & ~(3u << (2 * pin))) | (1u << (2 * pin));
    const uint32_t afr = pin < 8 ? kAfrl : kAfrh;
    const uint32_t shift = 4 * (pin % 8);
    reg(port + afr) = (reg(port + afr) & ~(0xFu << shift)) | (af << shift);
}
}  // namespace gpio

// USART / UART (RM0090 30.6).
namespace usart {
constexpr uint32_t kUsart2 = 0x40004400;
constexpr uint32_t kUart7 = 0x40007800;
constexpr uint32_t kSr = 0x00;
constexpr uint32_t kDr = 0x04;
constexpr uint32_t kBrr = 0x08;
constexpr uint32_t kCr1 = 0x0C;
constexpr uint32_t kCr2 = 0x10;
constexpr uint32_t kCr3 = 0x14;

constexpr uint32_t kSrOre = 1u << 3;
constexpr uint32_t kSrRxne = 1u << 5;
constexpr uint32_t kSrTxe = 1u << 7;
constexpr uint32_t kCr1Re = 1u << 2;
constexpr uint32_t kCr1Te = 1u << 3;
constexpr uint32_t kCr1Rxneie = 1u << 5;
constexpr uint32_t kCr1Txeie = 1u << 7;
constexpr uint32_t kCr1Ue = 1u << 13;
}  // namespace usart

// Interrupt numbers (RM0090 table 62).
namespace irq {
constexpr uint32_t kCan1Tx = 19;
constexpr uint32_t kCan1Rx0 = 20;
constexpr uint32_t kCan1Rx1 = 21;
constexpr uint32_t kCan1Sce = 22;
constexpr uint32_t kUsart2 = 38;
constexpr uint32_t kUart7 = 82;
constexpr uint32_t kCount = 91;
}  // namespace irq

}  // namespace stm32
