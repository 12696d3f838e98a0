/* The app as a host filter: link bytes from a file (or stdin) in chunks, at a local clock of 1 ms per chunk
 * (or per --ms-per-chunk); HMI bytes to stdout, replies to the file named by --replies, counters to stderr as
 * one JSON line. What tests/test_fw_link.py's fuzz run drives under ASan + UBSan. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pfcw_app.h"

static pfcw_app_t app;
static uint8_t chunk[4096];
static uint8_t out[PFCW_HMI_OUT_BYTES];

static void drain(FILE *replies)
{
    uint32_t n = pfcw_app_hmi_drain(&app, out, sizeof(out));
    fwrite(out, 1, n, stdout);
    n = pfcw_app_tx_drain(&app, out, sizeof(out));
    if (replies) {
        fwrite(out, 1, n, replies);
    }
}

int main(int argc, char **argv)
{
    const char *in_path = NULL;
    const char *replies_path = NULL;
    unsigned long step = 1;
    unsigned long chunk_bytes = 512;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--replies") && i + 1 < argc) {
            replies_path = argv[++i];
        } else if (!strcmp(argv[i], "--ms-per-chunk") && i + 1 < argc) {
            step = strtoul(argv[++i], NULL, 10);
        } else if (!strcmp(argv[i], "--chunk") && i + 1 < argc) {
            chunk_bytes = strtoul(argv[++i], NULL, 10);
            chunk_bytes = chunk_bytes < 1 ? 1 : (chunk_bytes > sizeof(chunk) ? sizeof(chunk) : chunk_bytes);
        } else {
            in_path = argv[i];
        }
    }
    FILE *in = in_path ? fopen(in_path, "rb") : stdin;
    FILE *replies = replies_path ? fopen(replies_path, "wb") : NULL;
    if (!in || (replies_path && !replies)) {
        fprintf(stderr, "pfcw_host: cannot open %s\n", !in ? in_path : replies_path);
        return 2;
    }
    pfcw_app_init(&app, (uint8_t)PFCW_HMI_PROFILE_PAPER, NULL);
    drain(replies);
    uint32_t now = 0;
    size_t n;
    int stopped = 0;
    while (!stopped && (n = fread(chunk, 1, chunk_bytes, in)) > 0) {
        uint32_t pos = 0;
        while (pos < n && !stopped) {
            uint32_t used = 0;
            stopped = pfcw_app_rx(&app, chunk + pos, (uint32_t)n - pos, now, &used) == PFCW_APP_EVENT_STOP;
            pos += used;
            drain(replies);
        }
        now += (uint32_t)step;
        (void)pfcw_app_tick(&app, now);
        drain(replies);
    }
    pfcw_app_counters_t c;
    pfcw_link_counters_t l;
    pfcw_app_get_counters(&app, &c, &l);
    fprintf(stderr,
            "{\"frames\": %u, \"records_ok\": %u, \"records_bad\": %u, \"rois_ok\": %u, \"rois_rejected\": %u, "
            "\"rois_dropped\": %u, \"watchdog_trips\": %u, \"hmi_dropped\": %u, \"bytes_in\": %u, "
            "\"frames_ok\": %u, \"errors\": %u, \"idle\": %u, \"seq_gaps\": %u, \"selftest\": %u, \"stopped\": %d}\n",
            c.frames, c.records_ok, c.records_bad, c.rois_ok, c.rois_rejected, c.rois_dropped, c.watchdog_trips,
            c.hmi_dropped, l.bytes_in, l.frames_ok, l.errors, l.idle, l.seq_gaps, app.selftest, stopped);
    if (in != stdin) {
        fclose(in);
    }
    if (replies) {
        fclose(replies);
    }
    return app.selftest ? 1 : 0;
}
