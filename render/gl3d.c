/*
 * OSMesa scenes. gl3d_new makes an RGBA OSMesa context over a tile buffer and opens a display
 * list; every primitive is compiled into it in world coordinates. gl3d_render closes the list
 * and draws it once per tile of the 3x supersampled image: the modelview holds the camera's
 * rotation (so lighting and highlights are in eye space), the projection an orthographic map
 * of the fitted view onto that tile. Each tile is read back and box-filtered 3x3 into the
 * Cairo surface, so images up to GL3D_MAX_SIZE need only one tile's memory in GL. OSMesa is
 * loaded on the first gl3d_new (gl3d_load.h): the GL calls below go through its table.
 */
#include "gl3d.h"
#include "gl3d_load.h"

#include <math.h>
#include <stdint.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SS   3    /* supersampling factor per axis */
#define TILE 2046 /* tile side in supersampled px, a multiple of SS */

struct gl3d_scene {
    OSMesaContext ctx;
    unsigned char *buf; /* TILE x TILE RGBA */
    GLuint list;
    int w, h, open;
    /* camera: view basis, fitted scale and centre */
    double right[3], up[3], back[3];
    double scale, cx, cy, ox, oy; /* px = ox + scale (v.right - cx), py = oy - scale (v.up - cy) */
    double zmin, zmax;            /* eye-space depth range */
    double alpha;
};

static void set_err(char *err, size_t len, const char *msg)
{
    if (err && len)
        snprintf(err, len, "%s", msg);
}

static double dot3(const double *a, const double *b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross3(const double *a, const double *b, double *c)
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

static int norm3(double *a)
{
    double n = sqrt(dot3(a, a));
    if (!(n > 1e-300))
        return -1;
    a[0] /= n;
    a[1] /= n;
    a[2] /= n;
    return 0;
}

/* A unit vector perpendicular to the unit vector d: d x z, or d x x when d is near z. */
static void perpendicular3(const double *d, double *u)
{
    double ref[3] = {0, 0, 1};
    if (fabs(d[2]) > 0.9) {
        ref[0] = 1;
        ref[2] = 0;
    }
    cross3(d, ref, u);
    norm3(u);
}

gl3d_scene *gl3d_new(int w, int h, int *st, char *err, size_t errlen)
{
    int dummy;
    if (!st)
        st = &dummy;
    if (w < 16 || h < 16 || w > GL3D_MAX_SIZE || h > GL3D_MAX_SIZE) {
        char m[128];
        snprintf(m, sizeof m, "a 3D image must be 16 to %d px on each side, not %dx%d",
                 GL3D_MAX_SIZE, w, h);
        set_err(err, errlen, m);
        *st = GL3D_EINVAL;
        return NULL;
    }
    if (gl3d_load(err, errlen)) {
        *st = GL3D_ENOLIB;
        return NULL;
    }
#ifdef __GLIBC__
    /* llvmpipe allocates and frees its scene's large blocks for every tile; kept in the heap
     * (blocks up to 32 MB, up to 128 MB free before it is trimmed) they are not faulted in
     * again each time: a phase3d figure 0.90 -> 0.73 CPU s, 56k -> 39k page faults */
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 128 << 20);
#endif
    gl3d_scene *s = calloc(1, sizeof *s);
    if (s)
        s->buf = malloc((size_t)TILE * TILE * 4);
    if (!s || !s->buf) {
        if (s)
            free(s);
        set_err(err, errlen, "out of memory for the 3D image");
        *st = GL3D_ENOMEM;
        return NULL;
    }
    s->w = w;
    s->h = h;
    s->alpha = 1;
    s->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!s->ctx || !OSMesaMakeCurrent(s->ctx, s->buf, GL_UNSIGNED_BYTE, TILE, TILE)) {
        set_err(err, errlen, "OSMesa could not create an off-screen GL context");
        *st = GL3D_ECONTEXT;
        gl3d_free(s);
        return NULL;
    }
    GLint mw = 0, mh = 0, vp[2] = {0, 0};
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &mw);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &mh);
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, vp);
    if ((mw && mw < TILE) || (mh && mh < TILE) || (vp[0] && vp[0] < TILE) ||
        (vp[1] && vp[1] < TILE)) {
        set_err(err, errlen, "this OSMesa cannot render a 2046 px tile");
        *st = GL3D_ECONTEXT;
        gl3d_free(s);
        return NULL;
    }
    s->list = glGenLists(1);
    glNewList(s->list, GL_COMPILE);
    s->open = 1;
    glEnable(GL_LIGHTING);
    gl3d_shine(s, 0.3);
    double lo[3] = {-1, -1, -1}, hi[3] = {1, 1, 1};
    gl3d_camera(s, -30, 25, lo, hi, 0, 0, w, h);
    *st = GL3D_OK;
    return s;
}

void gl3d_free(gl3d_scene *s)
{
    if (!s)
        return;
    if (s->ctx) {
        if (s->open)
            glEndList();
        if (s->list)
            glDeleteLists(s->list, 1);
        OSMesaDestroyContext(s->ctx);
    }
    free(s->buf);
    free(s);
}

void gl3d_camera(gl3d_scene *s, double az_deg, double el_deg, const double lo[3],
                 const double hi[3], double x, double y, double w, double h)
{
    double az = az_deg * M_PI / 180, el = el_deg * M_PI / 180;
    double b[3] = {cos(el) * sin(az), -cos(el) * cos(az), sin(el)};
    double zup[3] = {0, 0, 1}, r[3], u[3];
    cross3(zup, b, r);
    if (norm3(r)) { /* looking straight down or up */
        r[0] = cos(az);
        r[1] = sin(az);
        r[2] = 0;
    }
    cross3(b, r, u);
    memcpy(s->right, r, sizeof r);
    memcpy(s->up, u, sizeof u);
    memcpy(s->back, b, sizeof b);
    double xmin = HUGE_VAL, xmax = -HUGE_VAL, ymin = HUGE_VAL, ymax = -HUGE_VAL;
    double zmin = HUGE_VAL, zmax = -HUGE_VAL;
    for (int k = 0; k < 8; k++) {
        double p[3] = {(k & 1) ? hi[0] : lo[0], (k & 2) ? hi[1] : lo[1], (k & 4) ? hi[2] : lo[2]};
        double vx = dot3(p, r), vy = dot3(p, u), vz = dot3(p, b);
        xmin = fmin(xmin, vx);
        xmax = fmax(xmax, vx);
        ymin = fmin(ymin, vy);
        ymax = fmax(ymax, vy);
        zmin = fmin(zmin, vz);
        zmax = fmax(zmax, vz);
    }
    double sx = w / fmax(xmax - xmin, 1e-12), sy = h / fmax(ymax - ymin, 1e-12);
    s->scale = fmin(sx, sy);
    s->cx = 0.5 * (xmin + xmax);
    s->cy = 0.5 * (ymin + ymax);
    s->ox = x + 0.5 * w;
    s->oy = y + 0.5 * h;
    double dz = fmax(zmax - zmin, 1e-9);
    s->zmin = zmin - dz;
    s->zmax = zmax + dz;
}

void gl3d_project(const gl3d_scene *s, const double p[3], double *x, double *y, double *depth)
{
    *x = s->ox + s->scale * (dot3(p, s->right) - s->cx);
    *y = s->oy - s->scale * (dot3(p, s->up) - s->cy);
    if (depth)
        *depth = dot3(p, s->back);
}

void gl3d_eye(const gl3d_scene *s, double e[3])
{
    memcpy(e, s->back, 3 * sizeof *e);
}

double gl3d_scale(const gl3d_scene *s)
{
    return s->scale;
}

/* Recording the scene's primitives. */

static void begin_prim(gl3d_scene *s, int lit)
{
    if (lit)
        glEnable(GL_LIGHTING);
    else
        glDisable(GL_LIGHTING);
    if (s->alpha < 1) {
        glEnable(GL_BLEND);
        glDepthMask(GL_FALSE);
    }
}

static void end_prim(gl3d_scene *s)
{
    if (s->alpha < 1) {
        glDisable(GL_BLEND);
        glDepthMask(GL_TRUE);
    }
    glEnable(GL_LIGHTING);
}

void gl3d_color(gl3d_scene *s, unsigned rgb, double alpha)
{
    s->alpha = alpha < 0 ? 0 : alpha > 1 ? 1 : alpha;
    glColor4d(((rgb >> 16) & 255) / 255.0, ((rgb >> 8) & 255) / 255.0, (rgb & 255) / 255.0,
              s->alpha);
}

void gl3d_shine(gl3d_scene *s, double k)
{
    (void)s;
    GLfloat spec[4] = {(GLfloat)k, (GLfloat)k, (GLfloat)k, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40);
}

static int finite3(const double *p)
{
    return isfinite(p[0]) && isfinite(p[1]) && isfinite(p[2]);
}

#define TUBE_SIDES 12

/* One run of finite points as a tube: rings carried along by parallel transport. */
static void tube_run(const double (*p)[3], size_t n, double r)
{
    if (n < 2)
        return;
    double t[3], nrm[3], bin[3], prev[TUBE_SIDES][3], prevn[TUBE_SIDES][3];
    int have = 0;
    for (size_t i = 0; i < n; i++) {
        double d[3];
        size_t a = i ? i - 1 : 0, b = i + 1 < n ? i + 1 : n - 1;
        for (int k = 0; k < 3; k++)
            d[k] = p[b][k] - p[a][k];
        if (norm3(d))
            continue;
        if (!have) {
            perpendicular3(d, nrm);
        } else {
            /* transport: remove the new tangent's component from the old normal */
            double c = dot3(nrm, d);
            for (int k = 0; k < 3; k++)
                nrm[k] -= c * d[k];
            if (norm3(nrm)) {
                double ref[3] = {0, 0, 1};
                cross3(d, ref, nrm);
                if (norm3(nrm)) {
                    nrm[0] = 1;
                    nrm[1] = nrm[2] = 0;
                }
            }
        }
        memcpy(t, d, sizeof t);
        cross3(t, nrm, bin);
        double ring[TUBE_SIDES][3], rn[TUBE_SIDES][3];
        for (int j = 0; j < TUBE_SIDES; j++) {
            double a0 = 2 * M_PI * j / TUBE_SIDES, ca = cos(a0), sa = sin(a0);
            for (int k = 0; k < 3; k++) {
                rn[j][k] = ca * nrm[k] + sa * bin[k];
                ring[j][k] = p[i][k] + r * rn[j][k];
            }
        }
        if (have) {
            glBegin(GL_QUAD_STRIP);
            for (int j = 0; j <= TUBE_SIDES; j++) {
                int q = j % TUBE_SIDES;
                glNormal3dv(prevn[q]);
                glVertex3dv(prev[q]);
                glNormal3dv(rn[q]);
                glVertex3dv(ring[q]);
            }
            glEnd();
        }
        memcpy(prev, ring, sizeof ring);
        memcpy(prevn, rn, sizeof rn);
        have = 1;
    }
}

void gl3d_tube(gl3d_scene *s, const double (*p)[3], size_t n, double r)
{
    begin_prim(s, 1);
    size_t i = 0;
    while (i < n) {
        while (i < n && !finite3(p[i]))
            i++;
        size_t j = i;
        while (j < n && finite3(p[j]))
            j++;
        tube_run(p + i, j - i, r);
        i = j;
    }
    end_prim(s);
}

void gl3d_lines(gl3d_scene *s, const double (*p)[3], size_t n, double width, int strip)
{
    begin_prim(s, 0);
    glLineWidth((GLfloat)(width * SS));
    glBegin(strip ? GL_LINE_STRIP : GL_LINES);
    for (size_t i = 0; i < n; i++) {
        if (!finite3(p[i])) {
            if (strip) {
                glEnd();
                glBegin(GL_LINE_STRIP);
            }
            continue;
        }
        glVertex3dv(p[i]);
    }
    glEnd();
    end_prim(s);
}

void gl3d_quad(gl3d_scene *s, const double q[4][3])
{
    begin_prim(s, 0);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1, 2);
    glBegin(GL_QUADS);
    for (int k = 0; k < 4; k++)
        glVertex3dv(q[k]);
    glEnd();
    glDisable(GL_POLYGON_OFFSET_FILL);
    end_prim(s);
}

void gl3d_sphere(gl3d_scene *s, const double c[3], double r)
{
    enum { NLAT = 24, NLON = 36 };
    begin_prim(s, 1);
    for (int i = 0; i < NLAT; i++) {
        double a0 = M_PI * i / NLAT - M_PI / 2, a1 = M_PI * (i + 1) / NLAT - M_PI / 2;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= NLON; j++) {
            double b = 2 * M_PI * j / NLON;
            double n0[3] = {cos(a0) * cos(b), cos(a0) * sin(b), sin(a0)};
            double n1[3] = {cos(a1) * cos(b), cos(a1) * sin(b), sin(a1)};
            glNormal3dv(n1);
            glVertex3d(c[0] + r * n1[0], c[1] + r * n1[1], c[2] + r * n1[2]);
            glNormal3dv(n0);
            glVertex3d(c[0] + r * n0[0], c[1] + r * n0[1], c[2] + r * n0[2]);
        }
        glEnd();
    }
    end_prim(s);
}

void gl3d_cylinder(gl3d_scene *s, const double a[3], const double b[3], double r)
{
    enum { NS = 32 };
    double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, u[3], v[3];
    if (norm3(d))
        return;
    perpendicular3(d, u);
    cross3(d, u, v);
    begin_prim(s, 1);
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= NS; j++) {
        double t = 2 * M_PI * j / NS, n[3];
        for (int k = 0; k < 3; k++)
            n[k] = cos(t) * u[k] + sin(t) * v[k];
        glNormal3dv(n);
        glVertex3d(b[0] + r * n[0], b[1] + r * n[1], b[2] + r * n[2]);
        glVertex3d(a[0] + r * n[0], a[1] + r * n[1], a[2] + r * n[2]);
    }
    glEnd();
    for (int end = 0; end < 2; end++) {
        const double *c = end ? b : a;
        double sg = end ? 1 : -1;
        glNormal3d(sg * d[0], sg * d[1], sg * d[2]);
        glBegin(GL_TRIANGLE_FAN);
        glVertex3dv(c);
        for (int j = 0; j <= NS; j++) {
            double t = 2 * M_PI * (end ? j : NS - j) / NS;
            glVertex3d(c[0] + r * (cos(t) * u[0] + sin(t) * v[0]),
                       c[1] + r * (cos(t) * u[1] + sin(t) * v[1]),
                       c[2] + r * (cos(t) * u[2] + sin(t) * v[2]));
        }
        glEnd();
    }
    end_prim(s);
}

void gl3d_cuboid(gl3d_scene *s, const double lo[3], const double hi[3])
{
    static const int f[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
    static const double n[6][3] = {{-1, 0, 0}, {1, 0, 0},  {0, -1, 0},
                                   {0, 1, 0},  {0, 0, -1}, {0, 0, 1}};
    begin_prim(s, 1);
    glBegin(GL_QUADS);
    for (int i = 0; i < 6; i++) {
        glNormal3dv(n[i]);
        for (int k = 0; k < 4; k++) {
            int c = f[i][k];
            glVertex3d((c & 1) ? hi[0] : lo[0], (c & 2) ? hi[1] : lo[1], (c & 4) ? hi[2] : lo[2]);
        }
    }
    glEnd();
    end_prim(s);
}

/* May the mesh join vertex (i, j) to its neighbour (i + di, j + dj) (one of di, dj is 1, the
 * other 0, or -1 for the neighbour before)? Both finite and the edge not masked out. */
static int mesh_joined(const double *xyz, int nx, int ny, const unsigned char *jx,
                       const unsigned char *jy, int i, int j, int di, int dj)
{
    int i2 = i + di, j2 = j + dj;
    if (i2 < 0 || j2 < 0 || i2 >= nx || j2 >= ny)
        return 0;
    if (!isfinite(xyz[((size_t)j2 * (size_t)nx + (size_t)i2) * 3 + 2]) ||
        !isfinite(xyz[((size_t)j * (size_t)nx + (size_t)i) * 3 + 2]))
        return 0;
    int a = di < 0 || dj < 0 ? i2 : i, b = di < 0 || dj < 0 ? j2 : j;
    if (di && jx)
        return jx[(size_t)b * (size_t)(nx - 1) + (size_t)a] != 0;
    if (dj && jy)
        return jy[(size_t)b * (size_t)nx + (size_t)a] != 0;
    return 1;
}

void gl3d_mesh(gl3d_scene *s, const double *xyz, const unsigned *rgb, int nx, int ny,
               const unsigned char *join_x, const unsigned char *join_y)
{
    if (nx < 2 || ny < 2)
        return;
    begin_prim(s, 1);
    double a = s->alpha;
#define V(i, j)         (xyz + ((size_t)(j) * (size_t)nx + (size_t)(i)) * 3)
#define J(i, j, di, dj) mesh_joined(xyz, nx, ny, join_x, join_y, i, j, di, dj)
    for (int j = 0; j + 1 < ny; j++) {
        glBegin(GL_TRIANGLES);
        for (int i = 0; i + 1 < nx; i++) {
            if (!(J(i, j, 1, 0) && J(i, j, 0, 1) && J(i + 1, j, 0, 1) && J(i, j + 1, 1, 0)))
                continue;
            static const int tri[6][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
            for (int k = 0; k < 6; k++) {
                int ii = i + tri[k][0], jj = j + tri[k][1];
                /* normal from central differences, one-sided at the edges, holes and breaks */
                int i0 = J(ii, jj, -1, 0) ? ii - 1 : ii;
                int i1 = J(ii, jj, 1, 0) ? ii + 1 : ii;
                int j0 = J(ii, jj, 0, -1) ? jj - 1 : jj;
                int j1 = J(ii, jj, 0, 1) ? jj + 1 : jj;
                double du[3], dv[3], nn[3];
                for (int q = 0; q < 3; q++) {
                    du[q] = V(i1, jj)[q] - V(i0, jj)[q];
                    dv[q] = V(ii, j1)[q] - V(ii, j0)[q];
                }
                cross3(du, dv, nn);
                if (norm3(nn)) {
                    nn[0] = nn[1] = 0;
                    nn[2] = 1;
                }
                unsigned c = rgb[(size_t)jj * (size_t)nx + (size_t)ii];
                glColor4d(((c >> 16) & 255) / 255.0, ((c >> 8) & 255) / 255.0, (c & 255) / 255.0,
                          a);
                glNormal3dv(nn);
                glVertex3dv(V(ii, jj));
            }
        }
        glEnd();
    }
#undef J
#undef V
    end_prim(s);
}

/* Rendering the recorded scene with OSMesa. */

static void setup_gl(const gl3d_scene *s)
{
    glClearColor(1, 1, 1, 1);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_NORMALIZE);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE); /* normals are given outward */
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_LINE_SMOOTH);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* key light from the upper left, behind the viewer; a weak fill from the right */
    GLfloat amb[4] = {0.55f, 0.55f, 0.55f, 1}, dif[4] = {0.6f, 0.6f, 0.6f, 1};
    GLfloat spc[4] = {0.6f, 0.6f, 0.6f, 1}, pos[4] = {-0.35f, 0.45f, 1.0f, 0};
    GLfloat dif1[4] = {0.22f, 0.22f, 0.24f, 1}, pos1[4] = {0.8f, -0.2f, 0.4f, 0};
    GLfloat none[4] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
    glLightfv(GL_LIGHT0, GL_SPECULAR, spc);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT1, GL_AMBIENT, none);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, dif1);
    glLightfv(GL_LIGHT1, GL_SPECULAR, none);
    glLightfv(GL_LIGHT1, GL_POSITION, pos1);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    /* the camera's rotation: eye coordinates (right, up, back) */
    GLdouble m[16] = {s->right[0], s->up[0], s->back[0], 0, s->right[1], s->up[1], s->back[1], 0,
                      s->right[2], s->up[2], s->back[2], 0, 0,           0,        0,          1};
    glLoadMatrixd(m);
}

/* Orthographic projection of the fitted view onto the tile at (tx, ty) supersampled px. */
static void tile_projection(const gl3d_scene *s, int tx, int ty)
{
    /* eye x -> image px: ox + scale (x - cx); tile ndc = 2 (px SS - tx) / TILE - 1 */
    double ax = 2.0 * SS * s->scale / TILE;
    double bx = 2.0 * SS * (s->ox - s->scale * s->cx) / TILE - 2.0 * tx / TILE - 1;
    double ay = 2.0 * SS * s->scale / TILE;
    double by = 1 - 2.0 * SS * (s->oy + s->scale * s->cy) / TILE + 2.0 * ty / TILE;
    double az = -2.0 / (s->zmax - s->zmin);
    double bz = 2.0 * s->zmin / (s->zmax - s->zmin) + 1;
    GLdouble m[16] = {ax, 0, 0, 0, 0, ay, 0, 0, 0, 0, az, 0, bx, by, bz, 1};
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(m);
    glMatrixMode(GL_MODELVIEW);
}

int gl3d_render(gl3d_scene *s, cairo_surface_t **out, char *err, size_t errlen)
{
    *out = NULL;
    if (s->open) {
        glEndList();
        s->open = 0;
    }
    cairo_surface_t *img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, s->w, s->h);
    if (cairo_surface_status(img) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(img);
        set_err(err, errlen, "out of memory for the 3D image");
        return GL3D_ENOMEM;
    }
    cairo_surface_flush(img);
    unsigned char *dst = cairo_image_surface_get_data(img);
    int stride = cairo_image_surface_get_stride(img);
    setup_gl(s);
    glViewport(0, 0, TILE, TILE);
    const int fin = TILE / SS; /* final px per tile side */
    for (int ty = 0; ty < s->h; ty += fin)
        for (int tx = 0; tx < s->w; tx += fin) {
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            tile_projection(s, tx * SS, ty * SS);
            glCallList(s->list);
            glFinish();
            int nw = s->w - tx < fin ? s->w - tx : fin, nh = s->h - ty < fin ? s->h - ty : fin;
            for (int y = 0; y < nh; y++) {
                uint32_t *row = (uint32_t *)(dst + (size_t)(ty + y) * (size_t)stride) + tx;
                for (int x = 0; x < nw; x++) {
                    unsigned acc[3] = {0, 0, 0};
                    for (int j = 0; j < SS; j++) {
                        /* OSMesa rows run bottom up */
                        const unsigned char *src =
                            s->buf +
                            ((size_t)(TILE - 1 - (y * SS + j)) * TILE + (size_t)x * SS) * 4;
                        for (int i = 0; i < SS; i++)
                            for (int c = 0; c < 3; c++)
                                acc[c] += src[i * 4 + c];
                    }
                    unsigned r = (acc[0] + SS * SS / 2) / (SS * SS),
                             g = (acc[1] + SS * SS / 2) / (SS * SS),
                             b = (acc[2] + SS * SS / 2) / (SS * SS);
                    row[x] = 0xff000000u | (r << 16) | (g << 8) | b;
                }
            }
        }
    cairo_surface_mark_dirty(img);
    *out = img;
    return GL3D_OK;
}
