/* QEMU's mps2-an386 (ARM AN386: Cortex-M4F on the MPS2 board). Code runs
   from ZBT SSRAM1 (4 MiB at 0x0), data lives in SSRAM2 (0x20000000).
   FLASH is cut to issue 16's budget of 256 KiB for code and constants, so
   the link fails when the firmware outgrows it. RAM is not: the polyline
   Bug's point memories need a 152 KiB heap on the default scenario
   (136.5 KiB at its peak, the rest fragmentation), so RAM holds a 160 KiB
   heap (mps2/src/heap.rs) and 16 KiB of statics and stack, 80 KiB over
   the 96 KiB budget; `cargo xtask mcu` reports the measured use. The
   recorded scan log is input, not firmware: it goes to the rest of SSRAM1. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 256K
  LOG   : ORIGIN = 0x00040000, LENGTH = 3840K
  RAM   : ORIGIN = 0x20000000, LENGTH = 176K
}

SECTIONS
{
  .scan_log : ALIGN(4)
  {
    KEEP(*(.scan_log .scan_log.*));
  } > LOG
} INSERT AFTER .rodata;
