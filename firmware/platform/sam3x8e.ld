/* Atmel SAM3X8E (Arduino Due): 512 KiB flash at 0x80000; SRAM0+SRAM1 contiguous through the
   0x20070000 mirror, 96 KiB.
   The sections are cortex_m_sections.ld's with one difference: the sample loop (main_loop.cpp:
   the controller step, reference and handler; main_pil.cpp: the PIL session) and the soft-float and libm routines it calls run
   from SRAM (.ramfunc, copied by Reset_Handler): zero wait states instead of the flash's 4
   (docs/embedded.md, cycle estimate). Keep the two files' other sections in step. */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x00080000, LENGTH = 512K
  RAM (rwx)  : ORIGIN = 0x20070000, LENGTH = 96K
}
_min_stack = 8K;
ENTRY(Reset_Handler)
_estack = ORIGIN(RAM) + LENGTH(RAM);

SECTIONS
{
  .isr_vector : { . = ALIGN(256); _svectors = .; KEEP(*(.isr_vector)) } > FLASH
  .text : {
    EXCLUDE_FILE(*main_loop.cpp.obj *main_pil.cpp.obj *libgcc.a:* *libm.a:*) *(.text .text.*)
    *(.rodata .rodata.*) KEEP(*(.init)) KEEP(*(.fini)) . = ALIGN(4);
  } > FLASH
  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx : { __exidx_start = .; *(.ARM.exidx* .gnu.linkonce.armexidx.*) __exidx_end = .; } > FLASH
  .preinit_array : { __preinit_array_start = .; KEEP(*(.preinit_array*)) __preinit_array_end = .; } > FLASH
  .init_array : { __init_array_start = .; KEEP(*(SORT(.init_array.*))) KEEP(*(.init_array*)) __init_array_end = .; } > FLASH
  .fini_array : { KEEP(*(SORT(.fini_array.*))) KEEP(*(.fini_array*)) } > FLASH
  _sidata = LOADADDR(.data);
  .data : { . = ALIGN(4); _sdata = .; *(.data .data.*) . = ALIGN(4); _edata = .; } > RAM AT > FLASH
  _siramfunc = LOADADDR(.ramfunc);
  .ramfunc : {
    . = ALIGN(4); _sramfunc = .;
    *(.ramfunc .ramfunc.*)
    *main_loop.cpp.obj(.text .text.*)
    *main_pil.cpp.obj(.text .text.*)
    *libgcc.a:*(.text .text.*)
    *libm.a:*(.text .text.*)
    . = ALIGN(4); _eramfunc = .;
  } > RAM AT > FLASH
  .bss (NOLOAD) : { . = ALIGN(4); _sbss = .; *(.bss .bss.*) *(COMMON) . = ALIGN(4); _ebss = .; } > RAM
  end = _ebss;
  /* Not initialised at start-up and not loaded: survives a reset (the watchdog-reset marker). */
  .noinit (NOLOAD) : { . = ALIGN(4); *(.noinit .noinit.*) . = ALIGN(4); } > RAM
  .stack_reserve (NOLOAD) : { . = ALIGN(8); . = . + _min_stack; } > RAM
}
ASSERT(_svectors % 256 == 0, "vector table not 256-byte aligned (VTOR)")
