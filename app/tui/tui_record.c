/*
 * The explorer's record of its run (tui_record.h). Core's step observer walks each accepted
 * step: it hands over the samples and the Poincare points (each with the time stuck since the
 * previous one) that fall inside it; here they go into rings that keep the newest ones.
 * Averages use only points since the last change, so a new parameter value starts its own
 * statistics.
 */
#include "tui_record.h"
#include "analysis.h"

#include <math.h>
#include <string.h>

static int push_sample(void *user, double tau, const double y[4], int phase)
{
    tui_record *r = user;
    tui_sample *s = &r->ring[r->rhead];
    s->tau = tau;
    memcpy(s->y, y, sizeof s->y);
    s->phase = phase;
    r->rhead = (r->rhead + 1) % TUI_RING;
    if (r->rn < TUI_RING)
        r->rn++;
    return 0;
}

static int push_pc(void *user, double tau, const double y[4], double stick)
{
    tui_record *r = user;
    memcpy(r->pc[r->pchead], y, sizeof r->pc[0]);
    r->pc_tau[r->pchead] = tau;
    r->pc_stick[r->pchead] = stick;
    r->pchead = (r->pchead + 1) % TUI_NPC;
    if (r->pcn < TUI_NPC)
        r->pcn++;
    r->pc_since++;
    return 0;
}

static double pc_stick_back(const tui_record *r, size_t k)
{
    return r->pc_stick[(r->pchead + TUI_NPC - 1 - k) % TUI_NPC];
}

const tui_sample *tui_record_sample(const tui_record *r, size_t k)
{
    return &r->ring[(r->rhead + TUI_RING - 1 - k) % TUI_RING];
}

const double *tui_record_pc(const tui_record *r, size_t k)
{
    return r->pc[(r->pchead + TUI_NPC - 1 - k) % TUI_NPC];
}

size_t tui_record_trail(const tui_record *r, double periods)
{
    size_t n = (size_t)(periods * TUI_SPP);
    return n > r->rn ? r->rn : n;
}

size_t tui_record_npc(const tui_record *r, size_t max)
{
    size_t n = (size_t)(r->pc_since < (long)r->pcn ? r->pc_since : (long)r->pcn);
    return n > max ? max : n;
}

void tui_record_reset(tui_record *r, const capsule_params *p, double tau, const double y[4],
                      int phase)
{
    r->rn = r->rhead = 0;
    r->pcn = r->pchead = 0;
    r->pc_since = 0;
    r->T = params_period(p);
    push_sample(r, tau, y, phase);
    push_pc(r, tau, y, 0.0);
    observe_init(&r->obs);
    r->obs.user = r;
    r->obs.on_sample = push_sample;
    r->obs.on_point = push_pc;
    observe_samples(&r->obs, NULL, tau, r->T / TUI_SPP, 1);
    observe_points(&r->obs, r->T, (long)floor(tau / r->T + 0.5) + 1);
}

void tui_record_retime(tui_record *r, const capsule_params *p, double tau)
{
    r->T = params_period(p);
    long next_pc = (long)floor(tau / r->T) + 1;
    if ((double)next_pc * r->T <= tau)
        next_pc++;
    observe_points(&r->obs, r->T, next_pc);
    /* the samples go on from the next one due, at the new spacing */
    double dts = r->T / TUI_SPP, next = r->obs.origin + (double)r->obs.next * r->obs.dts;
    if (next < tau || next > tau + dts)
        next = tau + dts;
    observe_samples(&r->obs, NULL, next, dts, 0);
    r->pc_since = 0;
}

int tui_record_on_step(void *user, const sim *s, double t0, double t1)
{
    tui_record *r = user;
    return observe_on_step(&r->obs, s, t0, t1);
}

void tui_record_stats(const tui_record *r, tui_stats *st)
{
    long avail = r->pc_since - 1;
    if (avail > (long)r->pcn - 1)
        avail = (long)r->pcn - 1;
    int n = avail > TUI_WIN ? TUI_WIN : (int)avail;
    st->n = n > 0 ? n : 0;
    st->avg = NAN;
    st->stick = NAN;
    st->period = -1;
    if (n >= 1) {
        st->avg = (tui_record_pc(r, 0)[2] - tui_record_pc(r, (size_t)n)[2]) / n;
        double s = 0;
        for (int k = 0; k < n; k++)
            s += pc_stick_back(r, (size_t)k);
        st->stick = s / (n * r->T);
    }
    /* The period from the newest points only, so the transient's first points do not hide a
     * settled orbit. */
    int navail = (int)tui_record_npc(r, (size_t)TUI_NPC);
    if (navail >= 4)
        st->period = 0;
    for (int m = 8; m <= 2 * ANALYSIS_MAX_PERIOD; m *= 2) {
        int mm = m < navail ? m : navail;
        if (mm < 4)
            break;
        double pts[2 * ANALYSIS_MAX_PERIOD][4];
        for (int k = 0; k < mm; k++)
            memcpy(pts[k], tui_record_pc(r, (size_t)(mm - 1 - k)), sizeof pts[0]);
        int per = analysis_detect_period((const double(*)[4])pts, mm);
        if (per > 0) {
            st->period = per;
            break;
        }
        if (mm < m)
            break;
    }
}
