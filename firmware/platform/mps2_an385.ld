/* QEMU mps2-an385: code in SSRAM1 at 0x0 (plays the flash), data in SSRAM2 at 0x20000000. */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 1M
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 256K
}
_min_stack = 16K;
INCLUDE cortex_m_sections.ld
