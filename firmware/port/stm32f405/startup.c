/* Cortex-M4F start-up for the STM32F405: vector table, reset handler (copy .data, zero .bss, FPU on, main),
 * fault handlers that end a QEMU run with a distinct semihosting exit code. */
#include <stdint.h>

#include "port.h"

extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
int main(void);

void pfcw_reset_handler(void);
void pfcw_default_handler(void);
void pfcw_hardfault_handler(void);

void pfcw_reset_handler(void)
{
    for (uint32_t *src = &_sidata, *dst = &_sdata; dst < &_edata;) {
        *dst++ = *src++;
    }
    for (uint32_t *dst = &_sbss; dst < &_ebss;) {
        *dst++ = 0;
    }
    /* CP10/CP11 full access: the hard-float ABI may save FP registers even in integer code's callers */
    PFCW_REG(0xE000ED88u) |= (0xFu << 20);
    __asm volatile("dsb\n isb" ::: "memory");
    /* no __libc_init_array: C11 code has no constructors (the linker script asserts the init arrays empty) */
    (void)main();
    pfcw_port_exit(PFCW_PORT_EXIT_MAIN_RETURNED);
}

void pfcw_default_handler(void)
{
    pfcw_port_exit(PFCW_PORT_EXIT_UNEXPECTED_IRQ);
}

void pfcw_hardfault_handler(void)
{
    pfcw_port_exit(PFCW_PORT_EXIT_HARDFAULT);
}

typedef void (*vector_t)(void);

/* 16 system exceptions and the 82 interrupts of the STM32F405; SysTick and USART1 are used */
__attribute__((section(".isr_vector"), used)) static const vector_t vectors[16 + 82] = {
    [0] = (vector_t)(uintptr_t)&_estack,
    [1] = pfcw_reset_handler,
    [2] = pfcw_default_handler,   /* NMI */
    [3] = pfcw_hardfault_handler, /* HardFault */
    [4] = pfcw_hardfault_handler, /* MemManage */
    [5] = pfcw_hardfault_handler, /* BusFault */
    [6] = pfcw_hardfault_handler, /* UsageFault (division by zero is not enabled as a fault) */
    [11] = pfcw_default_handler,  /* SVCall */
    [12] = pfcw_default_handler,  /* DebugMon */
    [14] = pfcw_default_handler,  /* PendSV */
    [15] = pfcw_systick_handler,
    [16 ... 16 + PFCW_USART1_IRQ - 1] = pfcw_default_handler,
    [16 + PFCW_USART1_IRQ] = pfcw_usart1_handler,
    [16 + PFCW_USART1_IRQ + 1 ... 97] = pfcw_default_handler,
};
