/* Atmel SAM3X8E (Arduino Due): 512 KiB flash at 0x80000; SRAM0+SRAM1 contiguous through the
   0x20070000 mirror, 96 KiB. */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x00080000, LENGTH = 512K
  RAM (rwx)  : ORIGIN = 0x20070000, LENGTH = 96K
}
_min_stack = 8K;
INCLUDE cortex_m_sections.ld
