/*
 * The explorer's record of its run (tui_record.h). Core's step observer walks each accepted
 * step: it hands over the samples and the Poincare points (each with the time stuck since the
 * previous one) that fall inside it; here they go into rings that keep the newest ones.
 * Averages use only points since the last change, so a new parameter value starts its own
 * statistics; so does the convergence test (core/converge.c), which says, as it does for the
 * transient of capsule run, whether the run has settled.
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

/* The convergence test's verdict after each point, by analysis_run's rule for its transient,
 * kept once given: converged; or still settling while fewer than settle_min periods have passed
 * (and 16 at least), or while the map contracts and its estimate says the tolerance is in reach
 * within settle_max; else given up. */
static void judge(tui_record *r)
{
    if (r->cycle || r->gave_up)
        return;
    if (r->cv.cycle) {
        r->cycle = r->cv.cycle;
        return;
    }
    int nmin = r->settle_min > 0 ? r->settle_min : 100;
    int nmax = r->settle_max > 0 ? r->settle_max : ANALYSIS_TRANSIENT_MAX;
    long n = r->pc_since - 1; /* periods since the change (its first point is its start) */
    if (n >= nmax ||
        (n >= nmin && n > 16 && !(r->cv.contracting && n + converge_eta(&r->cv) <= nmax)))
        r->gave_up = 1;
}

/* The convergence test starts again (a reset or a change: the points before are another
 * motion's). */
static void settle_reset(tui_record *r)
{
    energy_init(&r->en);
    r->last.valid = 0;
    r->en_n = 0;
    converge_init(&r->cv, r->conv_tol > 0 ? r->conv_tol : ANALYSIS_CONV_TOL, ANALYSIS_MAX_PERIOD);
    r->cycle = 0;
    r->gave_up = 0;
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
    converge_push(&r->cv, y);
    judge(r);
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
    r->gen++;
    r->T = params_period(p);
    settle_reset(r);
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
    r->gen++;
    settle_reset(r);
}

int tui_record_on_step(void *user, const sim *s, double t0, double t1)
{
    tui_record *r = user;
    r->en_n += energy_period_step(&r->en, s, t0, t1, &r->last);
    return observe_on_step(&r->obs, s, t0, t1);
}

/* The convergence test's verdict and estimates into st. */
static void settled(const tui_record *r, tui_stats *st)
{
    st->since = r->pc_since;
    st->residual = r->cv.residual;
    st->q = r->cv.q;
    st->eta = r->cycle ? 0 : converge_eta(&r->cv);
    st->converged = r->cycle > 0;
    st->settling = !r->cycle && !r->gave_up;
    if (st->converged)
        st->period = r->cycle;
}

/* The period the newest Poincare points repeat with, in windows of 8, 16, ... points (so the
 * transient's first points do not hide a settled orbit); 0 none. */
static int newest_period(const tui_record *r)
{
    int navail = (int)tui_record_npc(r, (size_t)TUI_NPC);
    for (int m = 8; m <= 2 * ANALYSIS_MAX_PERIOD; m *= 2) {
        int mm = m < navail ? m : navail;
        if (mm < 4)
            break;
        double pts[2 * ANALYSIS_MAX_PERIOD][4];
        for (int k = 0; k < mm; k++)
            memcpy(pts[k], tui_record_pc(r, (size_t)(mm - 1 - k)), sizeof pts[0]);
        int per = analysis_detect_period((const double(*)[4])pts, mm);
        if (per > 0)
            return per;
        if (mm < m)
            break;
    }
    return 0;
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
    st->least = 0;
    if (n >= 1) {
        st->avg = (tui_record_pc(r, 0)[2] - tui_record_pc(r, (size_t)n)[2]) / n;
        double s = 0;
        for (int k = 0; k < n; k++)
            s += pc_stick_back(r, (size_t)k);
        st->stick = s / (n * r->T);
    }
    st->energy = r->last;
    st->energy.valid = r->last.valid && r->en_n >= 2; /* a whole period, not the change's part */
    settled(r, st);
    if (st->settling)
        return;
    st->least = newest_period(r);
    if (!st->converged)
        st->period = st->least; /* given up: the newest points' period, 0 none */
}
