/*
 * Internals of the 3D figures shared by render/fig3d*.c (nothing else includes this): the
 * axes box that maps data ranges onto a fixed world box, the output file (a Cairo surface by
 * extension, written under a temporary name and renamed), and the text helpers.
 *   fig3d.c          retained 3D figures: a copy of a spec, written later by fig3d_save
 *   fig3d_axes.c     the axes box (GL panes and edges, Cairo ticks and titles), output, text
 *   fig3d_phase.c    time-contained phase diagrams
 *   fig3d_surface.c  colour maps and the shaded surface
 *   fig3d_mech.c     the mechanism at one instant
 */
#ifndef CAPSULE_FIG3D_IMPL_H
#define CAPSULE_FIG3D_IMPL_H

#include <cairo.h>
#include <stddef.h>

#include "gl3d.h"

#define MAXT 16

/* Sizes of a 3D figure in image pixels: a print figure (dpi > 0) sets type at 8 pt (ticks,
 * caption) and 9 pt (titles) with no line under 0.5 pt; a screen figure scales them with its
 * size (1 at 1200 x 900). */
typedef struct units3d {
    double dpi;        /* 0: a screen figure */
    double u;          /* px per style unit (the sizes written for 1200 x 900) */
    double fs, ts, cs; /* tick label, title and caption sizes */
    double lw;         /* px per px of a line width at 1200 x 900, at least 0.5 pt */
} units3d;

typedef struct axes3d {
    double lo[3], hi[3]; /* data */
    double E[3];         /* world extents; the world box is [-E/2, E/2] */
    double t[3][MAXT], step[3];
    int nt[3];
    const char *label[3];
    double lw; /* line width scale (units3d.lw) */
} axes3d;

typedef struct out_file {
    cairo_surface_t *sf;
    cairo_t *cr;
    int fmt;
    double dpi;
    char tmp[4200];
    const char *path;
} out_file;

/* snprintf(err, len, fmt, a, b) when err is given. */
void fig3d_set_err(char *err, size_t len, const char *fmt, const char *a, const char *b);
/* The channels of 0xRRGGBB in 0..1, and the colour a + t (b - a). */
void fig3d_rgb_of(unsigned c, double *r, double *g, double *b);
unsigned fig3d_mix(unsigned a, unsigned b, double t);

/* Open the output surface for path (format by extension), w x h px, painted white; -1 + err.
 * With dpi > 0 the PDF or SVG page is w x h px at dpi (drawn in px, scaled) and the PNG says
 * dpi in its pHYs chunk. */
int fig3d_out_open(out_file *o, const char *path, int w, int h, double dpi, char *err,
                   size_t errlen);
/* Finish and rename into place when ok, else (or on a Cairo error) remove it; 0 or -1 + err. */
int fig3d_out_close(out_file *o, int ok, char *err, size_t errlen);
/* Render the scene and open the output with the 3D image painted on it; 0 or -1 + err. */
int fig3d_open_rendered(gl3d_scene *sc, const char *path, int W, int H, double dpi, out_file *of,
                        char *err, size_t errlen);

/* Data point d to world coordinates. */
void fig3d_world(const axes3d *a, const double d[3], double w[3]);
/* An empty set of axes with the world extents (ex, ey, ez), the labels of the figure f (a
 * fig3d_phase_spec or fig3d_surface_spec: xlabel, ylabel, zlabel) and line width lw. */
#define FIG3D_AXES(ex, ey, ez, f, lw_)                                                             \
    ((axes3d){                                                                                     \
        .E = {(ex), (ey), (ez)}, .label = {(f)->xlabel, (f)->ylabel, (f)->zlabel}, .lw = (lw_)})
/* Axis k's range [lo, hi] widened by margin (a degenerate range opened up), and its ticks. */
void fig3d_axes_range(axes3d *a, int k, double lo, double hi, double margin);
/* The world box [-E/2, E/2]. */
void fig3d_wbox(const axes3d *a, double lo[3], double hi[3]);
/* GL part of the axes: the back panes with the grid, and the twelve edges. */
void fig3d_axes_gl(gl3d_scene *sc, const axes3d *a);
/* The bottom margin of a 3D panel, in tick-label sizes (fig3d_axes_camera). */
#define FIG3D_BOTTOM 5.0
/* The camera of a 3D panel in an iw x ih px image, from azimuth az and elevation el (degrees)
 * onto the axes' box, with margins for the ticks and titles (left 5.2 fs, bottom
 * FIG3D_BOTTOM fs, right mr) and the panel's title (on top 2.2 ts when titled, else 0.8 ts);
 * then the GL part of the axes. Returns the top margin. */
double fig3d_axes_camera(gl3d_scene *sc, const axes3d *a, double az, double el, int iw, int ih,
                         double fs, double ts, int titled, double mr);
/* Cairo part: ticks, tick labels and titles over the rendered image (panel pw x ph px);
 * fs: tick label size, ts: title size. */
void fig3d_axes_labels(cairo_t *cr, const gl3d_scene *sc, const axes3d *a, double fs, double ts,
                       double pw, double ph);

/* Marked-up text centred at (x, y), turned by angle (radians). */
void fig3d_text_rot(cairo_t *cr, const char *s, double size, double x, double y, double angle);
/* The sizes of a w x h px image at dpi (0: a screen figure). */
void fig3d_units(int w, int h, double dpi, units3d *U);
/* Height the caption takes at the bottom of a w px wide image (0 for none). */
double fig3d_caption_height(const char *cap, int w, const units3d *U);
/* The caption at the bottom: wrapped to the width in print, shrunk to fit on screen. */
void fig3d_draw_caption(cairo_t *cr, const char *cap, int w, int h, const units3d *U);
/* A title centred at x with its baseline at y, shrunk towards maxw (to 8/9 of size at most). */
void fig3d_draw_title(cairo_t *cr, const char *t, double x, double y, double maxw, double size);

#endif
