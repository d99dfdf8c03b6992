/*
 * PNG output with a pHYs chunk (pngfile.h). Cairo encodes the surface into a growing memory
 * buffer through its stream writer; the buffer is checked to start with the signature and the
 * IHDR chunk, and the file is written as signature + IHDR + pHYs + the rest. The pHYs chunk is
 * 9 bytes: pixels per metre in x and in y (big-endian) and the unit 1 (metre), with its CRC.
 */
#include "pngfile.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct membuf {
    unsigned char *d;
    size_t n, cap;
    int err;
} membuf;

static cairo_status_t put(void *closure, const unsigned char *data, unsigned int len)
{
    membuf *m = closure;
    if (m->n + len > m->cap) {
        size_t nc = m->cap ? 2 * m->cap : 65536;
        while (nc < m->n + len)
            nc *= 2;
        unsigned char *nd = realloc(m->d, nc);
        if (!nd) {
            m->err = 1;
            return CAIRO_STATUS_NO_MEMORY;
        }
        m->d = nd;
        m->cap = nc;
    }
    memcpy(m->d + m->n, data, len);
    m->n += len;
    return CAIRO_STATUS_SUCCESS;
}

unsigned long pngfile_crc(const unsigned char *b, size_t n)
{
    unsigned long c = 0xffffffffUL;
    for (size_t i = 0; i < n; i++) {
        c ^= b[i];
        for (int k = 0; k < 8; k++)
            c = (c & 1) ? 0xedb88320UL ^ (c >> 1) : c >> 1;
    }
    return c ^ 0xffffffffUL;
}

static void be32(unsigned char *p, unsigned long v)
{
    p[0] = (unsigned char)(v >> 24);
    p[1] = (unsigned char)(v >> 16);
    p[2] = (unsigned char)(v >> 8);
    p[3] = (unsigned char)v;
}

cairo_status_t pngfile_write(cairo_surface_t *s, const char *path, double dpi)
{
    membuf m = {0};
    cairo_status_t st = cairo_surface_write_to_png_stream(s, put, &m);
    /* signature (8) and IHDR (4 length + 4 type + 13 data + 4 CRC) come first */
    static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (st == CAIRO_STATUS_SUCCESS &&
        (m.n < 33 || memcmp(m.d, sig, 8) || memcmp(m.d + 12, "IHDR", 4) || m.d[11] != 13))
        st = CAIRO_STATUS_PNG_ERROR;
    if (st != CAIRO_STATUS_SUCCESS) {
        free(m.d);
        return st;
    }
    unsigned char phys[21];
    unsigned long ppm = (unsigned long)lround((dpi > 0 ? dpi : 96) / 0.0254);
    be32(phys, 9);
    memcpy(phys + 4, "pHYs", 4);
    be32(phys + 8, ppm);
    be32(phys + 12, ppm);
    phys[16] = 1; /* unit: the metre */
    be32(phys + 17, pngfile_crc(phys + 4, 13));
    FILE *f = fopen(path, "wb");
    int ok = f && fwrite(m.d, 1, 33, f) == 33 && fwrite(phys, 1, sizeof phys, f) == sizeof phys &&
             fwrite(m.d + 33, 1, m.n - 33, f) == m.n - 33;
    if (f && fclose(f) != 0)
        ok = 0;
    free(m.d);
    return ok ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}
