/*
 * capsule report: the figures that reproduce the paper's Figs. 2-14 from its
 * parameter sets (the shipped presets), with the branches behind Figs. 3 and 8 followed by
 * continuation beside them, written into one directory with report.md, which lists
 * each figure, its parameters, the exact command that makes it alone and how it differs from
 * the paper's figure. Every figure goes through cmd_figure with the listed arguments, so the
 * command in the index is the one that was run. report.md is written first, marked incomplete,
 * and rewritten complete at the end: a report killed midway says so.
 */
#include "cli.h"
#include "commands.h"
#include "fileio.h"

#include <errno.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

typedef struct entry {
    const char *file;
    const char *paper; /* the paper's figure */
    const char *args;  /* arguments of capsule figure, space-separated */
    const char *params;
    const char *notes; /* how it differs from the paper's figure and why */
} entry;

static const entry entries[] = {
    {"fig02-time.png", "Fig. 2a, c", "time --preset table1-ps1 --transient 20 --periods 10",
     "Table 1 PS1: lambda = 3.6 (as printed; M = lambda m = 0.4968 kg), rho 0.9, nu 0.8, h 1, "
     "omega 1.7, mu 0.01, (theta, theta', X, X')(0) = (pi/3, 0, 0, 0)",
     "Time histories of theta and X over 30 forcing periods, the first 20 (transient) dashed. "
     "The title's average is the steady state over periods 101-200, as in every figure of "
     "this report. The paper puts these in one four-panel figure with the phase planes; here "
     "they are two files. This parameter set does not stick in the steady state, so there are "
     "no stick bands."},
    {"fig02-phase.png", "Fig. 2b, d", "phase --preset table1-ps1 --transient 100 --periods 10",
     "Table 1 PS1 (as above)",
     "theta-theta' with the transient in grey and the steady orbit in blue, Poincare points "
     "(tau = nT) in vermilion. The X-X' panel shows only the 10 recorded steady periods: with "
     "the 100 transient periods it is a solid block, because X drifts forward."},
    {"fig03-bifurcation-rho.png", "Fig. 3",
     "bifurcation --preset table2-ps1 --param rho --from 0.05 --to 1.5 --steps 146 --follow",
     "Table 2 PS1, rho swept 0.05..1.5 in 146 values, 100 + 100 periods: (a, c) a fresh start "
     "(pi/3, 0, 0, 0) at each value as the paper does, (b, d) following the attractor up and "
     "down",
     "Exact stick-slip events and an adaptive integrator instead of the paper's Euler-Cromer "
     "with Sign(). The extrema of the average progression fall at rho = 0.86 (maximum), 0.18 "
     "(minimum), 0.44 and 0.55 (local maximum and minimum) against the paper's 0.9, 0.25, 0.65 "
     "and 0.75; rho = 0.7 progresses (0.27 cm per period) where the paper reports no net "
     "progress. For rho > 1 the steady drift is zero to 1e-10 l per period: with symmetric "
     "friction the model is invariant under theta -> -theta, X -> -X, tau -> tau + T/2 "
     "(MODEL.md 3.1), and the single-well motion is its own mirror image. Lines join only "
     "values of the same period and sign of progression; open circles: no period found."},
    {"fig03-continuation-rho.png", "Fig. 3 (continuation)",
     "continuation --preset table2-ps1 --param rho --from 0.05 --to 1.5 --steps 146 --mirror",
     "Table 2 PS1, rho from 0.05 to 1.5: the orbit of the run at rho = 0.05 followed by "
     "pseudo-arclength continuation (capsule continue), its mirror image, and the branches "
     "born on the way, over the sweeps that follow the attractor up and down (dots)",
     "The paper's Fig. 3 is a brute-force sweep; this is the branch behind it, stable or not. "
     "The orbit is stable from 0.05 to rho = 1.0057320, where it ends in a symmetry-breaking "
     "pitchfork: above it the attractor is the symmetric orbit (its own mirror image, zero "
     "drift), below it that orbit exists but is unstable (dashed; |mu| = 13 at rho = 0.05). "
     "The extrema of the progression, located to 1e-8: minimum at rho = 0.18370863 "
     "(-1.31 cm per period), maximum at 0.43811049 (0.445 cm), minimum at 0.54753277 "
     "(-0.113 cm), maximum at 0.86184765 (1.069 cm), against the paper's 0.25, 0.65, 0.75 and "
     "0.9; the one at 0.438 is a corner, where a stuck interval appears at a reversal, not a "
     "smooth optimum. Between 0.73 and 0.78 the event sequence changes five times (stuck "
     "intervals appear, the band is grazed at 0.74478367, a reversal goes), which makes the "
     "steep rise to the maximum; these are non-smooth points where the branch goes on with the "
     "new sequence. The progression is zero at rho = 0.400, 0.494 and 0.619 (the paper: no net "
     "progress at 0.5 and 0.7) and from the pitchfork on. Nothing happens at rho = 0.25 (the "
     "paper's grazing): the branch is smooth there. The mirror image (purple) goes backward at "
     "the same speed: a fresh start can land on either."},
    {"fig04-phase-rho.png", "Fig. 4",
     "phase --preset table2-ps1 --param rho --values 0.9,2.5,5 --transient 100 --periods 10",
     "Table 2 PS1 at rho = 0.9, 2.5, 5.0",
     "One row per rho: phase plane with the transient and the Poincare point, and theta over "
     "the last 10 periods with the Poincare samples."},
    {"fig05-phase3d-rho.png", "Fig. 5",
     "phase3d --preset table2-ps1 --param rho --values 0.7,1 --transient 30 --periods 20",
     "Table 2 PS1 at rho = 0.7 and 1.0, 30 + 20 periods from the initial state",
     "Time-contained phase diagram: X' against X and tau as a lit tube rendered off-screen "
     "with OSMesa, the first 30 periods (transient) lighter. X is drawn less its steady "
     "drift (X - v tau, v from the title's average), so the box holds the motion instead of a "
     "band along its diagonal; --raw-x draws X itself. The paper does not give its run "
     "length or view; change the view with --azimuth and --elevation."},
    {"fig06-displacement-rho.png", "Fig. 6",
     "displacement --preset table2-ps1 --param rho --values 0.9,1.5,5 --transient 0 "
     "--periods 40",
     "Table 2 PS1 at rho = 0.9, 1.5, 5.0, 40 periods from the initial state",
     "X in units of l (1 l = 30 cm) against tau. The legend gives each steady average over "
     "periods 101-200, not the average over the 40 periods drawn (which includes the "
     "transient and read -0.03 and -0.05 cm per period for rho = 1.5 and 5): for rho > 1 the "
     "steady drift is zero (see Fig. 3), which the paper's Fig. 6 does not show."},
    {"fig07-displacement-rho-low.png", "Fig. 7",
     "displacement --preset table2-ps1 --param rho --values 0.5,0.7 --transient 0 --periods 40",
     "Table 2 PS1 at rho = 0.5, 0.7",
     "As Fig. 6, for the low stiffnesses. The paper reports oscillation without net progress "
     "for both; here rho = 0.7 crawls forward and rho = 0.5 slowly backward (legend)."},
    {"fig08-bifurcation-nu.png", "Fig. 8",
     "bifurcation --preset table2-ps2 --param nu --from 0.01 --to 5.1 --steps 510 --follow",
     "Table 2 PS2, nu swept 0.01..5.1 in 510 values, 100 + 100 periods: (a, c) fresh start "
     "at each value, (b, d) following the attractor up and down; nu on a log axis",
     "The maximum of progression is at nu = 1.39, with nu = 1.3 (the paper's optimum) 0.2% "
     "lower: the curve is flat there. From the fresh start, nu in [0.02, 0.25] lands on the "
     "mirror image of the forward attractor and goes backward at the same speed; the sweep "
     "that follows the attractor (b, d) stays forward throughout, as the paper's Fig. 8 does. "
     "For nu <= 0.05 no period is found within the 100 recorded periods (open circles): the "
     "lightly damped transient has not died out (with 1000 transient periods nu = 0.01, 0.03 "
     "and 0.05 are period 1 and nu = 0.02 period 5 without drift). The log axis gives the "
     "region nu < 0.27 half the width instead of 5%."},
    {"fig08-continuation-nu.png", "Fig. 8 (continuation)",
     "continuation --preset table2-ps2 --param nu --from 5.1 --to 0.01 --steps 103 --mirror",
     "Table 2 PS2, nu from 5.1 down to 0.01: the orbit of the run at nu = 5.1 followed by "
     "continuation, and its mirror image, over the sweeps that follow the attractor up and "
     "down in 103 values; nu on a log axis",
     "One branch, stable and period-1 over the whole range with no bifurcation and no change "
     "of its event sequence (slip+, slip-), as the paper says; its mirror image (purple) is "
     "stable too and goes backward at the same speed. Below nu = 0.27 the fresh start of "
     "Fig. 8 (a, c) lands on the mirror image: the two coexist at every nu, and which one a "
     "run reaches depends on its start, not on nu. The optimum of the progression is at "
     "nu = 1.3900712 (0.0379388 l = 1.138 cm per period), a smooth and flat maximum: at the "
     "paper's nu = 1.3 the progression is 0.17% lower, so a sweep on a grid reads anything "
     "from 1.3 to 1.4. Towards nu = 0.01 the leading multipliers are a complex pair of modulus "
     "0.97: the slow spiral onto the orbit is why the sweeps find no period there."},
    {"fig09-phase-nu.png", "Fig. 9",
     "phase --preset table2-ps2 --param nu --values 0.6,1.5,2,3.5 --transient 100 --periods 10",
     "Table 2 PS2 at nu = 0.6, 1.5, 2.0, 3.5", "As Fig. 4, one row per nu."},
    {"fig10-phase3d-nu.png", "Fig. 10",
     "phase3d --preset table2-ps2 --param nu --values 0.6,3 --transient 30 --periods 20",
     "Table 2 PS2 at nu = 0.6 and 3.0, 30 + 20 periods from the initial state",
     "As Fig. 5, for the damping. The titles' averages are steady (periods 101-200) and agree "
     "with Fig. 11's legend for the same nu."},
    {"fig11-displacement-nu.png", "Fig. 11",
     "displacement --preset table2-ps2 --param nu --values 0.6,3.5,5 --transient 0 --periods 40",
     "Table 2 PS2 at nu = 0.6, 3.5, 5.0", "As Fig. 6, for the damping."},
    {"fig12-well.png", "Fig. 12", "well --values 1.5,1,0.5",
     "rho = 1.5 (k > mgl), 1 (k = mgl), 0.5 (k < mgl)",
     "The paper gives no rho values; 1.5, 1, 0.5 are chosen. Exact U (thick) and its Taylor "
     "form Eq. 27 (thin); equilibria are the roots of sin theta = rho theta (dots) and the "
     "Eq. 32 approximation (open diamonds). Colours and dashes follow the paper's (red solid, "
     "blue dashed, green dotted), in the Okabe-Ito palette. capsule figure well --set rho=0.8 "
     "draws one rho with the range fitted to its wells."},
    {"fig13-portrait.png", "Fig. 13", "portrait --values 1.5,0.5,1",
     "rho = 1.5, 0.5, 1 (paper's order a: rho > 1, b: rho < 1, c: rho = 1)",
     "Level curves of the unforced, undamped stuck pendulum (exact, not the cubic "
     "approximation), with the separatrix for rho < 1. The paper's portraits are numerical "
     "trajectories whose parameters it does not give."},
    {"fig14-stickslip.png", "Fig. 14", "stickslip --preset table2-ps3",
     "Table 2 PS3: m 0.05 kg (lambda 10), rho 1.2, nu 0.6, mu 0.01; h = 0.5 and omega = 0.314 "
     "assumed (illegible in the paper), the first 10 cycles from the initial state",
     "omega = 0.314 follows from the paper's own 4.2 cm per cycle at 1.2 cm/s (a 3.5 s cycle); "
     "h = 0.5 gives a clear stick-slip motion (see presets/table2-ps3.ini). Only the first "
     "cycle moves the capsule (1.24 cm, panel a: a transient from rest); after it the capsule "
     "shuttles between 0.010 l and 0.049 l and the steady drift is zero (title of b): with "
     "rho = 1.2 and symmetric friction the symmetry of MODEL.md 3.1 allows no net progression "
     "in the steady state. The paper's 4.2 cm per cycle is not reproduced. Stick intervals "
     "are shaded; the Eq. 36 margin is shown under each panel."},
    {"response-omega.png", "(no paper figure)",
     "response --preset table1-ps1 --param omega --from 0.2 --to 3 --steps 60 --direction both "
     "--ic follow --transient 100 --periods 50",
     "Table 1 PS1, omega swept 0.2..3 up and down, following the attractor",
     "Harmonic balance of the cubic stuck-pendulum equation (MODEL.md 4) against the full "
     "model's simulated amplitude (theta_max - theta_min)/2. rho = 0.9 < 1, so theta = 0 is "
     "unstable and the motion above omega = 1.1 stays in one well: the balance is taken about "
     "the well there (theta = c + A cos, c^2 = 6(1 - rho) - 3A^2/2), and about theta = 0 for "
     "the larger motions across both wells, where the two branches join."},
    {"surface-rho-nu.png", "(no paper figure)",
     "surface --preset table2-ps1 --x rho:0.3:1.5:13 --y nu:0.2:3:13 --transient 100 --periods 100",
     "Table 2 PS1 with rho and nu both varied, a fresh start at each of 13 x 13 points",
     "The average progression per period (l) over the plane of Figs. 3 and 8 as a shaded "
     "surface (OSMesa), on a diverging blue-white-red map centred on zero (progression is "
     "signed); the grid runs on all cores (core/map.c). Neighbouring points may lie on "
     "different attractors (a fresh start at each), so steps in the surface can be jumps "
     "between a motion and its mirror image."},
    {"mechanism.png", "(no paper figure)",
     "mechanism --preset table1-ps1 --transient 100 --periods 1",
     "Table 1 PS1, the state after 101 periods",
     "The capsule body (green while slipping, amber while stuck), the pivot with its torsion "
     "spring, rod and ball, and the ground with a scale in units of l. --frames N writes N "
     "images over the last period for a video."},
};

/* The figure's arguments with the user's preset in place of the paper's and the --set list
 * appended: what the report runs and what its index shows. */
static void command_of(const char *args, const char *preset, const char *sets, char *buf,
                       size_t len)
{
    const char *p = preset ? strstr(args, "--preset ") : NULL;
    if (p) {
        const char *end = strchr(p + 9, ' ');
        snprintf(buf, len, "%.*s--preset %s%s%s", (int)(p - args), args, preset, end ? end : "",
                 sets);
    } else {
        snprintf(buf, len, "%s%s", args, sets);
    }
}

/* Split args into argv (modifies buf). */
static int split(char *buf, char **argv, int max)
{
    int n = 0;
    for (char *t = strtok(buf, " "); t && n < max - 1; t = strtok(NULL, " "))
        argv[n++] = t;
    argv[n] = NULL;
    return n;
}

typedef struct report_args {
    const char *dir, *preset;
    char sets[1024]; /* " --set NAME=VALUE" for each --set, passed on to every figure */
} report_args;

/* --preset: checked now, so that a bad preset is one error, not one per figure. */
static int on_preset(void *target, const char *opt, const char *const *v, char *err, size_t len)
{
    report_args *a = target;
    preset ps;
    char msg[600];
    preset_init(&ps);
    int e = preset_load(v[0], &ps, msg, sizeof msg);
    preset_free(&ps);
    if (e != 0) {
        snprintf(err, len, "%s %s: %s", opt, v[0], msg);
        return -1;
    }
    if (strchr(v[0], ' ')) {
        snprintf(err, len, "%s '%s': a name or path with a space cannot be passed on", opt, v[0]);
        return -1;
    }
    a->preset = v[0];
    return 0;
}

/* --set NAME=VALUE: checked now, collected to pass on. */
static int on_set(void *target, const char *opt, const char *const *v, char *err, size_t len)
{
    report_args *a = target;
    capsule_params q;
    params_default(&q);
    char msg[256], name[64];
    const char *eq = strchr(v[0], '=');
    size_t nl = eq ? (size_t)(eq - v[0]) : 0;
    if (!eq || nl == 0 || nl >= sizeof name || strchr(v[0], ' ')) {
        snprintf(err, len, "%s: '%s' is not of the form name=value", opt, v[0]);
        return -1;
    }
    memcpy(name, v[0], nl);
    name[nl] = '\0';
    if (params_set_text(&q, name, eq + 1, msg, sizeof msg) != 0) {
        snprintf(err, len, "%s: %s", opt, msg);
        return -1;
    }
    if (strlen(a->sets) + strlen(v[0]) + 8 >= sizeof a->sets) {
        snprintf(err, len, "%s: too many assignments", opt);
        return -1;
    }
    strcat(a->sets, " --set ");
    strcat(a->sets, v[0]);
    return 0;
}

static const opt_spec report_specs[] = {
    {.name = "output",
     .shortname = 'o',
     .type = OPT_STRING,
     .arg = "DIR",
     .offset = offsetof(report_args, dir),
     .help = "the directory (default: report)"},
    {.name = "preset",
     .type = OPT_CALL,
     .fn = on_preset,
     .nvalues = 1,
     .arg = "NAME|FILE",
     .help = "make every figure from this preset instead of the paper's\nparameter sets (the "
             "values a figure varies stay as listed)"},
    {.name = "set",
     .type = OPT_CALL,
     .fn = on_set,
     .nvalues = 1,
     .arg = "NAME=VALUE",
     .help = "applied on top, to every figure (repeatable)"},
    {0}};

static const opt_group report_groups[] = {{NULL, report_specs, 0, NULL}, {0}};

const cmd_entry cmd_report_entry = {
    .name = "report",
    .summary = "the paper's figures and an index, in one directory",
    .usage = "report [-o DIR] [--preset NAME|FILE] [--set NAME=VALUE ...]",
    .about = "Write the figures that reproduce the paper's Figs. 2-14 into DIR\n"
             "(default: report), with report.md listing each figure, its parameters, the command\n"
             "that makes it alone and how it differs from the paper's figure.",
    .groups = report_groups,
    .exec = cmd_report,
};

/*
 * report.md: with ok NULL, the index of a report being made, marked incomplete, written before
 * the first figure so that a report stopped midway never shows an old complete index beside
 * new figures; then with ok[k] for each figure, the finished index. 0 or -1 (error printed).
 */
static int write_index(const char *probe, const char *user_preset, const char *sets, const int *ok)
{
    size_t n = sizeof entries / sizeof entries[0];
    fileio_file af;
    if (fileio_open(&af, probe) != 0) {
        cli_error("report: cannot write %s: %s", probe, fileio_strerror(errno));
        return -1;
    }
    FILE *f = af.f;
    fputs("# capsule report: the figures of Liu, Yu & Cang (2018)\n\n"
          "Made by `capsule report`. Every figure below is made alone by the command under it "
          "(run from the source tree, or anywhere the presets are found); the parameter sets "
          "are the shipped presets (`capsule presets`), MODEL.md section 6. All runs use the "
          "exact event-driven stick-slip model with the program's default integrator and "
          "tolerance (named in each caption); the paper used Euler-Cromer (RK4 for Fig. 14) with a "
          "smoothed Sign(), so details can differ (MODEL.md 7). Each image carries a caption "
          "with the parameters that made it.\n\n"
          "Print: each figure is a journal column (8.5 cm) or a page (17.5 cm) wide at 300 dpi "
          "(the PNG says so in its pHYs chunk), with 8-9 pt type; `-o FILE.pdf` or `.svg` gives "
          "the same figure as vectors on a page of that size. The PDF keeps its text as text; "
          "the SVG has it as glyph outlines, because Cairo's SVG surface writes no <text> "
          "elements.\n\n"
          "Averages: every average progression in a legend or title is the steady state over "
          "periods 101-200 of a run from the initial state (the bifurcation diagrams' window, "
          "MODEL.md 5), whatever stretch of the run the figure draws, and says so.\n\n"
          "Mass ratio: lambda is the paper's printed 3.6 (5.0, 10), which its dimensionless "
          "equations use; with m = 0.138 kg kept, M = lambda m = 0.4968 kg (the paper's "
          "M = 0.5 kg would give M/m = 3.623). Against M/m = 3.623 this moves the Table 2 PS2 "
          "average progression at nu = 1.3 by +0.8% (1.127 -> 1.136 cm per period).\n\n"
          "Symmetry: with symmetric friction the model is invariant under theta -> -theta, "
          "X -> -X, tau -> tau + T/2 (MODEL.md 3.1): every asymmetric motion has a mirror image "
          "going the other way at the same speed, and a motion that is its own image has no net "
          "progression. That is why the steady drift is zero for rho > 1 (Figs. 3, 6, 14) and "
          "why a fresh start can land on the backward mirror image (Fig. 8).\n\n"
          "Table 2 PS3 (Fig. 14): h and omega are illegible in the paper. The preset assumes "
          "omega = 0.314, derived from the paper's own 4.2 cm per cycle at 1.2 cm/s "
          "(a 3.5 s cycle), and h = 0.5, which gives a clear stick-slip motion (stuck for a "
          "large share of each cycle); neither is fitted to the paper's progression, which "
          "the exact model does not reach.\n\n",
          f);
    if (!ok)
        fputs("**Incomplete: `capsule report` is making these figures, or was stopped before it "
              "finished. A figure below may be missing or left from an earlier run; run "
              "`capsule report` again to finish.**\n\n",
              f);
    for (size_t k = 0; k < n; k++) {
        const entry *e = &entries[k];
        fprintf(f, "## %s: %s\n\n", e->paper, e->file);
        if (!ok)
            fputs("_(not made yet)_\n\n", f);
        else if (ok[k])
            fprintf(f, "![%s](%s)\n\n", e->paper, e->file);
        else
            fputs("**This figure failed; run its command to see why.**\n\n", f);
        char cmd[2048];
        command_of(e->args, user_preset, sets, cmd, sizeof cmd);
        if (user_preset || sets[0])
            fprintf(f, "- Parameters: from %s%s%s, in place of the paper's: %s\n",
                    user_preset ? "preset " : "the paper's sets", user_preset ? user_preset : "",
                    sets, e->params);
        else
            fprintf(f, "- Parameters: %s\n", e->params);
        fprintf(f, "- Command: `capsule figure %s -o %s`\n", cmd, e->file);
        fprintf(f, "- Compared with the paper: %s\n\n", e->notes);
    }
    if (fileio_commit(&af) != 0) {
        cli_error("report: cannot write %s: %s", probe, fileio_strerror(errno));
        return -1;
    }
    return 0;
}

int cmd_report(int argc, char **argv)
{
    report_args a = {.dir = "report"};
    int rc = opt_parse(&cmd_report_entry, argc, argv, &a, NULL);
    if (rc != OPT_GO)
        return rc;
    const char *dir = a.dir, *user_preset = a.preset, *sets = a.sets;
    if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
        cli_error("report: cannot create %s: %s", dir, fileio_strerror(errno));
        return EXIT_USAGE;
    }
    char probe[4200];
    snprintf(probe, sizeof probe, "%s/report.md", dir);
    if (fileio_check_writable(probe) != 0) {
        cli_error("report: cannot write into %s: %s", dir, fileio_strerror(errno));
        return EXIT_USAGE;
    }
    int tty = isatty(2), failed = 0;
    size_t n = sizeof entries / sizeof entries[0];
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    int ok[sizeof entries / sizeof entries[0]];
    if (write_index(probe, user_preset, sets, NULL) != 0)
        return EXIT_FAIL;
    for (size_t k = 0; k < n; k++) {
        char buf[2100], cmd[2048], out[4200];
        char *av[64];
        command_of(entries[k].args, user_preset, sets, cmd, sizeof cmd);
        snprintf(buf, sizeof buf, "figure %s", cmd);
        int ac = split(buf, av, 60);
        snprintf(out, sizeof out, "%s/%s", dir, entries[k].file);
        av[ac++] = "-o";
        av[ac++] = out;
        av[ac] = NULL;
        if (tty) {
            clock_gettime(CLOCK_MONOTONIC, &t1);
            double el = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
            fprintf(stderr, "report %zu/%zu %s (%.0f s so far)\n", k + 1, n, entries[k].file, el);
        }
        ok[k] = cmd_figure(ac, av) == 0;
        if (!ok[k])
            failed++;
    }
    if (write_index(probe, user_preset, sets, ok) != 0)
        return EXIT_FAIL;
    if (tty) {
        clock_gettime(CLOCK_MONOTONIC, &t1);
        fprintf(stderr, "report: %zu figures in %s, %.0f s\n", n - (size_t)failed, dir,
                (double)(t1.tv_sec - t0.tv_sec));
    }
    if (failed) {
        cli_error("report: %d of %zu figures failed", failed, n);
        return EXIT_FAIL;
    }
    return EXIT_OK;
}
