/*
 * Retained 3D figures: fig3d_*_new copies a spec and everything it points to (curves, grid
 * values, labels) into one object, so a figure can be built in one place and written in
 * another, as a plot_figure is; fig3d_save renders the copy with the kind's drawing function.
 * Every copy is recorded in the object's list of allocations and freed with it.
 */
#include "fig3d.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum fig3d_kind { K_PHASE, K_SURFACE, K_MECH };

struct fig3d_figure {
    int kind;
    fig3d_phase_spec phase;
    fig3d_surface_spec surface;
    fig3d_mech_spec mech;
    void **own; /* every copy made for this figure */
    size_t nown, capown;
    int err;
};

/* A copy of n bytes at p that the figure owns (NULL for NULL; sets f->err on failure). */
static void *keep(fig3d_figure *f, const void *p, size_t n)
{
    if (!p || f->err)
        return NULL;
    if (f->nown == f->capown) {
        size_t nc = f->capown ? 2 * f->capown : 16;
        void **no = realloc(f->own, nc * sizeof *no);
        if (!no) {
            f->err = 1;
            return NULL;
        }
        f->own = no;
        f->capown = nc;
    }
    void *c = malloc(n ? n : 1);
    if (!c) {
        f->err = 1;
        return NULL;
    }
    memcpy(c, p, n);
    f->own[f->nown++] = c;
    return c;
}

static const char *keep_str(fig3d_figure *f, const char *s)
{
    return s ? keep(f, s, strlen(s) + 1) : NULL;
}

/* The figure's own copies of a spec's texts, in place (NULL-terminated list of fields). */
static void keep_texts(fig3d_figure *f, const char **const *field)
{
    for (; *field; field++)
        **field = keep_str(f, **field);
}

static fig3d_figure *figure_new(int kind)
{
    fig3d_figure *f = calloc(1, sizeof *f);
    if (f)
        f->kind = kind;
    return f;
}

/* The finished copy, or NULL (everything freed) when a copy failed. */
static fig3d_figure *finish(fig3d_figure *f)
{
    if (f && f->err) {
        fig3d_free(f);
        return NULL;
    }
    return f;
}

fig3d_figure *fig3d_phase_new(const fig3d_phase_spec *s)
{
    fig3d_figure *f = s && s->npanels >= 0 ? figure_new(K_PHASE) : NULL;
    if (!f)
        return NULL;
    fig3d_phase_spec *c = &f->phase;
    *c = *s;
    size_t np = (size_t)s->npanels;
    fig3d_panel *panels = keep(f, s->panels, np * sizeof *panels);
    for (size_t i = 0; panels && i < np; i++) {
        fig3d_panel *P = &panels[i];
        P->title = keep_str(f, P->title);
        fig3d_curve *cv = keep(f, P->curves, (size_t)P->ncurves * sizeof *cv);
        for (int k = 0; cv && k < P->ncurves; k++)
            cv[k].p = keep(f, cv[k].p, cv[k].n * sizeof cv[k].p[0]);
        P->curves = cv;
    }
    c->panels = panels;
    keep_texts(f, (const char **const[]){&c->xlabel, &c->ylabel, &c->zlabel, &c->caption, NULL});
    return finish(f);
}

fig3d_figure *fig3d_surface_new(const fig3d_surface_spec *s)
{
    fig3d_figure *f = s && s->nx >= 0 && s->ny >= 0 ? figure_new(K_SURFACE) : NULL;
    if (!f)
        return NULL;
    fig3d_surface_spec *c = &f->surface;
    *c = *s;
    c->z = keep(f, s->z, (size_t)s->nx * (size_t)s->ny * sizeof *s->z);
    if (s->nx >= 2 && s->ny >= 2) {
        c->join_x = keep(f, s->join_x, (size_t)(s->nx - 1) * (size_t)s->ny);
        c->join_y = keep(f, s->join_y, (size_t)s->nx * (size_t)(s->ny - 1));
    }
    keep_texts(f, (const char **const[]){&c->xlabel, &c->ylabel, &c->zlabel, &c->title, &c->caption,
                                         NULL});
    return finish(f);
}

fig3d_figure *fig3d_mechanism_new(const fig3d_mech_spec *s)
{
    fig3d_figure *f = s ? figure_new(K_MECH) : NULL;
    if (!f)
        return NULL;
    f->mech = *s;
    keep_texts(f, (const char **const[]){&f->mech.title, &f->mech.caption, NULL});
    return finish(f);
}

int fig3d_save(const fig3d_figure *f, const char *path, char *err, size_t errlen)
{
    if (!f || !path) {
        if (err && errlen)
            snprintf(err, errlen, "no figure or no file name");
        return -1;
    }
    switch (f->kind) {
    case K_PHASE:
        return fig3d_phase(&f->phase, path, err, errlen);
    case K_SURFACE:
        return fig3d_surface(&f->surface, path, err, errlen);
    default:
        return fig3d_mechanism(&f->mech, path, err, errlen);
    }
}

void fig3d_free(fig3d_figure *f)
{
    if (!f)
        return;
    for (size_t i = 0; i < f->nown; i++)
        free(f->own[i]);
    free(f->own);
    free(f);
}
