/* The STM32F405 main loop: USART1 bytes (FPGA link, received by interrupt into a ring) -> pfcw_app -> USART2
 * (HMI) and USART1 (replies); it sleeps while there is nothing to do. Bytes are gathered into a chunk until a
 * delimiter, CHUNK bytes or 1 ms of quiet, so that the app sees frames in few calls. The app runs with the
 * receive interrupt masked, so that its cycle counts (FRAME_ACK, SysTick) are its own work, not the next bytes'
 * interrupts; a byte waits in the USART meanwhile (RTS holds the sender, for at most a frame's work). */
#include "pfcw_app.h"
#include "port.h"

#define CHUNK 256u
#define BAUD 115200u
/* the HMI and reply bytes go out in pieces: a copy of the whole HMI buffer (2 KB) would break the RAM budget,
 * and the blocking USART write is the bottleneck, not the app's memmove of what is left */
#define OUT_PIECE 64u

static pfcw_app_t app;
static uint8_t chunk[CHUNK];
static uint8_t out[OUT_PIECE];

static void drain(void)
{
    uint32_t n;
    while ((n = pfcw_app_hmi_drain(&app, out, sizeof(out))) > 0) {
        pfcw_usart_write(PFCW_USART2, out, n);
    }
    while ((n = pfcw_app_tx_drain(&app, out, sizeof(out))) > 0) {
        pfcw_usart_write(PFCW_USART1, out, n);
    }
}

static int flush(uint32_t n)
{
    uint32_t pos = 0;
    while (pos < n) {
        uint32_t used = 0;
        pfcw_rx_irq(0);
        pfcw_app_event_t ev = pfcw_app_rx(&app, chunk + pos, n - pos, pfcw_port_ms(), &used);
        pfcw_rx_irq(1);
        pos += used;
        drain();
        if (ev == PFCW_APP_EVENT_STOP) {
            return 1;
        }
#ifdef PFCW_PORT_TEST_RX_STALL_MS
        /* test builds only (tests/test_fw_qemu.py): an app this slow a chunk lets the receive ring fill up */
        for (uint32_t t0 = pfcw_port_ms(); pfcw_port_ms() - t0 < PFCW_PORT_TEST_RX_STALL_MS;) {
        }
#endif
    }
    return 0;
}

int main(void)
{
    pfcw_port_clock_init();
    pfcw_systick_init();
    pfcw_usart_init(PFCW_USART1, 84000000u, BAUD);
    pfcw_usart_init(PFCW_USART2, 42000000u, BAUD);
    pfcw_app_init(&app, (uint8_t)PFCW_HMI_PROFILE_PAPER, pfcw_port_cycles);
    pfcw_rx_start();
    drain(); /* READY: the receiver is on, the host may send */

    uint32_t n = 0;
    uint32_t last_rx = pfcw_port_ms();
    uint32_t last_tick = last_rx - 1u;
    int flushed = 0;
    for (;;) {
        if (pfcw_rx_tail != pfcw_rx_head) {
            const uint8_t b = pfcw_rx_take();
            chunk[n++] = b;
            last_rx = pfcw_port_ms();
            if (b == 0x00u || n == CHUNK) {
                if (flush(n)) {
                    break;
                }
                n = 0;
                flushed = 1;
            }
            continue;
        }
        if (n && pfcw_port_ms() - last_rx >= 1u) {
            if (flush(n)) {
                break;
            }
            n = 0;
            flushed = 1;
        }
        /* a tick after each flush (a TICK message moves the app's clock) and otherwise once per ms (the timers'
         * resolution): the idle loop stays out of the app's cycle counts */
        uint32_t now = pfcw_port_ms();
        if (now != last_tick || flushed) {
            last_tick = now;
            flushed = 0;
            pfcw_rx_irq(0);
            const pfcw_app_event_t ev = pfcw_app_tick(&app, now);
            pfcw_rx_irq(1);
            if (ev == PFCW_APP_EVENT_FRAME) {
                drain();
            }
        }
        pfcw_rx_wait(); /* the next byte or the next SysTick */
    }
    pfcw_port_exit(app.selftest);
}
