#include "boards/common/startup.hpp"

#include "boards/common/cortex_m.hpp"

// Linker script symbols bounding the main stack.
extern "C" {
extern uint32_t _sstack;
extern uint32_t _estack;
}

namespace boards {

namespace {
constexpr uint32_t kStackPaint = 0xA5A5A5A5u;  // the pattern reset.c paints

void write_hex(const char* label, uint32_t value) {
    char text[24];
    size_t n = 0;
    for (const char* c = label; *c && n < 12; ++c) text[n++] = *c;
    text[n++] = '0';
    text[n++] = 'x';
    for (int shift = 28; shift >= 0; shift -= 4) text[n++] = "0123456789abcdef"[(value >> shift) & 0xF];
    text[n++] = '\r';
    text[n++] = '\n';
    text[n] = '\0';
    panic_write(text);
}
}  // namespace

[[noreturn]] void panic(const char* reason) {
    __asm volatile("cpsid i" ::
                       : "memory");
    panic_write("\r\n*** PANIC: ");
    panic_write(reason);
    panic_write("\r\n");
    write_hex(" CFSR ", cortex_m::reg(cortex_m::kScbCfsr));
    write_hex(" HFSR ", cortex_m::reg(cortex_m::kScbHfsr));
    write_hex(" BFAR ", cortex_m::reg(cortex_m::kScbBfar));
    for (;;) cortex_m::wait_for_interrupt();
}

size_t stack_size_bytes() {
    return static_cast<size_t>(reinterpret_cast<uintptr_t>(&_estack) - reinterpret_cast<uintptr_t>(&_sstack));
}

size_t stack_high_water_bytes() {
    const volatile uint32_t* p = &_sstack;
    while (p < &_estack && *p == kStackPaint) ++p;
    return static_cast<size_t>(reinterpret_cast<uintptr_t>(&_estack) - reinterpret_cast<uintptr_t>(p));
}

}  // namespace boards

extern "C" [[noreturn]] void dc_fault_handler() {
    uint32_t ipsr;
    __asm volatile("mrs %0, ipsr"
                   : "=r"(ipsr));
    const char* what = "unexpected interrupt";
    switch (ipsr & 0x1FF) {
        case 2: what = "NMI"; break;
        case 3: what = "HardFault"; break;
        case 4: what = "MemManage fault"; break;
        case 5: what = "BusFault"; break;
        case 6: what = "UsageFault"; break;
        default: break;
    }
    boards::panic(what);
}

extern "C" [[noreturn]] void dc_main_returned() { boards::panic("main() returned"); }
