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
    int have = preset_doc_find("MODEL.md", doc, sizeof doc) == 0;
    const report_out *help = report_exec(c, "run --help", NULL, NULL);
    char q[REPORT_CMD + 16];
    fputs("## The model, its attractors and its numbers\n\n"
          "The model (the equations as integrated, the stick-slip switching rules, the normal "
          "force N and its two variants, and the table of every parameter with its default, "
          "range and unit) is docs/MODEL.md in the source tree, installed as "
          "PREFIX/share/doc/capsule/MODEL.md",
          f);
    if (have)
        fprintf(f, " (for the program that made this report: %s)", doc);
    fputs("; the sections cited below are its sections (equations 2, switching 2.2, N 2.3, "
          "parameters 1.1, attractor ids 5.7). The paper's parameter sets are the shipped "
          "presets (`capsule presets`).\n\n"
          "Attractors are named by their period and direction of travel (docs/MODEL.md 5.7): "
          "P1+ is a motion of period one forcing period that travels forward, P1− its mirror "
          "image (θ → −θ, X → −X, half a period later), which travels backward at the same "
          "speed; P1+ and P1− always name such a pair of coexisting attractors. A motion that "
          "is its own mirror image is marked s (P1s, P3s, P5s) and travels nowhere. A branch "
          "whose progression changes sign is one motion; its stretches are named by the way "
          "they travel, forward or backward, never by these ids.\n\n",
          f);
    fprintf(f,
            "Numbers: progression in cm per forcing period, angles in rad (θ = 0 upright), "
            "time τ = ω_n t. An average is over the recorded periods after the transient, and "
            "the transient ends when the stroboscopic map has converged, unless a command "
            "fixes it with --transient N (%s); each figure's footer says which.\n\n",
            report_q(q, sizeof q, help));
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
          "With symmetric friction and damping (μ+ = μ−, ν+ = ν−, the paper's Sect. 2.2) Eqs. "
          "14-15 do not change when θ and X change sign and time moves by half a forcing "
          "period (docs/MODEL.md 3.1). So every motion that is not its own mirror image has a "
          "mirror image that travels the other way at the same speed, and which of the two a "
          "run reaches depends on its start; a motion that is its own image travels nowhere, "
          "each half period undoing the progression of the one before.\n\n",
          f);
    basin_read b13, b01;
    char q[2][REPORT_CMD + 16];
    if (read_basins(c, "fig-basins-nu13.png", &b13) ||
        read_basins(c, "fig-basins-nu01.png", &b01)) {
        report_failed(f, b13.o ? b01.o : b13.o);
        return -1;
    }
    fputs("Ours: at ν = 1.3 the starts (θ0, θ′0) of a grid over the plane reach", f);
    basins_sentence(&b13, f);
    fprintf(f,
            ", and the paper's start lies in the basin of %s (%s). At ν = 0.1 the basins "
            "interleave finely:",
            b13.start[0] ? b13.start : "(none)", report_q(q[0], sizeof q[0], b13.o));
    basins_sentence(&b01, f);
    fprintf(f,
            "; there the paper's start reaches %s (%s), which is why Fig. 8's sweep from the "
            "paper's start goes backward at some light dampings, and why a sweep that follows "
            "the attractor does not. The mirror pair goes at the same speed in both.\n\n"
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
