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
    double tau_end; /* --tau-end (NaN: none), then the end of the replay */
    struct change *changes;
    int nchanges;
    /* from the timeline, before the replay: its last change that is applied, and the
     * parameters after it with their period */
    double tau_last, T;
    capsule_params fin;
} replay_args;

/* What the replay did and measured, for the output. */
typedef struct replay_out {
    whole_periods wp;
    long nwin; /* whole periods in the window */
    observe w;
    sim *s;
    size_t next; /* changes applied */
    int st;
    double y[4], avg, stick;
    const char *check; /* the recorded final state: "none", "match" or "differs" */
    double check_diff;
} replay_out;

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

/* The preset is the positional argument; --figure needs its file. */
static int replay_check(void *args)
{
    const replay_args *a = args;
    if (!a->r.have_preset) {
        cli_error("replay: which preset? (capsule replay PRESET; capsule presets lists them)");
        return -1;
    }
    if (a->figure && !a->figout) {
        cli_error("--figure needs -o FILE");
        return -1;
    }
    return 0;
}

/* Every --change into the preset's timeline. */
static int add_changes(replay_args *a)
{
    for (int k = 0; k < a->nchanges; k++) {
        const struct change *ch = &a->changes[k];
        char nm[64], err[300];
        const char *eq = strchr(ch->set, '=');
        int idx = -1;
        if (eq && eq > ch->set && (size_t)(eq - ch->set) < sizeof nm) {
            snprintf(nm, sizeof nm, "%.*s", (int)(eq - ch->set), ch->set);
            idx = params_find(nm);
        }
        if (idx < 0 || params_info((size_t)idx)->kind == PK_INITIAL) {
            cli_error("--change: '%s' is not NAME=VALUE with NAME a model parameter", ch->set);
            return -1;
        }
        double v;
        if (params_parse(idx, eq + 1, &v, err, sizeof err) != 0) {
            cli_error("--change: %s", err);
            return -1;
        }
        if (timeline_add(&a->r.ps.timeline, ch->tau, idx, v) != 0) {
            cli_error("--change: out of memory");
            return -1;
        }
    }
    return 0;
}

/* The timeline with the changes, the end, and the work and CSV size of the whole replay. */
static int replay_prepare(void *args)
{
    replay_args *a = args;
    cli_run *rp = &a->r;
    if (add_changes(a))
        return -1;
    const preset *ps = &rp->ps;
    const timeline *tl = &ps->timeline;
    a->tau_last = tl->n ? tl->entries[tl->n - 1].tau : 0.0;
    timeline_final_params(tl, &rp->p, HUGE_VAL, &a->fin);
    a->T = params_period(&a->fin);
    if (isnan(a->tau_end))
        a->tau_end = ps->tau_end > 0 ? ps->tau_end
                                     : a->tau_last + (rp->rc.transient + rp->rc.periods) * a->T;
    if (a->tau_last > a->tau_end) { /* the window starts after the last change actually applied */
        a->tau_last = timeline_last_tau(tl, a->tau_end);
        timeline_final_params(tl, &rp->p, a->tau_end, &a->fin);
        a->T = params_period(&a->fin);
    }
    /* the replay's whole length at its costlier parameters (before or after the changes) */
    if (cli_work_check(rp, &rp->p, 1, a->tau_end, 0) ||
        cli_work_check(rp, &a->fin, 1, a->tau_end, 0))
        return -1;
    if (a->csv) {
        double per = rp->rc.samples > 0 ? rp->rc.samples : 100;
        double span = a->record_transient ? a->tau_end / a->T : (double)rp->rc.periods;
        if (cli_csv_size_check(rp, "--csv", a->csv, per * span + 1))
            return -1;
    }
    return 0;
}

/* The window: the last point n1 T at or before tau_end, back at most `periods` periods but not
 * before the first point after the last change (tau = 0 counts when there is none), as
 * tui_record.c counts them. Returns the number of whole periods in it. */
static long window(const replay_args *a, whole_periods *wp)
{
    double T = a->T;
    memset(wp, 0, sizeof *wp);
    wp->n1 = (long)floor(a->tau_end / T);
    while ((double)(wp->n1 + 1) * T <= a->tau_end)
        wp->n1++;
    while (wp->n1 > 0 && (double)wp->n1 * T > a->tau_end)
        wp->n1--;
    long nfirst = 0;
    if (a->tau_last > 0) {
        nfirst = (long)floor(a->tau_last / T) + 1;
        if ((double)nfirst * T <= a->tau_last)
            nfirst++;
    }
    long nwin = wp->n1 - nfirst < a->r.rc.periods ? wp->n1 - nfirst : a->r.rc.periods;
    if (nwin < 0)
        nwin = 0;
    wp->n0 = wp->n1 - nwin;
    wp->next = wp->n0;
    return nwin;
}

/* --save-preset: the preset with its timeline and the end, before the replay. */
static int save_recording(const replay_args *a)
{
    const preset *ps = &a->r.ps;
    preset out;
    char err[600], path[4200];
    if (preset_capture(&out, ps, &a->r.p, &a->r.rc, a->save) != 0) {
        cli_error("--save-preset %s: out of memory", a->save);
        return -1;
    }
    out.tau_end = a->tau_end;
    if (a->nchanges > 0)
        snprintf(out.description, sizeof out.description,
                 "Recorded with capsule replay from %.100s: %zu timeline changes, to tau = %g.",
                 ps->name, ps->timeline.n, a->tau_end);
    int e = preset_save(&out, a->save, a->force, err, sizeof err);
    preset_free(&out);
    if (e != 0) {
        cli_error("--save-preset: %s", err);
        return -1;
    }
    preset_save_path(a->save, path, sizeof path);
    fprintf(stderr, "capsule: saved preset %s\n", path);
    return 0;
}

static void print_json(const replay_args *a, const replay_out *o)
{
    const capsule_params *p = sim_params(o->s);
    json_writer jw;
    json_begin(&jw, stdout);
    json_object(&jw, NULL, JSON_LINES);
    json_str(&jw, "preset", a->r.ps.name);
    cli_json_status(&jw, o->st);
    json_num(&jw, "status_tau", o->st ? sim_status_tau(o->s) : NAN);
    json_int(&jw, "changes", (long long)a->r.ps.timeline.n);
    json_int(&jw, "changes_applied", (long long)o->next);
    json_num(&jw, "tau_end", sim_tau(o->s));
    json_num(&jw, "window_start", o->w.tau_w);
    json_num(&jw, "window_end", (double)o->wp.n1 * a->T);
    json_int(&jw, "window_periods", o->nwin);
    json_nums(&jw, "final_state", o->y, 4);
    json_int(&jw, "final_phase", sim_phase(o->s));
    json_str(&jw, "recorded_state", o->check);
    json_num(&jw, "avg_progression", o->avg);
    json_num(&jw, "avg_progression_cm", analysis_cm_per_period(p, o->avg));
    json_num(&jw, "mean_velocity_cm_s", analysis_velocity_cm_s(p, o->avg));
    json_num(&jw, "theta_min", o->w.theta_min);
    json_num(&jw, "theta_max", o->w.theta_max);
    json_num(&jw, "stick_fraction", o->stick);
    cli_json_method(&jw, &a->r.rc);
    json_int(&jw, "steps", sim_count(o->s).steps);
    json_int(&jw, "rhs_evals", sim_count(o->s).evals);
    json_int(&jw, "events", sim_count(o->s).events);
    json_params(&jw, "params", p);
    json_end(&jw);
    json_finish(&jw);
}

static void print_text(const replay_args *a, const replay_out *o)
{
    const preset *ps = &a->r.ps;
    const timeline *tl = &ps->timeline;
    const capsule_params *p = sim_params(o->s);
    const run_config *rc = &a->r.rc;
    printf("preset       %s (%s)\n", ps->name, ps->path);
    printf("timeline     %zu changes, %zu applied", tl->n, o->next);
    if (tl->n)
        printf(", the last at tau = %.10g", a->tau_last);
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
               k < o->next ? "" : "  (not reached)");
    }
    printf("final params rho %.6g  nu %.6g  h %.6g  omega %.6g  lambda %.6g  mu %.6g\n", p->rho,
           p->nu_p, p->h, p->omega, p->lambda, p->mu_p);
    printf("method       %s", rc->opt.method->name);
    if (rc->opt.method->adaptive)
        printf(", tol %g\n", rc->opt.tol);
    else
        printf(", dt %g\n", rc->opt.dt > 0 ? rc->opt.dt : params_period(&a->r.p) / 1000.0);
    if (o->st)
        printf("status       stopped at tau = %.10g: %s\n", sim_status_tau(o->s),
               cap_status_str(o->st));
    printf("window       tau %.10g to %.10g (%ld whole periods of T = %.6g)\n", o->w.tau_w,
           (double)o->wp.n1 * a->T, o->nwin, a->T);
    if (o->wp.have1 && o->nwin > 0) {
        printf("average      %.10g l/period = %.6g cm/period, mean velocity %.6g cm/s\n", o->avg,
               analysis_cm_per_period(p, o->avg), analysis_velocity_cm_s(p, o->avg));
        printf("theta range  [%.8g, %.8g] rad\n", o->w.theta_min, o->w.theta_max);
        printf("stuck        %.4f of the time\n", o->stick);
    }
    printf("final        tau = %.17g, %s\n", sim_tau(o->s), phase_name(sim_phase(o->s)));
    printf("final state  (theta, theta', X, X') = (%.17g, %.17g, %.17g, %.17g)\n", o->y[0], o->y[1],
           o->y[2], o->y[3]);
    if (strcmp(o->check, "match") == 0)
        printf("recording    reached the recorded final state bit for bit\n");
    else if (strcmp(o->check, "differs") == 0)
        printf("recording    differs from the recorded final state by up to %.3g (another "
               "method or tolerance?)\n",
               o->check_diff);
    sim_counts c = sim_count(o->s);
    printf("work         %ld steps (%ld rejected), %ld rhs evaluations, %ld events\n", c.steps,
           c.rejected, c.evals, c.events);
}

/* Play the timeline to the end with the observer o->w: o's results, or an exit code. */
static int play(const replay_args *a, replay_out *o, trajectory *t)
{
    const cli_run *rp = &a->r;
    const preset *ps = &rp->ps;
    double T = a->T;
    o->nwin = window(a, &o->wp);
    observe *w = &o->w;
    observe_init(w);
    observe_window(w, (double)o->wp.n0 * T);
    observe_points(w, T, o->wp.n0);
    w->on_point = on_point;
    w->user = &o->wp;
    if (a->csv || a->figure) /* a figure: the whole replay */
        observe_samples(w, t, a->record_transient || a->figure ? 0.0 : w->tau_w,
                        T / (rp->rc.samples > 0 ? rp->rc.samples : 100), 0);
    o->s = sim_new(&rp->p, &rp->rc.opt);
    if (!o->s) {
        cli_error("replay: cannot start the simulation (bad options)");
        return EXIT_FAIL;
    }
    if (a->save && save_recording(a))
        return EXIT_FAIL;
    sim_observer obs = observe_sim(w);
    cli_progress pg;
    o->next = 0;
    o->st = sim_status(o->s);
    cli_progress_begin(&pg, "replay", a->tau_end);
    w->on_progress = cli_progress_tau;
    w->progress_user = &pg;
    if (o->st == CAP_OK)
        o->st = timeline_play(&ps->timeline, &o->next, o->s, a->tau_end, &obs);
    if (w->err)
        o->st = w->err;
    cli_progress_end(&pg);
    sim_state(o->s, o->y);
    const whole_periods *wp = &o->wp;
    o->avg = wp->have0 && wp->have1 && o->nwin > 0 ? (wp->X1 - wp->X0) / (double)o->nwin : NAN;
    o->stick = wp->have1 && o->nwin > 0 ? wp->stuck / ((double)o->nwin * T) : NAN;
    /* a recording carries the state it reached at tau_end: say whether the replay reached it */
    o->check = "none";
    o->check_diff = 0;
    if (ps->has_final_state && o->st == CAP_OK && sim_tau(o->s) == ps->tau_end) {
        o->check = memcmp(o->y, ps->final_state, sizeof o->y) == 0 ? "match" : "differs";
        for (int k = 0; k < 4; k++)
            o->check_diff = fmax(o->check_diff, fabs(o->y[k] - ps->final_state[k]));
    }
    return EXIT_OK;
}

static int replay_body(void *args)
{
    replay_args *a = args;
    trajectory t;
    traj_init(&t);
    replay_out o;
    memset(&o, 0, sizeof o);
    /* without a figure the CSV is streamed as the replay makes it, nothing held */
    int streaming = a->csv && !a->figure;
    cli_csv_stream cs;
    if (streaming && cli_csv_stream_open(&cs, a->csv, &a->fin, &t))
        return EXIT_FAIL;
    int rc = play(a, &o, &t);
    if (rc != EXIT_OK) {
        if (streaming)
            fileio_abort(&cs.af);
        sim_free(o.s);
        traj_free(&t);
        return rc;
    }
    if (a->json)
        print_json(a, &o);
    else
        print_text(a, &o);
    const capsule_params *p = sim_params(o.s);
    if (streaming ? cli_csv_stream_close(&cs) || cs.failed
                  : a->csv && cli_write_trajectory_csv(a->csv, p, &t))
        rc = EXIT_FAIL;
    if (a->figure && draw(a->figure, a->figout, &a->r.ps, o.next, &t, p))
        rc = EXIT_FAIL;
    if (o.st == CAP_CANCELLED && cli_interrupted()) {
        cli_error("replay interrupted at tau = %.10g: the output holds what was done",
                  sim_tau(o.s));
        rc = 128 + cli_interrupted();
    } else if (o.st && !(streaming && cs.failed)) {
        cli_error("replay stopped at tau = %.10g: %s", sim_status_tau(o.s), cap_status_str(o.st));
        rc = EXIT_FAIL;
    }
    sim_free(o.s);
    traj_free(&t);
    return rc;
}

static void replay_cleanup(void *args)
{
    free(((replay_args *)args)->changes);
}

static const cli_output replay_outputs[] = {
    {"-o", offsetof(replay_args, figout), CLI_IMAGE, 0},
    {"--csv", offsetof(replay_args, csv), 0, 0},
    {"--save-preset", offsetof(replay_args, save), CLI_PRESET, 0},
    {0}};

static const cli_command replay_command = {
    .entry = &cmd_replay_entry,
    .run = offsetof(replay_args, r),
    .task = CLI_TASK_TRAJ,
    .check = replay_check,
    .prepare = replay_prepare,
    .body = replay_body,
    .cleanup = replay_cleanup,
    .flags = CLI_JSON,
    .outputs = replay_outputs,
    .force = offsetof(replay_args, force),
    .json = offsetof(replay_args, json),
};

int cmd_replay(int argc, char **argv)
{
    replay_args a = {.tau_end = NAN};
    return cli_main(&replay_command, argc, argv, &a);
}
