/* pl_csim: the C-simulation executable. Reads a raw RGB frame, a register image and the locator state,
 * runs the HLS top and writes every stage tap and records.bin under the names golden/vectors.py uses.
 *
 *   pl_csim --rgb input.rgb --size WxH --regs regs.txt [--state reset|FRAME:MEAN] --out DIR
 *
 * regs.txt: the register image, one 32-bit word per register in address order (decimal or 0x hex,
 * separated by white space; '#' starts a comment). --state: the state before the frame, "reset" (default)
 * or FRAME:MEAN with MEAN = none or 0..255; the state after it goes to DIR/state.txt in the same form, the
 * frame monitor's status to DIR/monitor.txt (the MONITOR and SIGNATURE register words, hex).
 * Exit status: 0 done, 1 bad input data (file size, registers), 2 bad usage. */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "pl_sim.h"
#include "pl_top.h"

#define MAX_REG_TOKENS 64u

__attribute__((format(printf, 2, 3))) static int fail(int code, const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "pl_csim: error: ");
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, "\n");
    va_end(ap);
    return code;
}

static int usage(const char *why) {
    fprintf(stderr, "pl_csim: error: %s\nusage: pl_csim --rgb FILE --size WxH --regs FILE "
                    "[--state reset|FRAME:MEAN] --out DIR\n", why);
    return 2;
}

static uint8_t *read_file(const char *path, size_t *size) {
    FILE *f = fopen(path, "rb");
    if (!f) return 0;
    if (fseek(f, 0, SEEK_END) != 0) {
        fclose(f);
        return 0;
    }
    long n = ftell(f);
    rewind(f);
    uint8_t *buf = n >= 0 ? malloc((size_t)n + 1u) : 0;
    if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) {
        free(buf);
        buf = 0;
    }
    fclose(f);
    if (buf) {
        buf[n] = 0;
        *size = (size_t)n;
    }
    return buf;
}

/* strict unsigned parse: the whole token, base 10 or 0x, at most `max` */
static int parse_u32(const char *s, unsigned long max, uint32_t *out) {
    if (!*s || *s == '-' || *s == '+') return 0;
    char *end;
    errno = 0;
    unsigned long long v = strtoull(s, &end, 0);
    if (errno || *end || v > max) return 0;
    *out = (uint32_t)v;
    return 1;
}

static int read_regs(const char *path, uint32_t *words, uint32_t *count, char *why, size_t cap) {
    size_t n;
    char *text = (char *)read_file(path, &n);
    if (!text) {
        snprintf(why, cap, "cannot read register file %s", path);
        return 0;
    }
    *count = 0;
    char *p = text;
    while (*p) {
        if (*p == '#') {
            while (*p && *p != '\n') p++;
            continue;
        }
        if (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n' || *p == ',') {
            p++;
            continue;
        }
        char *start = p;
        while (*p && *p != ' ' && *p != '\t' && *p != '\r' && *p != '\n' && *p != ',' && *p != '#') p++;
        char saved = *p;
        *p = 0;
        uint32_t v;
        if (!parse_u32(start, 0xFFFFFFFFul, &v)) {
            snprintf(why, cap, "register file %s: word %u '%.20s' is not a 32-bit unsigned integer", path,
                     *count, start);
            free(text);
            return 0;
        }
        if (*count >= MAX_REG_TOKENS) {
            snprintf(why, cap, "register file %s: more than %u words", path, MAX_REG_TOKENS);
            free(text);
            return 0;
        }
        words[(*count)++] = v;
        *p = saved;
    }
    free(text);
    return 1;
}

static int parse_state(const char *s, uint32_t *frame, int32_t *prev) {
    if (strcmp(s, "reset") == 0) {
        *frame = 0;
        *prev = -1;
        return 1;
    }
    char buf[64];
    if (strlen(s) >= sizeof buf) return 0;
    strcpy(buf, s);
    char *colon = strchr(buf, ':');
    if (!colon) return 0;
    *colon = 0;
    uint32_t m;
    if (!parse_u32(buf, 0xFFFFFFFFul, frame)) return 0;
    if (strcmp(colon + 1, "none") == 0) {
        *prev = -1;
        return 1;
    }
    if (!parse_u32(colon + 1, 255ul, &m)) return 0;
    *prev = (int32_t)m;
    return 1;
}

static int write_file(const char *dir, const char *name, const char *head, const uint8_t *body, size_t n) {
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "wb");
    if (!f) return 0;
    int ok = fwrite(head, 1, strlen(head), f) == strlen(head) && fwrite(body, 1, n, f) == n;
    return fclose(f) == 0 && ok;
}

/* binary PGM (P5) or PBM (P4: rows of ceil(W/8) bytes, MSB first, 1 = set), as golden/vectors.py writes */
static int write_tap(const char *dir, uint32_t tap, const uint8_t *plane, uint32_t w, uint32_t h) {
    const char *name = pl_sim_tap_file(tap);
    size_t len = strlen(name);
    char head[64];
    if (strcmp(name + len - 4, ".pgm") == 0) {
        snprintf(head, sizeof head, "P5\n%u %u\n255\n", w, h);
        return write_file(dir, name, head, plane, (size_t)w * h);
    }
    snprintf(head, sizeof head, "P4\n%u %u\n", w, h);
    size_t stride = (w + 7u) / 8u;
    uint8_t *packed = calloc(stride * h + 1u, 1);
    if (!packed) return 0;
    for (uint32_t y = 0; y < h; y++)
        for (uint32_t x = 0; x < w; x++)
            if (plane[(size_t)y * w + x]) packed[y * stride + x / 8u] |= (uint8_t)(0x80u >> (x % 8u));
    int ok = write_file(dir, name, head, packed, stride * h);
    free(packed);
    return ok;
}

int main(int argc, char **argv) {
    const char *rgb_path = 0, *size_arg = 0, *regs_path = 0, *state_arg = "reset", *out_dir = 0;
    for (int i = 1; i < argc; i++) {
        const char **slot = 0;
        if (strcmp(argv[i], "--rgb") == 0) slot = &rgb_path;
        else if (strcmp(argv[i], "--size") == 0) slot = &size_arg;
        else if (strcmp(argv[i], "--regs") == 0) slot = &regs_path;
        else if (strcmp(argv[i], "--state") == 0) slot = &state_arg;
        else if (strcmp(argv[i], "--out") == 0) slot = &out_dir;
        else return usage("unknown argument");
        if (i + 1 >= argc) return usage("an option is missing its value");
        *slot = argv[++i];
    }
    if (!rgb_path || !size_arg || !regs_path || !out_dir) return usage("--rgb, --size, --regs and --out are required");

    uint32_t w = 0, h = 0;
    char wbuf[32];
    const char *x = strchr(size_arg, 'x');
    if (!x || (size_t)(x - size_arg) >= sizeof wbuf) return usage("--size must be WxH, e.g. 640x480");
    memcpy(wbuf, size_arg, (size_t)(x - size_arg));
    wbuf[x - size_arg] = 0;
    if (!parse_u32(wbuf, 0xFFFFul, &w) || !parse_u32(x + 1, 0xFFFFul, &h))
        return usage("--size must be WxH, e.g. 640x480");
    if (w < 1 || w > PFCW_MAX_WIDTH || h < 1 || h > PFCW_MAX_HEIGHT) {
        return fail(1, "frame size %u x %u outside 1..%u x 1..%u (MAX_WIDTH x MAX_HEIGHT)", w, h, PFCW_MAX_WIDTH,
                    PFCW_MAX_HEIGHT);
    }
    uint32_t frame_in;
    int32_t prev_in;
    if (!parse_state(state_arg, &frame_in, &prev_in))
        return usage("--state must be reset or FRAME:MEAN (MEAN none or 0..255)");

    size_t n_rgb;
    uint8_t *rgb = read_file(rgb_path, &n_rgb);
    if (!rgb) return fail(1, "cannot read frame %s", rgb_path);
    if (n_rgb != (size_t)w * h * 3u) {
        free(rgb);
        return fail(1, "%s has %zu bytes, a %u x %u RGB frame has %zu", rgb_path, n_rgb, w, h, (size_t)w * h * 3u);
    }
    uint32_t regs[MAX_REG_TOKENS], n_regs;
    char why[512];
    if (!read_regs(regs_path, regs, &n_regs, why, sizeof why)) {
        free(rgb);
        return fail(1, "%s", why);
    }

    uint32_t n_taps = pl_sim_tap_count(), msg_cap = pl_sim_msg_bytes_max(), msg_len, frame_out;
    int32_t prev_out;
    uint8_t *taps = malloc((size_t)n_taps * w * h);
    uint8_t *msg = malloc(msg_cap);
    if (!taps || !msg) return fail(1, "out of memory");
    int rc = pl_sim_run(rgb, w, h, regs, n_regs, frame_in, prev_in, &frame_out, &prev_out, taps, msg, msg_cap,
                        &msg_len, why, sizeof why);
    free(rgb);
    if (rc != PL_SIM_OK) {
        free(taps);
        free(msg);
        return fail(1, "%s", why);
    }
    mkdir(out_dir, 0777); /* may exist already; a failure shows when writing */
    int ok = 1;
    for (uint32_t t = 0; t < n_taps; t++) ok &= write_tap(out_dir, t, taps + (size_t)t * w * h, w, h);
    ok &= write_file(out_dir, "records.bin", "", msg, msg_len);
    char state[64];
    snprintf(state, sizeof state, "%u:%d\n", frame_out, prev_out);
    ok &= write_file(out_dir, "state.txt", state, (const uint8_t *)"", 0);
    uint32_t mon_word, sig_word;
    pl_sim_monitor_words(&mon_word, &sig_word);
    char mon[64];
    snprintf(mon, sizeof mon, "0x%08x 0x%08x\n", mon_word, sig_word);
    ok &= write_file(out_dir, "monitor.txt", mon, (const uint8_t *)"", 0);
    free(taps);
    free(msg);
    if (!ok) return fail(1, "cannot write the outputs under %s", out_dir);
    return 0;
}
