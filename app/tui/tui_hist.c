/*
 * The explorer's history (tui_hist.h). Undo keeps whole parameter sets, so a step that
 * changed several values (back to the preset's) is undone as one; what is recorded for the
 * replay is the list of settings tui_params_diff finds, applied in the same order live and
 * off-screen. The strip is a ring of stretches; the newest is updated every frame.
 */
#include "tui_hist.h"
#include "status.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The settings that are stored as they are given (no alias, nothing derived). */
static const char *const direct[] = {
    "rho", "nu_p",   "nu_m",   "h",       "omega", "mu_p", "mu_m",         "l",       "g", "m",
    "M",   "lambda", "theta0", "dtheta0", "X0",    "dX0",  "normal_force", "friction"};

int tui_params_diff(const capsule_params *from, const capsule_params *to, tui_change *c, int max,
                    capsule_params *result)
{
    capsule_params r = *from;
    int n = 0;
    for (size_t k = 0; k < sizeof direct / sizeof direct[0] && n < max; k++) {
        int i = params_find(direct[k]);
        if (i < 0)
            continue;
        double want = params_get(to, i);
        if (params_get(&r, i) == want)
            continue;
        if (params_set(&r, i, want) != CAP_OK)
            continue;
        c[n].param = i;
        c[n].value = want;
        n++;
    }
    /* lambda sets M = lambda m: when the target was made by setting M, set M again last */
    int iM = params_find("M");
    if (iM >= 0 && n < max && r.M != to->M && params_set(&r, iM, to->M) == CAP_OK) {
        c[n].param = iM;
        c[n].value = to->M;
        n++;
    }
    *result = r;
    return n;
}

void tui_hist_push(tui_hist *h, const capsule_params *before, const capsule_params *after)
{
    h->n = h->pos;
    if (h->n == TUI_HIST_MAX) {
        memmove(h->before, h->before + 1, (TUI_HIST_MAX - 1) * sizeof h->before[0]);
        memmove(h->after, h->after + 1, (TUI_HIST_MAX - 1) * sizeof h->after[0]);
        h->n--;
    }
    h->before[h->n] = *before;
    h->after[h->n] = *after;
    h->pos = ++h->n;
}

void tui_hist_pop(tui_hist *h, const capsule_params *after)
{
    if (h->pos > 0 && h->pos == h->n && !memcmp(&h->after[h->pos - 1], after, sizeof *after))
        h->n = --h->pos;
}

int tui_hist_undo(tui_hist *h, capsule_params *target)
{
    if (h->pos == 0)
        return -1;
    *target = h->before[--h->pos];
    return 0;
}

int tui_hist_redo(tui_hist *h, capsule_params *target)
{
    if (h->pos >= h->n)
        return -1;
    *target = h->after[h->pos++];
    return 0;
}

void tui_strip_begin(tui_strip *s, double tau, const char *what)
{
    if (s->n == TUI_STRIP_MAX) {
        memmove(s->seg, s->seg + 1, (TUI_STRIP_MAX - 1) * sizeof s->seg[0]);
        s->n--;
    }
    tui_segment *g = &s->seg[s->n++];
    snprintf(g->what, sizeof g->what, "%s", what);
    g->tau = tau;
    g->avg = NAN;
    g->n = 0;
}

void tui_strip_update(tui_strip *s, double avg, int n)
{
    if (s->n == 0 || n < 1)
        return;
    s->seg[s->n - 1].avg = avg;
    s->seg[s->n - 1].n = n;
}
