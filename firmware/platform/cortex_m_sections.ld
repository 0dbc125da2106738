/* Output sections shared by the Cortex-M3 targets. The including script defines the
   FLASH and RAM regions and _min_stack; the stack grows down from the end of RAM. */
ENTRY(Reset_Handler)
_estack = ORIGIN(RAM) + LENGTH(RAM);

SECTIONS
{
  /* Vector table first, at the start of flash. */
  .isr_vector : { . = ALIGN(128); _svectors = .; KEEP(*(.isr_vector)) } > FLASH

  /* Code and constants. */
  .text : { *(.text .text.*) *(.rodata .rodata.*) KEEP(*(.init)) KEEP(*(.fini)) . = ALIGN(4); } > FLASH

  /* Unwind tables (kept small by -fno-exceptions, but libgcc may bring some). */
  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx : { __exidx_start = .; *(.ARM.exidx* .gnu.linkonce.armexidx.*) __exidx_end = .; } > FLASH

  /* Static constructor tables walked by Reset_Handler. */
  .preinit_array : { __preinit_array_start = .; KEEP(*(.preinit_array*)) __preinit_array_end = .; } > FLASH
  .init_array : { __init_array_start = .; KEEP(*(SORT(.init_array.*))) KEEP(*(.init_array*)) __init_array_end = .; } > FLASH
  .fini_array : { KEEP(*(SORT(.fini_array.*))) KEEP(*(.fini_array*)) } > FLASH

  /* Initialised data: runs from RAM, loaded from flash. */
  _sidata = LOADADDR(.data);
  .data : { . = ALIGN(4); _sdata = .; *(.data .data.*) . = ALIGN(4); _edata = .; } > RAM AT > FLASH

  /* Zero-initialised data. */
  .bss (NOLOAD) : { . = ALIGN(4); _sbss = .; *(.bss .bss.*) *(COMMON) . = ALIGN(4); _ebss = .; } > RAM
  end = _ebss;

  /* Fails the link when data plus the reserved stack do not fit in RAM. */
  .stack_reserve (NOLOAD) : { . = ALIGN(8); . = . + _min_stack; } > RAM
}
