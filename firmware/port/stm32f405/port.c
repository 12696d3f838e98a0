/* STM32F405 registers: RCC and flash for 168 MHz from HSI, SysTick, USART; semihosting. */
#include "port.h"

#define RCC 0x40023800u
#define RCC_CR (RCC + 0x00u)
#define RCC_PLLCFGR (RCC + 0x04u)
#define RCC_CFGR (RCC + 0x08u)
#define RCC_AHB1ENR (RCC + 0x30u)
#define RCC_APB1ENR (RCC + 0x40u)
#define RCC_APB2ENR (RCC + 0x44u)
#define FLASH_ACR 0x40023C00u
#define GPIOA 0x40020000u

#define SYST_CSR 0xE000E010u
#define SYST_RVR 0xE000E014u
#define SYST_CVR 0xE000E018u

#define USART_SR 0x00u
#define USART_DR 0x04u
#define USART_BRR 0x08u
#define USART_CR1 0x0Cu
#define USART_CR3 0x14u
#define SR_RXNE (1u << 5)
#define SR_TXE (1u << 7)
#define SR_TC (1u << 6)
#define CR1_UE (1u << 13)
#define CR1_TE (1u << 3)
#define CR1_RE (1u << 2)
#define CR1_RXNEIE (1u << 5)
#define NVIC_ISER1 0xE000E104u
#define NVIC_ICER1 0xE000E184u
#define USART1_BIT (1u << (PFCW_USART1_IRQ - 32u))

static volatile uint32_t ms_ticks;

/* Waits are bounded: QEMU models no RCC (its registers read 0) and a board with a dead oscillator must still
 * come up, on the 16 MHz HSI, rather than hang. */
static int wait_set(uint32_t reg, uint32_t mask)
{
    for (uint32_t i = 0; i < 100000u; i++) {
        if ((PFCW_REG(reg) & mask) == mask) {
            return 1;
        }
    }
    return 0;
}

void pfcw_port_clock_init(void)
{
    /* PLL from HSI 16 MHz: /16 x 336 /2 = 168 MHz core, /7 = 48 MHz; APB1 /4 = 42 MHz, APB2 /2 = 84 MHz */
    PFCW_REG(FLASH_ACR) = (1u << 8) | (1u << 9) | (1u << 10) | 5u; /* prefetch, I and D cache, 5 wait states */
    PFCW_REG(RCC_PLLCFGR) = 16u | (336u << 6) | (0u << 16) | (0u << 22) | (7u << 24);
    PFCW_REG(RCC_CFGR) = (5u << 10) | (4u << 13); /* PPRE1 /4, PPRE2 /2 */
    PFCW_REG(RCC_CR) |= (1u << 24);                /* PLLON */
    if (wait_set(RCC_CR, 1u << 25)) {              /* PLLRDY */
        PFCW_REG(RCC_CFGR) = (PFCW_REG(RCC_CFGR) & ~3u) | 2u; /* SYSCLK = PLL */
        (void)wait_set(RCC_CFGR, 2u << 2);
    }
    PFCW_REG(RCC_AHB1ENR) |= 1u;        /* GPIOA */
    PFCW_REG(RCC_APB2ENR) |= (1u << 4); /* USART1 */
    PFCW_REG(RCC_APB1ENR) |= (1u << 17); /* USART2 */
    /* PA2/PA3 (USART2) and PA9/PA10 (USART1) as alternate function 7 */
    uint32_t moder = PFCW_REG(GPIOA + 0x00u);
    moder &= ~((3u << 4) | (3u << 6) | (3u << 18) | (3u << 20));
    moder |= (2u << 4) | (2u << 6) | (2u << 18) | (2u << 20);
    PFCW_REG(GPIOA + 0x00u) = moder;
    PFCW_REG(GPIOA + 0x20u) = (PFCW_REG(GPIOA + 0x20u) & ~((0xFu << 8) | (0xFu << 12))) | (7u << 8) | (7u << 12);
    PFCW_REG(GPIOA + 0x24u) = (PFCW_REG(GPIOA + 0x24u) & ~((0xFu << 4) | (0xFu << 8))) | (7u << 4) | (7u << 8);
}

void pfcw_systick_init(void)
{
    PFCW_REG(SYST_RVR) = PFCW_CYCLES_PER_MS - 1u;
    PFCW_REG(SYST_CVR) = 0;
    PFCW_REG(SYST_CSR) = 7u; /* processor clock, interrupt, enable */
}

void pfcw_systick_handler(void)
{
    ms_ticks++;
}

uint32_t pfcw_port_ms(void)
{
    return ms_ticks;
}

uint32_t pfcw_port_cycles(void)
{
    /* the ms count and the down-counter read as a pair: re-read when a tick came in between */
    uint32_t ms;
    uint32_t val;
    do {
        ms = ms_ticks;
        val = PFCW_REG(SYST_CVR);
    } while (ms != ms_ticks);
    return ms * PFCW_CYCLES_PER_MS + (PFCW_CYCLES_PER_MS - 1u - val);
}

void pfcw_usart_init(uint32_t base, uint32_t pclk_hz, uint32_t baud)
{
    PFCW_REG(base + USART_CR1) = 0;
    PFCW_REG(base + USART_BRR) = (pclk_hz + baud / 2u) / baud; /* 16x oversampling: mantissa.fraction */
    PFCW_REG(base + USART_CR1) = CR1_UE | CR1_TE | CR1_RE;
}

/* USART1 receives by interrupt into a 256-byte ring (uint8_t indices wrap with it): the main loop is busy
 * with a frame for milliseconds, longer than a byte time, and sleeps (WFI) while the ring is empty. When the
 * ring is full the handler leaves the byte in DR and masks the interrupt in the NVIC (QEMU's USART model does
 * not lower its line when RXNEIE is cleared): with RTS flow control (CR3 RTSE) the sender waits, nothing is
 * lost; pfcw_rx_take unmasks it again and the waiting byte raises it at once. (Polling instead would lose bytes on a
 * board, and in QEMU it cost twice the host CPU a byte: the spinning vCPU contends with QEMU's I/O thread.) */
#define CR3_RTSE (1u << 8)
volatile uint8_t pfcw_rx_ring[256];
volatile uint8_t pfcw_rx_head;
uint8_t pfcw_rx_tail;
static volatile uint8_t rx_held;

void pfcw_usart1_handler(void)
{
    if (!(PFCW_REG(PFCW_USART1 + USART_SR) & SR_RXNE)) { /* not a byte (QEMU's model raises the line on */
        return;                                          /* sending too): DR would give the last one again */
    }
    const uint8_t h = pfcw_rx_head;
    if ((uint8_t)(h + 1u) == pfcw_rx_tail) {
        PFCW_REG(NVIC_ICER1) = USART1_BIT;
        rx_held = 1;
        return;
    }
    pfcw_rx_ring[h] = (uint8_t)PFCW_REG(PFCW_USART1 + USART_DR); /* reading DR clears RXNE */
    pfcw_rx_head = (uint8_t)(h + 1u);
}

uint8_t pfcw_rx_take(void)
{
    const uint8_t b = pfcw_rx_ring[pfcw_rx_tail++];
    if (rx_held) {
        rx_held = 0;
        PFCW_REG(NVIC_ISER1) = USART1_BIT;
    }
    return b;
}

void pfcw_rx_irq(int on)
{
    PFCW_REG(on ? NVIC_ISER1 : NVIC_ICER1) = USART1_BIT; /* on with the ring full: the handler masks it again */
}

void pfcw_rx_start(void)
{
    PFCW_REG(PFCW_USART1 + USART_CR3) |= CR3_RTSE;
    PFCW_REG(PFCW_USART1 + USART_CR1) |= CR1_RXNEIE;
    PFCW_REG(NVIC_ISER1) = USART1_BIT;
}

void pfcw_rx_wait(void)
{
    /* with interrupts masked a byte between the test and WFI still ends the WFI (it is pending) */
    __asm volatile("cpsid i" ::: "memory");
    if (pfcw_rx_tail == pfcw_rx_head) {
        __asm volatile("wfi" ::: "memory");
    }
    __asm volatile("cpsie i" ::: "memory");
}

void pfcw_usart_write(uint32_t base, const uint8_t *p, uint32_t n)
{
    for (uint32_t i = 0; i < n; i++) {
        while (!(PFCW_REG(base + USART_SR) & SR_TXE)) {
        }
        PFCW_REG(base + USART_DR) = p[i];
    }
    while (!(PFCW_REG(base + USART_SR) & SR_TC)) {
    }
}

void pfcw_port_exit(uint32_t code)
{
#ifndef PFCW_NO_SEMIHOSTING
    /* SYS_EXIT_EXTENDED (0x20): r1 -> {ADP_Stopped_ApplicationExit, code} */
    volatile uint32_t block[2] = {0x20026u, code};
    register uint32_t r0 __asm("r0") = 0x20u;
    register volatile uint32_t *r1 __asm("r1") = block;
    __asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
#else
    (void)code;
#endif
    for (;;) {
    }
}
