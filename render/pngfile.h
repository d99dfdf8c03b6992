/*
 * PNG files that carry their resolution. Cairo writes no pHYs chunk, so a viewer or a journal's
 * system takes a 2067 px wide figure for 72 or 96 dpi and prints it 55 cm wide. pngfile_write
 * encodes the image with libpng, with a pHYs chunk (pixels per metre, the unit "metre") before
 * the image data, where the PNG specification puts it, at a zlib level chosen for speed.
 */
#ifndef CAPSULE_PNGFILE_H
#define CAPSULE_PNGFILE_H

#include <cairo.h>

/* Write RGB24 image surface s (every figure's) to path as a PNG of dpi dots per inch (> 0); a
 * cairo_status_t (CAIRO_STATUS_INVALID_FORMAT for another surface, CAIRO_STATUS_WRITE_ERROR when
 * the file cannot be written). */
cairo_status_t pngfile_write(cairo_surface_t *s, const char *path, double dpi);

#endif
