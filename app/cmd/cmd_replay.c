/*
 * capsule replay: play a preset's timeline off-screen. The run starts from the preset's
 * initial state, advances to each change's tau exactly, applies it (timeline_play) and ends at
 * tau_end: the preset's [run] tau_end, else the last change plus transient + periods periods
 * of the final parameters. The summary measures the last `periods` whole periods (between
 * Poincare points tau = nT) after the last change, or as many as there are, with the step
 * observer (core/observe.h) and without extra stops: the explorer's definition (tui_record.c),
 * so a recording gives the average its screen showed, and the final state of the live run to
 * the last bit.
 */
#include "cli.h"
#include "commands.h"
#include "fig_panel.h"
#include "fileio.h"
#include "model.h"
#include "observe.h"
#include "plot.h"
#include "status.h"

#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

/* The whole periods [n0 T, n1 T] the summary is taken over, as the explorer's screen takes
 * them: X at both ends and the time stuck between, from the observer's Poincare points. */
typedef struct whole_periods {
    long n0, n1, next;
    double X0, X1, stuck;
    int have0, have1;
} whole_periods;

static int on_point(void *user, double tau, const double y[4], double stuck)
{
    (void)tau;
    whole_periods *w = user;
    long n = w->next++;
    if (n == w->n0) {
        w->X0 = y[2];
        w->have0 = 1;
    } else if (n > w->n0 && n <= w->n1) {
        w->stuck += stuck;
        if (n == w->n1) {
            w->X1 = y[2];
            w->have1 = 1;
        }
    }
    return 0;
}

/* --figure: theta and X against tau, or the portrait (theta, theta'); a line per change. */
static int draw(const char *kind, const char *path, const preset *ps, size_t applied,
                const trajectory *t, const capsule_params *p)
{
    if (t->n < 2) {
        cli_error("--figure: nothing to draw");
        return -1;
    }
    int time = strcmp(kind, "time") == 0;
    plot_figure *f = plot_new(1000, time ? 700 : 600, time ? 2 : 1, 1);
    fig_track k;
    if (fig_track_of_traj(&k, t, p)) {
        plot_free(f);
        return -1;
    }
    int st = -1;
    if (!f)
        goto done;
    plot_style line = plot_style_series(0), mark = plot_style_line(0x888888, 1.0);
    line.marker = PLOT_MARK_NONE; /* one curve: no second cue needed */
    plot_panel *p0 = plot_get_panel(f, 0);
    if (time) {
        plot_panel *p1 = plot_get_panel(f, 1);
        fig_time_style ts = {line, line, NULL, NULL, -INFINITY, 0};
        fig_panel_time(p0, &k, 0, &ts, FIG_LABEL_THETA);
        fig_panel_time(p1, &k, 2, &ts, FIG_LABEL_X);
        for (size_t i = 0; i < applied; i++)
            if (ps->timeline.entries[i].tau >= k.tau[0] &&
                ps->timeline.entries[i].tau <= k.tau[k.n - 1]) {
                plot_vline(p0, ps->timeline.entries[i].tau, &mark, NULL);
                plot_vline(p1, ps->timeline.entries[i].tau, &mark, NULL);
            }
    } else {
        fig_phase_style phs = {line, line, line, NULL, NULL, NULL, -INFINITY, 0};
        fig_panel_phase(p0, &k, 0, 1, &phs, NULL, 0);
        plot_labels(p0, FIG_LABEL_THETA, FIG_LABEL_DTHETA);
    }
    char cap[300], err[300];
    snprintf(cap, sizeof cap, "capsule replay %s: %zu timeline changes applied%s", ps->name,
             applied, time && applied ? " (grey lines)" : "");
    plot_caption(f, cap);
    if (plot_save(f, path, err, sizeof err) != 0)
        cli_error("--figure: %s", err);
    else
        st = 0;
done:
    plot_free(f);
    fig_track_free(&k);
    return st;
}

static const char *phase_name(int ph)
{
    return ph == PHASE_STICK ? "stuck" : ph == PHASE_FWD ? "slipping forward" : "slipping backward";
}

struct change {
    double tau;
    const char *set;
};

typedef struct replay_args {
    cli_run r;
    const char *csv, *save, *figure, *figout;
    int json, record_transient, force;
    double tau_end;
    struct change *changes;
    int nchanges;
} replay_args;

static int on_change(void *target, const char *opt, const char *const *v, char *err, size_t len)
{
    replay_args *a = target;
    char *end = NULL;
    double tau = strtod(v[0], &end);
    if (end == v[0] || *end != '\0' || !isfinite(tau)) {
        snprintf(err, len, "%s: '%s' is not a number", opt, v[0]);
        return -1;
    }
    if (!(tau >= 0)) {
        snprintf(err, len, "%s: tau %s is out of range (must be >= 0)", opt, v[0]);
        return -1;
    }
    struct change *nc = realloc(a->changes, (size_t)(a->nchanges + 1) * sizeof *nc);
    if (!nc) {
        snprintf(err, len, "%s: out of memory", opt);
        return -1;
    }
    a->changes = nc;
    a->changes[a->nchanges].tau = tau;
    a->changes[a->nchanges++].set = v[1];
    return 0;
}

static int on_figure(void *target, const char *opt, const char *const *v, char *err, size_t len)
{
    replay_args *a = target;
    if (strcmp(v[0], "time") != 0 && strcmp(v[0], "phase") != 0) {
        snprintf(err, len, "%s: '%s' is not time or phase", opt, v[0]);
        return -1;
    }
    a->figure = v[0];
    return 0;
}

/* The preset to replay: the positional argument, as --preset. */
static int on_name(void *target, const char *arg, char *err, size_t len)
{
    replay_args *a = target;
    const char *v[1] = {arg};
    if (a->r.have_preset) {
        snprintf(err, len, "replay: one preset only ('%s' and '%s')", a->r.ps.name, arg);
        return -1;
    }
    return cli_run_specs[0].fn(&a->r, "--preset", v, err, len);
}

static const opt_spec replay_specs[] = {
    {.name = "tau-end",
     .type = OPT_DOUBLE,
     .arg = "X",
     .offset = offsetof(replay_args, tau_end),
     .lo = 0,
     .lo_open = 1,
     .hi = HUGE_VAL,
     .help = "end of the replay in tau (default: the preset's tau_end, else\nthe last change + "
             "transient + periods periods)"},
    {.name = "csv",
     .type = OPT_STRING,
     .arg = "FILE",
     .offset = offsetof(replay_args, csv),
     .help = "write the trajectory (tau, states, phase, forces)"},
    {.name = "record-transient",
     .type = OPT_FLAG,
     .offset = offsetof(replay_args, record_transient),
     .help = "the CSV starts at tau = 0 instead of the recorded window"},
    {.name = "json",
     .type = OPT_FLAG,
     .offset = offsetof(replay_args, json),
     .help = "print the summary as JSON"},
    {.name = "figure",
     .type = OPT_CALL,
     .fn = on_figure,
     .nvalues = 1,
     .arg = "time|phase",
     .help = "draw the whole replay (with -o FILE): theta and X against\ntau, or the phase "
             "portrait (theta, theta'), a line at each change"},
    {.name = "output",
     .shortname = 'o',
     .type = OPT_STRING,
     .arg = "FILE",
     .offset = offsetof(replay_args, figout),
     .help = "the file --figure writes (.png, .svg, .pdf)"},
    {.name = "change",
     .type = OPT_CALL,
     .fn = on_change,
     .nvalues = 2,
     .arg = "TAU NAME=VALUE",
     .help = "add a change to the timeline (repeatable)"},
    {.name = "save-preset",
     .type = OPT_STRING,
     .arg = "FILE",
     .offset = offsetof(replay_args, save),
     .help = "save the preset with its timeline and end (a bare NAME goes\nto the user's "
             "presets); replaying it gives this run again"},
    {.name = "force",
     .type = OPT_FLAG,
     .offset = offsetof(replay_args, force),
     .help = "let --save-preset replace an existing file"},
    {0}};

static const opt_group replay_groups[] = {
    {NULL, replay_specs, 0, NULL},
    {"Run options", cli_run_specs, offsetof(replay_args, r), cli_run_help_extra},
    {0}};

const cmd_entry cmd_replay_entry = {
    .name = "replay",
    .summary = "play a preset's recorded timeline of changes off-screen",
    .usage = "replay PRESET [run options] [--tau-end X] [--json] [--csv FILE]",
    .about = "Play the preset's timeline (its [timeline] changes, as the explorer records them)\n"
             "off-screen: each change is applied at its tau exactly; then print the final state\n"
             "and the steady-state summary over the last periods after the last change.",
    .groups = replay_groups,
    .positional = on_name,
    .exec = cmd_replay,
};

int cmd_replay(int argc, char **argv)
{
    replay_args a = {.tau_end = NAN};
    cli_run_init(&a.r);
    sim *s = NULL;
    trajectory t;
    traj_init(&t);
    cli_csv_stream cs;
    int cs_open = 0;
    int rc = opt_parse(&cmd_replay_entry, argc, argv, &a, &a.r.given);
    if (rc != OPT_GO)
        goto out;
    rc = EXIT_USAGE;
    cli_run *rp = &a.r;
    const char *csv = a.csv, *save = a.save, *figure = a.figure, *figout = a.figout;
    int json = a.json, record_transient = a.record_transient, force = a.force;
    struct change *changes = a.changes;
    int nchanges = a.nchanges;
    double tau_end_opt = a.tau_end;
    if (!rp->have_preset) {
        cli_error("replay: which preset? (capsule replay PRESET; capsule presets lists them)");
        goto out;
    }
    if (cli_run_finish(rp))
        goto out;
    if (figure && !figout) {
        cli_error("--figure needs -o FILE");
        goto out;
    }
    if (figout && (plot_format_of(figout) < 0 || fileio_check_writable(figout) != 0)) {
        cli_error("-o %s: not a writable .png, .svg or .pdf file name", figout);
        goto out;
    }
    if (csv && fileio_check_writable(csv) != 0) {
        cli_error("--csv %s: cannot write there: %s", csv, fileio_strerror(errno));
        goto out;
    }
    for (int k = 0; k < nchanges; k++) {
        char nm[64], err[300];
        const char *eq = strchr(changes[k].set, '=');
        int idx = -1;
        if (eq && eq > changes[k].set && (size_t)(eq - changes[k].set) < sizeof nm) {
            snprintf(nm, sizeof nm, "%.*s", (int)(eq - changes[k].set), changes[k].set);
            idx = params_find(nm);
        }
        if (idx < 0 || params_info((size_t)idx)->kind == PK_INITIAL) {
            cli_error("--change: '%s' is not NAME=VALUE with NAME a model parameter",
                      changes[k].set);
            goto out;
        }
        double v;
        if (params_parse(idx, eq + 1, &v, err, sizeof err) != 0) {
            cli_error("--change: %s", err);
            goto out;
        }
        if (timeline_add(&rp->ps.timeline, changes[k].tau, idx, v) != 0)
            goto out;
    }
    const preset *ps = &rp->ps;
    /* the end and the recorded window */
    const timeline *tl = &ps->timeline;
    double tau_last = tl->n ? tl->entries[tl->n - 1].tau : 0.0;
    capsule_params fin;
    timeline_final_params(tl, &rp->p, HUGE_VAL, &fin);
    double T = params_period(&fin);
    double tau_end = !isnan(tau_end_opt) ? tau_end_opt
                     : ps->tau_end > 0   ? ps->tau_end
                                         : tau_last + (rp->rc.transient + rp->rc.periods) * T;
    if (tau_last > tau_end) { /* the window starts after the last change actually applied */
        tau_last = timeline_last_tau(tl, tau_end);
        timeline_final_params(tl, &rp->p, tau_end, &fin);
        T = params_period(&fin);
    }
    /* the replay's whole length at its costlier parameters (before or after the changes) */
    if (cli_work_check(rp, &rp->p, 1, tau_end, 0) || cli_work_check(rp, &fin, 1, tau_end, 0))
        goto out;
    if (csv) {
        double per = rp->rc.samples > 0 ? rp->rc.samples : 100;
        double span = record_transient ? tau_end / T : (double)rp->rc.periods;
        if (cli_csv_size_check(rp, "--csv", csv, per * span + 1))
            goto out;
    }
    /* without a figure the CSV is streamed as the replay makes it, nothing held */
    int streaming = csv && !figure;
    if (streaming && cli_csv_stream_open(&cs, csv, &fin, &t)) {
        rc = EXIT_FAIL;
        goto out;
    }
    cs_open = streaming;
    cli_progress pg;
    /* The window: the last point n1 T at or before tau_end, back at most `periods` periods
     * but not before the first point after the last change (tau = 0 counts when there is
     * none), as tui_record.c counts them. */
    whole_periods wp = {0};
    wp.n1 = (long)floor(tau_end / T);
    while ((double)(wp.n1 + 1) * T <= tau_end)
        wp.n1++;
    while (wp.n1 > 0 && (double)wp.n1 * T > tau_end)
        wp.n1--;
    long nfirst = 0;
    if (tau_last > 0) {
        nfirst = (long)floor(tau_last / T) + 1;
        if ((double)nfirst * T <= tau_last)
            nfirst++;
    }
    long nwin = wp.n1 - nfirst < rp->rc.periods ? wp.n1 - nfirst : rp->rc.periods;
    if (nwin < 0)
        nwin = 0;
    wp.n0 = wp.n1 - nwin;
    wp.next = wp.n0;
    observe w;
    observe_init(&w);
    observe_window(&w, (double)wp.n0 * T);
    observe_points(&w, T, wp.n0);
    w.on_point = on_point;
    w.user = &wp;
    if (csv || figure) /* a figure: the whole replay */
        observe_samples(&w, &t, record_transient || figure ? 0.0 : w.tau_w,
                        T / (rp->rc.samples > 0 ? rp->rc.samples : 100), 0);
    s = sim_new(&rp->p, &rp->rc.opt);
    if (!s) {
        cli_error("replay: cannot start the simulation (bad options)");
        rc = EXIT_FAIL;
        goto out;
    }
    if (save) {
        preset out;
        char err[600], path[4200];
        if (preset_capture(&out, ps, &rp->p, &rp->rc, save) != 0)
            goto out;
        out.tau_end = tau_end;
        if (nchanges > 0)
            snprintf(out.description, sizeof out.description,
                     "Recorded with capsule replay from %.100s: %zu timeline changes, to tau = %g.",
                     ps->name, tl->n, tau_end);
        int e = preset_save(&out, save, force, err, sizeof err);
        preset_free(&out);
        if (e != 0) {
            cli_error("--save-preset: %s", err);
            rc = EXIT_FAIL;
            goto out;
        }
        preset_save_path(save, path, sizeof path);
        fprintf(stderr, "capsule: saved preset %s\n", path);
    }
    sim_observer obs = observe_sim(&w);
    size_t next = 0;
    int st = sim_status(s);
    cli_progress_begin(&pg, "replay", tau_end);
    w.on_progress = cli_progress_tau;
    w.progress_user = &pg;
    if (st == CAP_OK)
        st = timeline_play(tl, &next, s, tau_end, &obs);
    if (w.err)
        st = w.err;
    cli_progress_end(&pg);
    double y[4];
    sim_state(s, y);
    const capsule_params *p = sim_params(s);
    double avg = wp.have0 && wp.have1 && nwin > 0 ? (wp.X1 - wp.X0) / (double)nwin : NAN;
    double stick = wp.have1 && nwin > 0 ? wp.stuck / ((double)nwin * T) : NAN;
    rc = EXIT_OK;
    /* a recording carries the state it reached at tau_end: say whether the replay reached it */
    const char *check = "none";
    double check_diff = 0;
    if (ps->has_final_state && st == CAP_OK && sim_tau(s) == ps->tau_end) {
        check = memcmp(y, ps->final_state, sizeof y) == 0 ? "match" : "differs";
        for (int k = 0; k < 4; k++)
            check_diff = fmax(check_diff, fabs(y[k] - ps->final_state[k]));
    }
    if (json) {
        json_writer jw;
        json_begin(&jw, stdout);
        json_object(&jw, NULL, JSON_LINES);
        json_str(&jw, "preset", ps->name);
        json_str(&jw, "status", st ? cap_status_str(st) : "ok");
        json_num(&jw, "status_tau", st ? sim_status_tau(s) : NAN);
        json_int(&jw, "changes", (long long)tl->n);
        json_int(&jw, "changes_applied", (long long)next);
        json_num(&jw, "tau_end", sim_tau(s));
        json_num(&jw, "window_start", w.tau_w);
        json_num(&jw, "window_end", (double)wp.n1 * T);
        json_int(&jw, "window_periods", nwin);
        json_nums(&jw, "final_state", y, 4);
        json_int(&jw, "final_phase", sim_phase(s));
        json_str(&jw, "recorded_state", check);
        json_num(&jw, "avg_progression", avg);
        json_num(&jw, "avg_progression_cm", analysis_cm_per_period(p, avg));
        json_num(&jw, "mean_velocity_cm_s", analysis_velocity_cm_s(p, avg));
        json_num(&jw, "theta_min", w.theta_min);
        json_num(&jw, "theta_max", w.theta_max);
        json_num(&jw, "stick_fraction", stick);
        cli_json_method(&jw, &rp->rc);
        json_int(&jw, "steps", sim_steps(s));
        json_int(&jw, "rhs_evals", sim_evals(s));
        json_int(&jw, "events", sim_events(s));
        json_params(&jw, "params", p);
        json_end(&jw);
        json_finish(&jw);
    } else {
        printf("preset       %s (%s)\n", ps->name, ps->path);
        printf("timeline     %zu changes, %zu applied", tl->n, next);
        if (tl->n)
            printf(", the last at tau = %.10g", tau_last);
        printf("\n");
        for (size_t k = 0; k < tl->n; k++) {
            char v[64];
            capsule_params q = *p;
            if (params_info((size_t)tl->entries[k].param)->kind == PK_CHOICE) {
                params_set(&q, tl->entries[k].param, tl->entries[k].value);
                params_format(&q, tl->entries[k].param, v, sizeof v);
            } else {
                snprintf(v, sizeof v, "%.10g", tl->entries[k].value);
            }
            printf("  tau %-14.10g %s = %s%s\n", tl->entries[k].tau,
                   params_info((size_t)tl->entries[k].param)->name, v,
                   k < next ? "" : "  (not reached)");
        }
        printf("final params rho %.6g  nu %.6g  h %.6g  omega %.6g  lambda %.6g  mu %.6g\n", p->rho,
               p->nu_p, p->h, p->omega, p->lambda, p->mu_p);
        printf("method       %s", rp->rc.opt.method->name);
        if (rp->rc.opt.method->adaptive)
            printf(", tol %g\n", rp->rc.opt.tol);
        else
            printf(", dt %g\n", rp->rc.opt.dt > 0 ? rp->rc.opt.dt : params_period(&rp->p) / 1000.0);
        if (st)
            printf("status       stopped at tau = %.10g: %s\n", sim_status_tau(s),
                   cap_status_str(st));
        printf("window       tau %.10g to %.10g (%ld whole periods of T = %.6g)\n", w.tau_w,
               (double)wp.n1 * T, nwin, T);
        if (wp.have1 && nwin > 0) {
            printf("average      %.10g l/period = %.6g cm/period, mean velocity %.6g cm/s\n", avg,
                   analysis_cm_per_period(p, avg), analysis_velocity_cm_s(p, avg));
            printf("theta range  [%.8g, %.8g] rad\n", w.theta_min, w.theta_max);
            printf("stuck        %.4f of the time\n", stick);
        }
        printf("final        tau = %.17g, %s\n", sim_tau(s), phase_name(sim_phase(s)));
        printf("final state  (theta, theta', X, X') = (%.17g, %.17g, %.17g, %.17g)\n", y[0], y[1],
               y[2], y[3]);
        if (strcmp(check, "match") == 0)
            printf("recording    reached the recorded final state bit for bit\n");
        else if (strcmp(check, "differs") == 0)
            printf("recording    differs from the recorded final state by up to %.3g (another "
                   "method or tolerance?)\n",
                   check_diff);
        printf("work         %ld steps (%ld rejected), %ld rhs evaluations, %ld events\n",
               sim_steps(s), sim_rejected(s), sim_evals(s), sim_events(s));
    }
    cs_open = 0;
    if (streaming ? cli_csv_stream_close(&cs) || cs.failed
                  : csv && cli_write_trajectory_csv(csv, p, &t))
        rc = EXIT_FAIL;
    if (figure && draw(figure, figout, ps, next, &t, p))
        rc = EXIT_FAIL;
    if (st == CAP_CANCELLED && cli_interrupted()) {
        cli_error("replay interrupted at tau = %.10g: the output holds what was done", sim_tau(s));
        rc = 128 + cli_interrupted();
    } else if (st && !(streaming && cs.failed)) {
        cli_error("replay stopped at tau = %.10g: %s", sim_status_tau(s), cap_status_str(st));
        rc = EXIT_FAIL;
    }
out:
    if (cs_open)
        fileio_abort(&cs.af);
    free(a.changes);
    sim_free(s);
    traj_free(&t);
    cli_run_free(&a.r);
    return rc;
}
