/*
 * PNG output with a pHYs chunk (pngfile.h), by libpng: Cairo's own writer sets no resolution
 * and compresses at zlib's default level with every row's filter chosen adaptively, which took
 * 8.7% of `capsule report`'s CPU. Measured on the report's figures (flat colours, anti-aliased
 * lines): no filter at zlib level 3 writes them 4.3x as fast as Cairo, in files from 10%
 * smaller to 10% larger (fig-plane-rho-nu.png 200 -> 44 ms, 409 -> 449 kB; fig-basins-nu13.png
 * 104 -> 23 ms, 196 -> 208 kB). The pHYs chunk is pixels per metre in x and y, unit the metre.
 */
#include "pngfile.h"

#include <math.h>
#include <png.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PNG_ZLIB_LEVEL 3

/* The rows of an RGB24 surface as 8-bit RGB into png (libpng's errors longjmp to the caller). */
static void write_rows(png_structp png, const unsigned char *data, int w, int h, int stride,
                       unsigned char *row)
{
    for (int y = 0; y < h; y++) {
        const unsigned char *src = data + (size_t)y * (size_t)stride;
        for (int x = 0; x < w; x++) {
            uint32_t v;
            memcpy(&v, src + 4 * (size_t)x, sizeof v);
            row[3 * x] = (unsigned char)(v >> 16);
            row[3 * x + 1] = (unsigned char)(v >> 8);
            row[3 * x + 2] = (unsigned char)v;
        }
        png_write_row(png, row);
    }
}

/* libpng's errors end the encoding quietly (the caller says what failed), its warnings are
 * dropped. */
static void png_fail(png_structp png, png_const_charp msg)
{
    (void)msg;
    png_longjmp(png, 1);
}

static void png_warn(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

/* The image as a PNG into f: 0, or -1 when libpng failed (its errors longjmp back here; nothing
 * set before setjmp is changed after it). */
static int encode(FILE *f, const unsigned char *data, int w, int h, int stride, unsigned char *row,
                  double dpi)
{
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, png_fail, png_warn);
    if (!png)
        return -1;
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, NULL);
        return -1;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return -1;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_uint_32 ppm = (png_uint_32)lround((dpi > 0 ? dpi : 96) / 0.0254);
    png_set_pHYs(png, info, ppm, ppm, PNG_RESOLUTION_METER);
    png_set_compression_level(png, PNG_ZLIB_LEVEL);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
    png_write_info(png, info);
    write_rows(png, data, w, h, stride, row);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    return 0;
}

cairo_status_t pngfile_write(cairo_surface_t *s, const char *path, double dpi)
{
    if (cairo_surface_get_type(s) != CAIRO_SURFACE_TYPE_IMAGE ||
        cairo_image_surface_get_format(s) != CAIRO_FORMAT_RGB24)
        return CAIRO_STATUS_INVALID_FORMAT;
    cairo_surface_flush(s);
    int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
    const unsigned char *data = cairo_image_surface_get_data(s);
    unsigned char *row = w > 0 ? malloc(3 * (size_t)w) : NULL;
    cairo_status_t st = CAIRO_STATUS_NO_MEMORY;
    if (row && data) {
        FILE *f = fopen(path, "wb");
        st = CAIRO_STATUS_WRITE_ERROR;
        if (f) {
            int ok = encode(f, data, w, h, cairo_image_surface_get_stride(s), row, dpi) == 0;
            ok &= fflush(f) == 0 && !ferror(f);
            ok &= fclose(f) == 0;
            st = ok ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
        }
    }
    free(row);
    return st;
}
