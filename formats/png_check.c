/* png_check.c - is a PNG file complete (png_check.h). */
#include "png_check.h"

#include <stdint.h>
#include <string.h>
#include <zlib.h>

static uint32_t be32(const unsigned char *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 |
           (uint32_t)p[3];
}

int fmt_png_check(const unsigned char *png, size_t n, struct err *e)
{
    static const unsigned char sig[8] = {0x89, 'P', 'N', 'G',
                                         '\r', '\n', 0x1a, '\n'};
    if (n < sizeof sig || memcmp(png, sig, sizeof sig) != 0)
        return err_set(e, ERR_IO, "not a PNG (no PNG signature in its %zu "
                       "bytes)", n);
    size_t at = sizeof sig;
    while (n - at >= 12) {
        uint32_t len = be32(png + at);
        const unsigned char *type = png + at + 4;
        if (len > 0x7fffffffu || len > n - at - 12)
            return err_set(e, ERR_IO, "chunk at byte %zu runs past the end: "
                           "truncated after %zu bytes", at, n);
        uLong crc = crc32(crc32(0L, Z_NULL, 0), type, (uInt)len + 4);
        if (crc != be32(png + at + 8 + len))
            return err_set(e, ERR_IO, "chunk %.4s at byte %zu has a wrong "
                           "CRC", (const char *)type, at);
        if (at == sizeof sig && memcmp(type, "IHDR", 4) != 0)
            return err_set(e, ERR_IO, "not a PNG (first chunk is not IHDR)");
        at += 12 + (size_t)len;
        if (memcmp(type, "IEND", 4) == 0) {
            if (at != n)
                return err_set(e, ERR_IO, "%zu bytes after the IEND chunk",
                               n - at);
            return 0;
        }
    }
    return err_set(e, ERR_IO, "no IEND chunk: truncated after %zu bytes", n);
}
