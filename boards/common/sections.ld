/* Output sections shared by the boards; each board's script defines the memory regions FLASH
   and RAM, the region for the stack (STACK_REGION alias) and __stack_size, then includes this. */
ENTRY(dc_reset_handler)

SECTIONS
{
    .isr_vector : ALIGN(4)
    {
        KEEP(*(.isr_vector))
    } > FLASH

    .text : ALIGN(4)
    {
        *(.text .text.*)
        *(.rodata .rodata.*)
        . = ALIGN(4);
    } > FLASH

    /* Static constructors, run by dc_reset_handler. */
    .init_array : ALIGN(4)
    {
        __preinit_array_start = .;
        KEEP(*(.preinit_array*))
        __preinit_array_end = .;
        __init_array_start = .;
        KEEP(*(SORT(.init_array.*)))
        KEEP(*(.init_array*))
        __init_array_end = .;
    } > FLASH

    /* The image never unwinds, throws or exits: unwind and exception tables, and destructors
       of static objects, are dropped, so nothing can reference the C++ personality routines. */
    /DISCARD/ :
    {
        *(.ARM.exidx*) *(.ARM.extab*) *(.eh_frame*) *(.gcc_except_table*)
        *(.fini_array*) *(.init) *(.fini)
    }

    .data : ALIGN(4)
    {
        _sdata = .;
        *(.data .data.*)
        . = ALIGN(4);
        _edata = .;
    } > RAM AT > FLASH
    _sidata = LOADADDR(.data);

    .bss (NOLOAD) : ALIGN(4)
    {
        _sbss = .;
        *(.bss .bss.*)
        *(COMMON)
        . = ALIGN(4);
        _ebss = .;
    } > RAM

    /* Not zeroed at reset: RAM that keeps its contents across a warm reset (QEMU keeps RAM
       on system reset too), for the QEMU board's parameter store. Its users check a magic. */
    .noinit (NOLOAD) : ALIGN(4)
    {
        *(.noinit .noinit.*)
        . = ALIGN(4);
    } > RAM

    /* The main stack, full-descending from _estack. Sized statically so the RAM report counts
       it, and painted at reset for the high-water mark. */
    .stack (NOLOAD) : ALIGN(8)
    {
        _sstack = .;
        . += __stack_size;
        . = ALIGN(8);
        _estack = .;
    } > STACK_REGION

    /* Nothing may use a heap: there is none, and no _sbrk, so malloc cannot link. */
    /DISCARD/ : { *(.heap*) }

    .ARM.attributes 0 : { KEEP(*(.ARM.attributes)) }
}
