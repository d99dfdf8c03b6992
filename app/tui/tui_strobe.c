/*
 * The Poincare section's store (tui_strobe.h): a ring of points with a tag each; the record's
 * ring holds its newest TUI_NPC points, of which those not taken yet are copied oldest first.
 */
#include "tui_strobe.h"

#include <stdio.h>
#include <string.h>

void tui_strobe_clear(tui_strobe *s)
{
    s->n = s->head = 0;
    s->seen = 0;
    s->run = 0;
    memset(s->id, 0, sizeof s->id);
}

void tui_strobe_new_run(tui_strobe *s)
{
    s->run++;
    s->id[s->run % TUI_STROBE_RUNS][0] = '\0';
    s->seen = 0;
}

void tui_strobe_feed(tui_strobe *s, const tui_record *r, int settled)
{
    if (r->gen != s->seen_gen || r->pc_since < s->seen) {
        s->seen = 0; /* the record started again (a change): all its points are new */
        s->seen_gen = r->gen;
    }
    long fresh = r->pc_since - s->seen;
    long have = (long)tui_record_npc(r, TUI_NPC);
    if (fresh > have)
        fresh = have;
    for (long k = fresh; k-- > 0;) {
        const double *y = tui_record_pc(r, (size_t)k);
        s->th[s->head] = (float)y[0];
        s->dth[s->head] = (float)y[1];
        s->tag[s->head] = 2 * s->run + (settled ? 1 : 0);
        s->head = (s->head + 1) % TUI_STROBE_MAX;
        if (s->n < TUI_STROBE_MAX)
            s->n++;
    }
    s->seen = r->pc_since;
}

void tui_strobe_name(tui_strobe *s, const char *id)
{
    snprintf(s->id[s->run % TUI_STROBE_RUNS], ATTRACTOR_ID_LEN, "%s", id ? id : "");
}

const char *tui_strobe_point(const tui_strobe *s, int k, double *th, double *dth)
{
    int i = (s->head - s->n + k + TUI_STROBE_MAX) % TUI_STROBE_MAX;
    *th = s->th[i];
    *dth = s->dth[i];
    int tag = s->tag[i], run = tag / 2;
    if (!(tag & 1) || s->run - run >= TUI_STROBE_RUNS)
        return "";
    return s->id[run % TUI_STROBE_RUNS];
}
