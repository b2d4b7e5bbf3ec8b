/* The reset handler, in C because C++ may not call main(). */
#include <stdint.h>

/* Symbols from the board's linker script. */
extern uint32_t _sidata; /* load address of .data in flash */
extern uint32_t _sdata;
extern uint32_t _edata;
extern uint32_t _sbss;
extern uint32_t _ebss;
extern uint32_t _sstack; /* lowest address of the main stack */
extern void (*__preinit_array_start[])(void);
extern void (*__preinit_array_end[])(void);
extern void (*__init_array_start[])(void);
extern void (*__init_array_end[])(void);
int main(void);
void dc_reset_handler(void) __attribute__((noreturn));
void dc_main_returned(void) __attribute__((noreturn));

#define SCB_CPACR (*(volatile uint32_t*)0xE000ED88u)
#define STACK_PAINT 0xA5A5A5A5u /* startup.cpp reads it back for the high-water mark */

void dc_reset_handler(void) {
    /* FPU first: full access to CP10 and CP11, before any code that might use an FP register. */
    SCB_CPACR |= (0xFu << 20);
    __asm volatile("dsb 0xF\n isb 0xF" ::
                       : "memory");

    for (uint32_t *src = &_sidata, *dst = &_sdata; dst < &_edata;) *dst++ = *src++;
    for (uint32_t* dst = &_sbss; dst < &_ebss;) *dst++ = 0;

    /* Paint the unused stack below the current frame. */
    uint32_t* sp;
    __asm volatile("mov %0, sp"
                   : "=r"(sp));
    for (volatile uint32_t* p = &_sstack; p < sp - 16;) *p++ = STACK_PAINT;

    for (void (**f)(void) = __preinit_array_start; f < __preinit_array_end; ++f) (*f)();
    for (void (**f)(void) = __init_array_start; f < __init_array_end; ++f) (*f)();

    main();
    dc_main_returned();
}
