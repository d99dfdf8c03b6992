/*
 * The status line's motion (tui_motion.h). The stability job answers for the period the record
 * reported (tui_stab_frame shows an answer only for that period), so the job's least period, its
 * multiplier and its attractor are one answer; before it comes the record's converged cycle is
 * shown alone. The texts are short sentences with fixed-width numbers.
 */
#include "tui_motion.h"
#include "params.h"
#include "tui_text.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void tui_motion_of(const tui_stats *st, const tui_stability *b, int friction, int stopped,
                   tui_motion *m)
{
    memset(m, 0, sizeof *m);
    m->multiplier = m->lyapunov = NAN;
    m->residual = st->residual;
    m->q = st->q;
    m->eta = st->eta;
    m->since = st->since;
    m->period = st->period > 0 ? st->period : 0;
    if (stopped) {
        m->state = TMO_STOPPED;
        return;
    }
    if (st->period < 0 || st->settling) {
        m->state = TMO_SETTLING;
        return;
    }
    if (friction == FRICTION_SIGN) {
        /* no Newton's method: the least period the points repeat with, as capsule run says */
        m->state = st->period > 0 ? TMO_NOLIN : TMO_NOPERIOD;
        m->period = st->least > 0 ? st->least : m->period;
        return;
    }
    if (!b->known) {
        m->state = st->period > 0 ? TMO_PENDING : TMO_NOPERIOD;
        return;
    }
    if (isfinite(b->multiplier)) {
        m->state = TMO_PERIODIC;
        m->period = b->period;
        m->multiplier = b->multiplier;
        m->direction = b->direction;
        snprintf(m->attractor, sizeof m->attractor, "%s", b->attractor);
        return;
    }
    m->lyapunov = b->lyapunov;
    m->chaotic = b->chaotic;
    m->state = st->period > 0 ? TMO_NOORBIT : TMO_NOPERIOD;
}

/* "2.1e-05" or "—" */
static void num_or_dash(char *buf, size_t len, double v, int utf8)
{
    if (isfinite(v))
        snprintf(buf, len, "%.1e", v);
    else
        snprintf(buf, len, "%s", utf8 ? "—" : "-");
}

static void settling_text(const tui_motion *m, int compact, int utf8, char *out, size_t len)
{
    char r[32], eta[48] = "";
    num_or_dash(r, sizeof r, m->residual, utf8);
    if (isfinite(m->eta) && m->eta < 999.5)
        snprintf(eta, sizeof eta, compact ? " ~%.0fT" : " ~%.0f T", ceil(m->eta));
    else if (!isfinite(m->q) && !compact)
        snprintf(eta, sizeof eta, " · %ld T so far", m->since > 0 ? m->since - 1 : 0);
    if (compact) {
        snprintf(out, len, "settling %s%s", r, eta);
        return;
    }
    char q[32] = "";
    if (isfinite(m->q))
        snprintf(q, sizeof q, " %s%.3f/T", utf8 ? "×" : "x", m->q);
    snprintf(out, len, "settling: residual %s%s%s", r, q, eta);
}

void tui_motion_text(const tui_motion *m, int compact, int utf8, char *out, size_t len)
{
    const char *mu = utf8 ? "|μ₁|" : "|mu1|", *la = utf8 ? "λ₁" : "lambda1";
    const char *arrow = m->direction > 0   ? (utf8 ? "→" : ">")
                        : m->direction < 0 ? (utf8 ? "←" : "<")
                                           : (compact ? "" : " standing");
    switch (m->state) {
    case TMO_SETTLING:
        settling_text(m, compact, utf8, out, len);
        break;
    case TMO_PENDING:
        /* the cycle the map converged to may be a multiple of the least period: the job says
         * which (Newton's method on that cycle's map) */
        snprintf(out, len, compact ? "converged %s" : "converged · finding its orbit %s",
                 utf8 ? "…" : "...");
        break;
    case TMO_PERIODIC:
        if (compact)
            snprintf(out, len, "%s%s %s %.3f", m->attractor, arrow, mu, m->multiplier);
        else
            snprintf(out, len, "%s%s%s · period-%d · %s %.4f %s", m->attractor,
                     m->direction ? " " : "", arrow, m->period, mu, m->multiplier,
                     m->multiplier < 1 ? "stable" : "unstable");
        break;
    case TMO_NOORBIT:
        if (!isfinite(m->lyapunov))
            snprintf(out, len, compact ? "P%d? no orbit" : "period-%d, no orbit by Newton",
                     m->period);
        else if (compact)
            snprintf(out, len, "P%d? %s %+.3f", m->period, la, m->lyapunov);
        else
            snprintf(out, len, "period-%d, no orbit by Newton · %s %+.4f", m->period, la,
                     m->lyapunov);
        break;
    case TMO_NOPERIOD:
        if (!isfinite(m->lyapunov) && compact)
            snprintf(out, len, "no period %s", utf8 ? "…" : "...");
        else if (!isfinite(m->lyapunov))
            snprintf(out, len, "no period ≤ 32 · %s %s", la, utf8 ? "…" : "...");
        else if (compact)
            snprintf(out, len, "%s %+.3f%s", la, m->lyapunov, m->chaotic ? " chaos" : "");
        else
            snprintf(out, len, "no period ≤ 32 · %s %+.4f %s", la, m->lyapunov,
                     m->chaotic ? "chaotic" : "not chaotic");
        break;
    case TMO_NOLIN:
        /* no Newton's method here: the period the points repeat with is all that is known */
        snprintf(out, len, compact ? "P%d, no %s" : "period-%d · no %s: friction = sign", m->period,
                 mu);
        break;
    default:
        snprintf(out, len, "stopped");
        break;
    }
    if (!utf8) {
        /* the only non-ASCII left: ≤ */
        char *p = strstr(out, "≤");
        if (p) {
            memmove(p + 2, p + 3, strlen(p + 3) + 1);
            p[0] = '<';
            p[1] = '=';
        }
    }
    char cut[256];
    tui_utf8_clip(out, compact ? TUI_MOTION_COMPACT : TUI_MOTION_WIDTH, cut, sizeof cut);
    snprintf(out, len, "%s", cut);
}
