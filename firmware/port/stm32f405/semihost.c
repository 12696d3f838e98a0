/* Semihosting console output (SYS_WRITE0) for QEMU runs; see semihost.h. */
#include "semihost.h"

void pfcw_semihost_write0(const char *s)
{
#ifndef PFCW_NO_SEMIHOSTING
    register uint32_t r0 __asm("r0") = 0x04u; /* SYS_WRITE0 */
    register const char *r1 __asm("r1") = s;
    __asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
#else
    (void)s;
#endif
}

static char *put_str(char *p, const char *end, const char *s)
{
    while (*s && p < end) {
        *p++ = *s++;
    }
    return p;
}

static char *put_u32(char *p, const char *end, uint32_t v)
{
    char tmp[10];
    int n = 0;
    do {
        tmp[n++] = (char)('0' + v % 10u);
        v /= 10u;
    } while (v != 0u);
    while (n > 0 && p < end) {
        *p++ = tmp[--n];
    }
    return p;
}

void pfcw_semihost_report(const char *tag, const char *const *keys, const uint32_t *vals, uint32_t n)
{
    char buf[256];
    char *p = buf;
    const char *end = buf + sizeof buf - 2; /* room for '\n' and NUL */
    p = put_str(p, end, tag);
    for (uint32_t j = 0; j < n; j++) {
        p = put_str(p, end, " ");
        p = put_str(p, end, keys[j]);
        p = put_str(p, end, "=");
        p = put_u32(p, end, vals[j]);
    }
    *p++ = '\n';
    *p = 0;
    pfcw_semihost_write0(buf);
}
