/*
 * Off-screen 3D rendering with OSMesa (legacy fixed-function GL, no display, no GPU): a scene is
 * recorded once (lit tubes, spheres, cylinders, boxes, shaded meshes, unlit lines and quads in
 * world coordinates), seen through an orthographic camera given by azimuth and elevation and
 * fitted into a rectangle of the image, then rendered supersampled (3x3 per pixel) in tiles and
 * box-filtered down into a Cairo image surface. gl3d_project gives the image position of any
 * world point, so Cairo can draw ticks, labels and titles over the 3D image where they belong.
 *
 * World axes: z is up. Azimuth turns the eye about z (0: the eye on the -y side, x to the
 * right; positive: the eye moves toward +x); elevation lifts it (positive: looking down).
 * One scene at a time per process (OSMesa's current context). OSMesa is loaded at run time,
 * on the first gl3d_new, so a program that draws no 3D never maps it.
 */
#ifndef CAPSULE_GL3D_H
#define CAPSULE_GL3D_H

#include <stddef.h>

#include <cairo.h>

/* Largest image side in pixels. */
#define GL3D_MAX_SIZE 4096

enum gl3d_status {
    GL3D_OK = 0,
    GL3D_EINVAL,   /* bad size (outside 16..GL3D_MAX_SIZE) or argument */
    GL3D_ENOMEM,   /* allocation failed */
    GL3D_ECONTEXT, /* OSMesa could not make a context or a buffer of that size */
    GL3D_ENOLIB    /* OSMesa could not be loaded (gl3d_load.h) */
};

typedef struct gl3d_scene gl3d_scene;

/* A scene for an image of w x h px; NULL with one sentence in err on failure (status in *st). */
gl3d_scene *gl3d_new(int w, int h, int *st, char *err, size_t errlen);
void gl3d_free(gl3d_scene *s);

/*
 * Camera: azimuth and elevation in degrees; the world box [lo, hi] is fitted, as large as it
 * goes without distortion, into the image rectangle (x, y, w, h) px (y down). May be called
 * before or after recording; the last call counts.
 */
void gl3d_camera(gl3d_scene *s, double az_deg, double el_deg, const double lo[3],
                 const double hi[3], double x, double y, double w, double h);
/* Image position (px, y down) of world point p; *depth grows toward the eye (may be NULL). */
void gl3d_project(const gl3d_scene *s, const double p[3], double *x, double *y, double *depth);
/* Unit vector from the scene toward the eye, in world coordinates. */
void gl3d_eye(const gl3d_scene *s, double e[3]);
/* Pixels per world unit of the fitted camera. */
double gl3d_scale(const gl3d_scene *s);

/* Current colour (0xRRGGBB) and opacity for the primitives that follow. */
void gl3d_color(gl3d_scene *s, unsigned rgb, double alpha);
/* Specular highlight strength 0..1 for what follows (default 0.3). */
void gl3d_shine(gl3d_scene *s, double k);
/* A lit tube of radius r (world units) along the polyline p[0..n-1]; non-finite points break it. */
void gl3d_tube(gl3d_scene *s, const double (*p)[3], size_t n, double r);
/* Unlit lines width px wide: a strip through p (strip != 0) or separate segments p[2i]-p[2i+1]. */
void gl3d_lines(gl3d_scene *s, const double (*p)[3], size_t n, double width, int strip);
/* An unlit flat quad (corners in order), drawn slightly behind lines on it. */
void gl3d_quad(gl3d_scene *s, const double q[4][3]);
void gl3d_sphere(gl3d_scene *s, const double c[3], double r);
/* A closed cylinder from a to b of radius r. */
void gl3d_cylinder(gl3d_scene *s, const double a[3], const double b[3], double r);
/* An axis-aligned box [lo, hi]. */
void gl3d_cuboid(gl3d_scene *s, const double lo[3], const double hi[3]);
/*
 * A lit mesh over an nx x ny grid of vertices xyz[(j * nx + i) * 3 ...] with per-vertex colours
 * rgb[j * nx + i]; vertices with a non-finite z leave their cells out, and so do the edges that
 * join_x[j * (nx - 1) + i] (from vertex (i, j) to (i + 1, j)) or join_y[j * nx + i] (from (i, j)
 * to (i, j + 1)) mark 0: a cell is drawn only when its four edges join (NULL: all of them).
 */
void gl3d_mesh(gl3d_scene *s, const double *xyz, const unsigned *rgb, int nx, int ny,
               const unsigned char *join_x, const unsigned char *join_y);

/*
 * Render onto a new opaque image surface of the scene's size over a white background. Returns
 * a gl3d_status; *out is the caller's (cairo_surface_destroy).
 */
int gl3d_render(gl3d_scene *s, cairo_surface_t **out, char *err, size_t errlen);

#endif
