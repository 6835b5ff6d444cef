/* png_check.h - whether a PNG is whole: what a full disk or a killed
 * writer leaves is cut short, and gnuplot does not say so.  The chunk
 * structure of the PNG specification (ISO/IEC 15948, section 5) is walked;
 * the image data is not decoded. */
#ifndef SEAT_PNG_CHECK_H
#define SEAT_PNG_CHECK_H

#include <stddef.h>

#include "err.h"

/* 0 if png[0..n) is a complete PNG: the signature, then chunks whose
 * lengths stay inside the buffer and whose CRCs (zlib's crc32) match,
 * IHDR first, and IEND ending exactly at n.  Else ERR_IO saying what is
 * wrong (e.g. "no IEND chunk: truncated after 106496 bytes"). */
int fmt_png_check(const unsigned char *png, size_t n, struct err *e);

#endif
