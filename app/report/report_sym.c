/*
 * The model as report.md states it (its document, installed beside the binary; the attractor
 * ids; the averages), and the symmetry theta -> -theta, X -> -X, tau -> tau + T/2 (docs/MODEL.md
 * 3.1) with its evidence: the basins of Table 2 PS2 at nu = 1.3 and 0.1, as their figures'
 * commands print them (the attractors, their shares and speeds, the one the paper's start
 * reaches).
 */
#include "report.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "preset.h"

int report_model(report_ctx *c, FILE *f)
{
    char doc[4200];
    int have = preset_doc_find("docs/MODEL.md", doc, sizeof doc) == 0;
    fputs("## The model\n\n"
          "The full statement is docs/MODEL.md, installed as PREFIX/share/doc/capsule/MODEL.md",
          f);
    if (have)
        fprintf(f, " (here: %s)", doc);
    (void)c;
    fputs(". With τ = ω_n t, X = x/l and θ = 0 the pendulum upright (π/2 horizontal, π "
          "hanging), the program integrates the paper's Eqs. 14-15:\n\n"
          "    θ'' − cos θ X'' − sin θ + ρ θ + ν θ' = h cos ωτ\n"
          "    (λ+1) X'' − cos θ θ'' + sin θ θ'² + F = 0\n\n"
          "with the holding force D = cos θ θ'' − sin θ θ'² and the normal force "
          "N = (λ+1) − sin θ θ'' − cos θ θ'² − (ρθ + νθ') sin θ (Eq. 4). Friction: F = +μ+ N "
          "sliding forward, −μ− N sliding backward, F = D while stuck (X' = 0). The capsule "
          "stays stuck while −μ− N ≤ D ≤ μ+ N and slides the instant D leaves that band; a "
          "slide that stops sticks if D is inside the band, else reverses; N ≤ 0 (lift-off) "
          "ends the run. Each switch is located to 1e-12 in τ on the dense output of an "
          "adaptive DOP853. Variants: `normal_force=rigid` drops N's last term, "
          "`friction=sign` is the paper's Sign() without stick events, `equations=eq18` its "
          "Eq. 18 as printed.\n\n"
          "| parameter | meaning | Table 2 PS1 / PS2 / PS3 |\n|---|---|---|\n"
          "| ρ = k/(m g l) | torsion stiffness | swept / 0.9 / 1.2 |\n"
          "| ν = c/(m l² ω_n) | pivot damping | 0.8 / swept / 0.6 |\n"
          "| h = A/(m g l) | torque amplitude | 1 / 1 / 0.5 (assumed) |\n"
          "| ω = Ω/ω_n | forcing frequency | 1.7 / 1.7 / 0.314 (assumed) |\n"
          "| λ = M/m | mass ratio, as printed | 3.6 / 3.6 / 10 |\n"
          "| μ+ = μ− | Coulomb friction | 0.01 / 0.01 / 0.01 |\n\n"
          "with m = 0.138 kg, l = 0.3 m, g = 9.81 m/s² and the start (θ, θ', X, X')(0) = "
          "(π/3, 0, 0, 0); the sets are the shipped presets (`capsule presets`).\n\n"
          "Attractors: P1+ travels forward with the forcing's period (the number is the "
          "period), P1− is its mirror image (θ → −θ, X → −X, half a period later) and travels "
          "backward as fast; s marks a motion that is its own mirror image (P1s, P3s, P5s) and "
          "does not travel.\n\n"
          "Units: progression in cm per forcing period, angles in rad, time in τ; averages "
          "are taken once the stroboscopic map has converged, or after `--transient N`.\n\n",
          f);
    return have ? 0 : -1;
}

/* The basins figure of file: its note read (the attractors in it, their shares and speeds,
 * the start's attractor) into one sentence of f; the first two entries into ids, cm, share. */
typedef struct basin_read {
    int n;
    char id[8][16];
    double share[8], cm[8], stopped;
    char start[16];
    const report_out *o;
} basin_read;

static int read_basins(report_ctx *c, const char *file, basin_read *b)
{
    memset(b, 0, sizeof *b);
    long k = report_figure_find(file);
    b->o = k >= 0 ? report_figure_out(c, (size_t)k) : NULL;
    if (!b->o || b->o->status != 0)
        return -1;
    const char *t = strstr(b->o->text, "stopped;");
    if (report_scan(b->o, 0, 1,
                    "capsule: figure basins: %*d attractors, %*g%% of %*d starts go "
                    "forward, %*g%% without a period, %lf%%",
                    &b->stopped) != 0 ||
        !t)
        return -1;
    for (t += 8; b->n < 8 && t && *t == ' ';) {
        if (sscanf(t, " %15s %lf%% at %lf cm per period", b->id[b->n], &b->share[b->n],
                   &b->cm[b->n]) != 3)
            break;
        b->n++;
        t = strchr(t, ',');
        t = t ? t + 1 : NULL;
    }
    const char *s = strstr(b->o->text, "the cell of the start");
    if (s)
        sscanf(strstr(s, ": ") ? strstr(s, ": ") + 2 : "", "%15s", b->start);
    return b->n > 0 ? 0 : -1;
}

static void basins_sentence(const basin_read *b, FILE *f)
{
    for (int i = 0; i < b->n; i++) {
        char v[32];
        fprintf(f, "%s %s %.1f%% (%s cm per period)", i ? (i + 1 == b->n ? " and" : ",") : "",
                b->id[i], b->share[i], report_num(v, sizeof v, b->cm[i]));
    }
    fprintf(f, "; %.1f%% lift off", b->stopped);
}

int report_symmetry(report_ctx *c, FILE *f)
{
    fputs("## The mirror symmetry (not in the paper)\n\n"
          "With μ+ = μ− and ν+ = ν− Eqs. 14-15 do not change when θ and X change sign and "
          "time moves by half a period (docs/MODEL.md 3.1). So every motion that is not its "
          "own mirror image has a twin that travels the other way at the same speed, and the "
          "start decides which one a run reaches; a self-symmetric motion does not travel.\n\n",
          f);
    basin_read b13, b01;
    char q[2][REPORT_CMD + 16];
    if (read_basins(c, "fig-basins-nu13.png", &b13) ||
        read_basins(c, "fig-basins-nu01.png", &b01)) {
        report_failed(f, b13.o ? b01.o : b13.o);
        return -1;
    }
    fputs("Ours: at ν = 1.3 the starts (θ0, θ′0) reach", f);
    basins_sentence(&b13, f);
    fprintf(f, "; the paper's start reaches %s (%s). At ν = 0.1 the basins interleave:",
            b13.start[0] ? b13.start : "(none)", report_q(q[0], sizeof q[0], b13.o));
    basins_sentence(&b01, f);
    fprintf(f,
            "; the paper's start reaches %s (%s), so Fig. 8's sweep from the paper's start "
            "goes backward at light damping while a sweep that follows the attractor does "
            "not.\n\n"
            "Figure: fig-basins-nu13.png, fig-basins-nu01.png.\n\n",
            b01.start[0] ? b01.start : "(none)", report_q(q[1], sizeof q[1], b01.o));
    char ours[240];
    snprintf(ours, sizeof ours, "at ν = 1.3 %s and %s, %.1f%% and %.1f%% of the starts", b13.id[0],
             b13.n > 1 ? b13.id[1] : "-", b13.share[0], b13.n > 1 ? b13.share[1] : 0);
    report_row_add(c, "(not in the paper) the mirror symmetry", "-", ours,
                   "a motion and its mirror image coexist; a self-symmetric one stands still",
                   "fig-basins-nu13.png", q[0]);
    return 0;
}
