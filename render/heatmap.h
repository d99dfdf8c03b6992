/*
 * A heat map of a scalar on a regular 2-parameter grid, written as PNG with Cairo: cells
 * coloured on viridis, or for a signed quantity on a diverging blue-white-red map centred on
 * zero, labelled axes with nice ticks, a colour bar with its own label, and grey for cells
 * without a value (failed runs), and, when asked, a hatched white no-data colour with a legend
 * entry for cells whose value is +inf (a cost of transport that does not travel). The PNG carries
 * its resolution (pHYs). plot.h has no image/heat-map primitive, so this draws directly (fonts and
 * ticks as in plot.c).
 */
#ifndef CAPSULE_HEATMAP_H
#define CAPSULE_HEATMAP_H

#include <stddef.h>

typedef struct heatmap_spec {
    const double *z; /* z[j * nx + i] at (x_i, y_j); NaN: no value */
    int nx, ny;
    double x0, x1, y0, y1; /* parameter values of the first and last column / row */
    const char *xlabel, *ylabel, *zlabel, *title;
    int width, height;     /* px; <= 0: 1000 x 800 */
    double dpi;            /* written into the PNG; <= 0: 96 */
    int signed_z;          /* z is signed (a progression): diverging map, symmetric about 0 */
    int log_z;             /* z > 0: colours by log10 z when the finite values span over 10 times */
    const char *inf_label; /* +inf cells: hatched white with this legend entry (NULL: grey) */
} heatmap_spec;

/* Write the PNG atomically. Returns 0, or -1 with one sentence in err. */
int heatmap_png(const heatmap_spec *s, const char *path, char *err, size_t errlen);

#endif
