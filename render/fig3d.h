/*
 * The program's 3D figures: time-contained phase diagrams (X' against X and tau, the paper's
 * Figs. 5 and 10), the mechanism at one instant, and a shaded surface of a scalar over a
 * two-parameter grid. Each is rendered with gl3d (OSMesa), then Cairo paints the image and
 * draws ticks, axis titles, panel letters, colour bar and caption over it in the house style
 * (LOOK.md), and writes PNG, SVG or PDF (by extension) through a temporary name and a rename.
 * Every function returns 0, or -1 with one sentence in err and no file left behind.
 *
 * Sizes are image pixels. With dpi > 0 the figure is for print: type at 8 and 9 pt and no line
 * under 0.5 pt at that resolution, the PNG carries dpi in its pHYs chunk and the PDF or SVG page
 * is width x height px at dpi (the 3D image embedded at that resolution, the text as vectors).
 * With dpi 0 sizes scale with the image (a screen figure, 1 at 1200 x 900).
 *
 * A figure can also be kept to be written later, like a plot_figure: fig3d_*_new copies the
 * spec and all it points to, fig3d_save writes the copy, fig3d_free releases it.
 */
#ifndef CAPSULE_FIG3D_H
#define CAPSULE_FIG3D_H

#include <stddef.h>

/* One trajectory in data coordinates (x, y, z); its first n_transient points are drawn in a
 * lighter shade of its colour. */
typedef struct fig3d_curve {
    const double (*p)[3];
    size_t n, n_transient;
    unsigned color; /* 0xRRGGBB */
} fig3d_curve;

typedef struct fig3d_panel {
    const fig3d_curve *curves;
    int ncurves;
    const char *title; /* above the box, may be NULL */
} fig3d_panel;

typedef struct fig3d_phase_spec {
    const fig3d_panel *panels;
    int npanels;                          /* 1..8, laid out in up to 2 columns */
    const char *xlabel, *ylabel, *zlabel; /* z is the vertical axis */
    double az, el;                        /* camera, degrees */
    const char *caption;                  /* may be NULL */
    int width, height;                    /* px */
    double dpi;                           /* print resolution, 0: a screen figure */
} fig3d_phase_spec;

/* Panels of X' against X and tau (or any three series), each its own box with its curves. */
int fig3d_phase(const fig3d_phase_spec *s, const char *path, char *err, size_t errlen);

typedef struct fig3d_surface_spec {
    const double *z; /* z[j * nx + i] at (x_i, y_j); NaN: no value (a hole) */
    int nx, ny;      /* >= 2 each */
    double x0, x1, y0, y1;
    const char *xlabel, *ylabel, *zlabel, *title, *caption;
    double az, el;
    int width, height;
    double dpi;
    int signed_z; /* z is a signed quantity: the diverging map centred on 0 whatever its range */
    /* the neighbours the surface joins (NULL: all): join_x[j * (nx - 1) + i] from (x_i, y_j) to
     * (x_i+1, y_j), join_y[j * nx + i] from (x_i, y_j) to (x_i, y_j+1); a cell with an edge of 0
     * is left out, so points of different motions are never joined by the surface */
    const unsigned char *join_x, *join_y;
} fig3d_surface_spec;

/* Colours: a diverging blue-white-red map centred on 0 (z signed, or changing sign), else a
 * sequential (viridis) map; a colour bar on the right. The grid lines on the surface break where
 * it does. */
int fig3d_surface(const fig3d_surface_spec *s, const char *path, char *err, size_t errlen);

/* The colour of value t in 0..1 of the sequential map, and of -1..1 of the diverging one. */
unsigned fig3d_sequential(double t);
unsigned fig3d_diverging(double t);

typedef struct fig3d_mech_spec {
    double theta, X; /* pendulum angle (0 upright) and capsule displacement, units of l */
    int stuck;       /* the capsule sticks at this instant */
    double view_X;   /* the ground is drawn around this X (follow the capsule: view_X = X) */
    const char *title, *caption;
    double az, el;
    int width, height;
    double dpi;
} fig3d_mech_spec;

/* The capsule body, the pivot with its torsion spring, rod and ball, and the ground with a
 * scale in units of l. */
int fig3d_mechanism(const fig3d_mech_spec *s, const char *path, char *err, size_t errlen);

typedef struct fig3d_figure fig3d_figure;

/* Copies of a spec (and of the curves, values and texts it points to); NULL when out of memory. */
fig3d_figure *fig3d_phase_new(const fig3d_phase_spec *s);
fig3d_figure *fig3d_surface_new(const fig3d_surface_spec *s);
fig3d_figure *fig3d_mechanism_new(const fig3d_mech_spec *s);
/* Render and write a kept figure to path, as fig3d_phase / _surface / _mechanism do. */
int fig3d_save(const fig3d_figure *f, const char *path, char *err, size_t errlen);
void fig3d_free(fig3d_figure *f);

#endif
