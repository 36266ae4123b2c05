/* QEMU's mps2-an386 (ARM AN386: Cortex-M4F on the MPS2 board). Code runs
   from ZBT SSRAM1 (4 MiB at 0x0), data lives in SSRAM2 (0x20000000).
   FLASH is cut to issue 16's budget of 256 KiB for code and constants, so
   the link fails when the firmware outgrows it. RAM is cut to the 96 KiB
   budget too: an 80 KiB heap (mps2/src/heap.rs; polyline Bug's peak on the
   default scenario is about 65 KiB) and 16 KiB of statics and stack. The
   recorded scan log is input, not firmware: it goes to the rest of SSRAM1. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 256K
  LOG   : ORIGIN = 0x00040000, LENGTH = 3840K
  RAM   : ORIGIN = 0x20000000, LENGTH = 96K
}

SECTIONS
{
  .scan_log : ALIGN(4)
  {
    KEEP(*(.scan_log .scan_log.*));
  } > LOG
} INSERT AFTER .rodata;
