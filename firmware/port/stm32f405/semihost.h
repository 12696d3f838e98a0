/* Semihosting console output for QEMU runs (SYS_WRITE0): the one-line reports of the test firmwares that
 * tests/ builds around a case table (sim/fw/harness.py). The board build (PFCW_NO_SEMIHOSTING) prints nothing. */
#ifndef PFCW_SEMIHOST_H
#define PFCW_SEMIHOST_H

#include <stdint.h>

/* writes a NUL-terminated string to the host console */
void pfcw_semihost_write0(const char *s);

/* writes "<tag> <keys[0]>=<vals[0]> <keys[1]>=<vals[1]> ...\n" (decimal values), cut at 255 characters */
void pfcw_semihost_report(const char *tag, const char *const *keys, const uint32_t *vals, uint32_t n);

#endif /* PFCW_SEMIHOST_H */
