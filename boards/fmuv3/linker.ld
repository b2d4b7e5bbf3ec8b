/* STM32F427VI (Pixhawk FMUv3 class): 2 MiB flash in two banks at 0x08000000, 192 KiB SRAM
   (SRAM1 112 KiB + SRAM2 16 KiB + SRAM3 64 KiB, contiguous) at 0x20000000, 64 KiB core-coupled
   RAM at 0x10000000 (CPU only, no DMA: it holds the main stack).
   The last two 128 KiB sectors of bank 2 (22 and 23) are the parameter store, one copy each,
   and stay out of the image. */
MEMORY
{
    FLASH  (rx)  : ORIGIN = 0x08000000, LENGTH = 2048K - 256K
    PARAMS (r)   : ORIGIN = 0x081C0000, LENGTH = 256K
    RAM    (rwx) : ORIGIN = 0x20000000, LENGTH = 192K
    CCM    (rw)  : ORIGIN = 0x10000000, LENGTH = 64K
}
REGION_ALIAS("STACK_REGION", CCM);
__stack_size = 10K;  /* high water 5740 B after the whole HIL mission: 56 %, 4.5 KiB to spare */

INCLUDE sections.ld
