/* The STM32F405 port: registers by address (no vendor SDK), clocks, SysTick time, USART1 (FPGA link) and
 * USART2 (HMI), semihosting exit for QEMU runs. */
#ifndef PFCW_PORT_H
#define PFCW_PORT_H

#include <stdint.h>

#define PFCW_REG(addr) (*(volatile uint32_t *)(uintptr_t)(addr))

#define PFCW_CORE_HZ 168000000u
#define PFCW_CYCLES_PER_MS (PFCW_CORE_HZ / 1000u)

/* semihosting exit codes beyond the self-test bits (app_selftest < 0x20) */
#define PFCW_PORT_EXIT_MAIN_RETURNED 0x41
#define PFCW_PORT_EXIT_UNEXPECTED_IRQ 0x42
#define PFCW_PORT_EXIT_HARDFAULT 0x43

#define PFCW_USART1 0x40011000u /* APB2 */
#define PFCW_USART2 0x40004400u /* APB1 */

void pfcw_port_clock_init(void);
void pfcw_systick_init(void);
void pfcw_systick_handler(void);
uint32_t pfcw_port_ms(void);
uint32_t pfcw_port_cycles(void);

void pfcw_usart_init(uint32_t base, uint32_t pclk_hz, uint32_t baud);
#define PFCW_USART1_IRQ 37u

/* USART1 receive ring, filled by pfcw_usart1_handler: bytes pfcw_rx_tail .. pfcw_rx_head - 1 (mod 256) */
extern volatile uint8_t pfcw_rx_ring[256];
extern volatile uint8_t pfcw_rx_head;
extern uint8_t pfcw_rx_tail;
void pfcw_usart1_handler(void);
uint8_t pfcw_rx_take(void);               /* the oldest byte; only when pfcw_rx_tail != pfcw_rx_head */
void pfcw_rx_start(void);                 /* RTS flow control and the RXNE interrupt on */
void pfcw_rx_irq(int on);                 /* unmask / mask the receive interrupt in the NVIC */
void pfcw_rx_wait(void);                  /* sleep until an interrupt unless the ring has bytes */
void pfcw_usart_write(uint32_t base, const uint8_t *p, uint32_t n);

/* SYS_EXIT_EXTENDED: QEMU (-semihosting-config enable=on) exits with this code; on a board without a
 * debugger attached the BKPT would fault, so the board build (PFCW_NO_SEMIHOSTING) spins instead. */
__attribute__((noreturn)) void pfcw_port_exit(uint32_t code);

#endif /* PFCW_PORT_H */
