/* sections.ld - one layout for both boards: vectors first, code and constants in flash, data
 * copied to RAM, bss zeroed, the stack at the top of RAM (painted by startup.c). */
ENTRY(reset_handler)
SECTIONS
{
    .text : {
        KEEP(*(.vectors))
        *(.text*)
        *(.rodata*)
        . = ALIGN(4);
    } > FLASH
    .ARM.exidx : { *(.ARM.exidx*) } > FLASH
    _sidata = LOADADDR(.data);
    .data : {
        _sdata = .;
        *(.data*)
        . = ALIGN(4);
        _edata = .;
    } > RAM AT > FLASH
    .bss (NOLOAD) : {
        _sbss = .;
        *(.bss*)
        *(COMMON)
        . = ALIGN(4);
        _ebss = .;
    } > RAM
    _estack = ORIGIN(RAM) + LENGTH(RAM);
    _sstack = _estack - STACK_SIZE;
    ASSERT(_ebss <= _sstack, "firmware: RAM overflows into the stack")
}
