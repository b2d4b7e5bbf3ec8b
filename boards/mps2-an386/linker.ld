/* MPS2 AN386 memory map (AN386 application note; the same in QEMU's mps2-an386 model):
   ZBT SSRAM1, 4 MiB at 0x00000000, holds code and the vector table, as flash would;
   ZBT SSRAM2/3, 4 MiB at 0x20000000, is the data RAM. */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
REGION_ALIAS("STACK_REGION", RAM);
__stack_size = 10K;  /* high water 5740 B after the whole HIL mission: 56 %, 4.5 KiB to spare */

INCLUDE sections.ld
