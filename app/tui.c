/*
 * capsule tui: the live explorer. One loop runs at a fixed frame rate: it reads the keys and
 * the mouse (handled by the screen model, tui_model.c), integrates the capsule for a slice of
 * wall time (sim_advance_to in short chunks, so a slow step never stalls the display), and
 * redraws the whole screen (tui_draw.c); ncurses sends only what changed. The run's record
 * (samples, Poincare points, averages) is tui_record.c, the live sweep (`b`) tui_sweep.c.
 * Signals only set a flag; every exit path calls endwin.
 */
#define _XOPEN_SOURCE_EXTENDED 1
#include "cli.h"
#include "commands.h"
#include "status.h"
#include "tui_app.h"

#include <errno.h>
#include <fcntl.h>
#include <langinfo.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static volatile sig_atomic_t g_signal;
static int g_curses;

static void on_signal(int sig)
{
    g_signal = sig;
}

static int g_saved_stderr = -1;

/* While the screen is ours, stderr (a library's warning) goes to /dev/null, not over it. */
static void quiet_stderr(void)
{
    fflush(stderr);
    int null = open("/dev/null", O_WRONLY);
    if (null < 0)
        return;
    g_saved_stderr = dup(STDERR_FILENO);
    if (g_saved_stderr >= 0)
        dup2(null, STDERR_FILENO);
    close(null);
}

static void restore_terminal(void)
{
    if (g_curses) {
        g_curses = 0;
        endwin();
    }
    if (g_saved_stderr >= 0) {
        dup2(g_saved_stderr, STDERR_FILENO);
        close(g_saved_stderr);
        g_saved_stderr = -1;
    }
}

double tui_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ---- the run ---- */

void tui_msg(explorer *ex, int err, double secs, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(ex->msg, sizeof ex->msg, fmt, ap);
    va_end(ap);
    ex->msg_err = err;
    ex->msg_until = secs > 0 ? tui_now() + secs : HUGE_VAL;
}

static void stopped(explorer *ex, int st)
{
    ex->status = st;
    ex->status_tau = sim_status_tau(ex->s);
    ex->ui.paused = 1;
    /* the reason first and short, so it fits 80 columns */
    const char *why = st == CAP_LIFTOFF     ? "lift-off (N <= 0)"
                      : st == CAP_DELTA     ? "slip determinant Delta <= 0"
                      : st == CAP_NONFINITE ? "diverged (non-finite state)"
                      : st == CAP_STEPSIZE  ? "step size underflow"
                                            : cap_status_str(st);
    tui_msg(ex, 1, 0, "stopped at τ = %.2f: %s · change a value, then space · r resets",
            ex->status_tau, why);
}

static void reset_run(explorer *ex)
{
    if (ex->playing) {
        ex->playing = 0;
        tui_msg(ex, 0, 5, "playback ended by the reset; changes are recorded from here");
    }
    /* the recording starts again from the parameters of this reset */
    ex->recp.p = ex->p;
    timeline_free(&ex->recp.timeline);
    sim_set_params(ex->s, &ex->p);
    sim_reset(ex->s);
    double y[4];
    sim_state(ex->s, y);
    tui_record_reset(&ex->rec, &ex->p, sim_tau(ex->s), y, sim_phase(ex->s));
    ex->goal = 0;
    ex->rx.valid = ex->ry.valid = ex->rtx.valid = ex->rty.valid = 0;
    ex->status = sim_status(ex->s);
    if (ex->status)
        stopped(ex, ex->status);
}

static void params_changed(explorer *ex)
{
    ex->changed = 1;
    if (ex->playing) {
        ex->playing = 0;
        tui_msg(ex, 0, 5, "playback ended: you changed a parameter (changes are recorded)");
    }
    /* record the change at the grid point the run stands on (sim.h), as replay applies it */
    if (ex->ui.last_param >= 0 &&
        timeline_add(&ex->recp.timeline, sim_tau(ex->s), ex->ui.last_param, ex->ui.last_value))
        tui_msg(ex, 1, 5, "out of memory: this change is not recorded");
    int st = sim_set_params(ex->s, &ex->p);
    tui_record_retime(&ex->rec, &ex->p, sim_tau(ex->s));
    ex->goal = sim_tau(ex->s);
    if (st) {
        stopped(ex, st);
    } else if (ex->status) {
        ex->status = 0;
        tui_msg(ex, 0, 4, "parameter changed; space resumes from τ = %.4f", sim_tau(ex->s));
    }
}

/* A change of the timeline being played back has just been applied to the sim. */
static void played_change(explorer *ex)
{
    const timeline_entry *e = &ex->playps.timeline.entries[ex->play_next - 1];
    ex->p = *sim_params(ex->s);
    ex->changed = 1;
    timeline_add(&ex->recp.timeline, e->tau, e->param, e->value);
    tui_record_retime(&ex->rec, &ex->p, sim_tau(ex->s));
    char v[64];
    params_format(&ex->p, e->param, v, sizeof v);
    tui_msg(ex, 0, 4, "playback %zu/%zu: τ = %.4f, %s = %.12s", ex->play_next,
            ex->playps.timeline.n, e->tau, params_info((size_t)e->param)->name, v);
    if (ex->play_next == ex->playps.timeline.n)
        ex->playing = 0;
}

/*
 * Integrate toward ex->goal until the goal or the wall-time deadline, one quantum of the
 * sim's stop grid at a time (sim.h): the stops never depend on the frame times, so what was
 * recorded replays to the same bits off-screen (capsule replay). The run may end up to one
 * quantum (T/16) ahead of the goal.
 */
static void integrate(explorer *ex, double deadline)
{
    sim_observer obs = {&ex->rec, tui_record_on_step, NULL};
    while (sim_tau(ex->s) < ex->goal) {
        size_t before = ex->play_next;
        int st = ex->playing ? timeline_play_step(&ex->playps.timeline, &ex->play_next, ex->s, &obs)
                             : sim_advance_quantum(ex->s, &obs);
        if (ex->playing && ex->play_next != before)
            played_change(ex);
        if (st) {
            stopped(ex, st);
            return;
        }
        if (tui_now() >= deadline)
            break;
    }
}

/* w: save the run as a preset: the parameters at the last reset and every change since (a
 * timeline), to the current tau, with the state reached there so a replay can be checked. */
static void save_preset(explorer *ex)
{
    tui_ui *u = &ex->ui;
    preset out;
    char err[600], path[4200];
    if (preset_capture(&out, &ex->recp, &ex->recp.p, NULL, u->pname) != 0) {
        tui_msg(ex, 1, 6, "cannot save: out of memory");
        return;
    }
    if (ex->opt.method)
        snprintf(out.method, sizeof out.method, "%s", ex->opt.method->name);
    out.tol = ex->opt.tol;
    out.dt = ex->opt.dt;
    out.tau_end = sim_tau(ex->s);
    out.has_final_state = 1;
    sim_state(ex->s, out.final_state);
    snprintf(out.description, sizeof out.description,
             "Recorded in the explorer from %.100s: %zu changes, to tau = %.6g (capsule replay "
             "plays it back).",
             ex->preset, out.timeline.n, out.tau_end);
    int e = preset_save(&out, u->pname, u->save_force, err, sizeof err);
    preset_free(&out);
    if (e == PRESET_EEXIST) {
        tui_ui_ask_overwrite(u);
        tui_msg(ex, 0, 0, "%s exists: overwrite it? y / n", u->pname);
        return;
    }
    if (e != 0) {
        tui_msg(ex, 1, 8, "not saved: %s", err);
        return;
    }
    preset_save_path(u->pname, path, sizeof path);
    tui_msg(ex, 0, 10, "saved %s (%zu changes, τ %.2f) · capsule replay %s", path,
            ex->recp.timeline.n, sim_tau(ex->s), u->pname);
}

/* ---- input ---- */

static int translate_key(int ch)
{
    switch (ch) {
    case KEY_UP:
        return TK_UP;
    case KEY_DOWN:
        return TK_DOWN;
    case KEY_LEFT:
        return TK_LEFT;
    case KEY_RIGHT:
        return TK_RIGHT;
    case KEY_ENTER:
    case '\n':
    case '\r':
        return TK_ENTER;
    case 27:
        return TK_ESC;
    case KEY_BACKSPACE:
    case 127:
    case 8:
        return TK_BACKSPACE;
    case KEY_RESIZE:
        return TK_RESIZE;
    case KEY_PPAGE:
        return TK_PGUP;
    case KEY_NPAGE:
        return TK_PGDN;
    case KEY_HOME:
        return TK_HOME;
    case KEY_END:
        return TK_END;
    case 3:
        return TK_CTRL_C;
    case 12:
        return TK_CTRL_L;
    }
    return ch;
}

static int do_export(explorer *ex);

static int apply_effects(explorer *ex, int fx)
{
    if (fx & TE_MESSAGE)
        tui_msg(ex, 1, 6, "%s", ex->ui.msg);
    if (fx & TE_PARAMS) {
        params_changed(ex);
        int i = tui_ui_param(&ex->ui);
        if (i >= 0 && params_info((size_t)i)->kind == PK_INITIAL)
            tui_msg(ex, 0, 5, "%s is part of the initial state: it takes effect on r (reset)",
                    params_info((size_t)i)->name);
    }
    if (fx & TE_RESET) {
        ex->ui.paused = 0;
        ex->msg_err = 0;
        ex->msg[0] = '\0';
        reset_run(ex);
    }
    if (fx & TE_PAUSE) {
        if (!ex->ui.paused && ex->status) {
            /* Resume after a stop: try again from where it stopped. */
            int st = sim_set_params(ex->s, &ex->p);
            if (st) {
                stopped(ex, st);
            } else {
                ex->status = 0;
                ex->msg_err = 0;
                ex->msg[0] = '\0';
            }
        }
        ex->goal = sim_tau(ex->s);
    }
    if (fx & TE_CANCEL) {
        if (ex->sweep_live && !atomic_load(&ex->sw.finished)) {
            tui_sweep_stop(&ex->sw);
            tui_msg(ex, 0, 4, "sweep cancelled after %d of %d values", ex->sw.ndone, ex->sw.npts);
        }
    }
    if (fx & TE_SWEEP)
        tui_sweep_start(ex);
    if (fx & TE_EXPORT)
        do_export(ex);
    if (fx & TE_SAVE)
        save_preset(ex);
    if (fx & TE_REDRAW)
        clearok(curscr, FALSE);
    return fx & TE_QUIT;
}

static void relayout(explorer *ex)
{
    int rows, cols;
    getmaxyx(stdscr, rows, cols);
    tui_layout_compute(cols, rows, &ex->L);
}

/* Read every pending key; returns 1 to quit. */
static int handle_input(explorer *ex)
{
    int ch;
    while ((ch = getch()) != ERR) {
        if (ch == KEY_RESIZE) {
            relayout(ex);
            continue;
        }
        if (ch == KEY_MOUSE) {
            MEVENT me;
            if (getmouse(&me) != OK)
                continue;
            int what = 0;
            if (me.bstate & (BUTTON1_CLICKED | BUTTON1_PRESSED | BUTTON1_RELEASED))
                what = TM_CLICK;
            else if (me.bstate & BUTTON4_PRESSED)
                what = TM_WHEEL_UP;
#ifdef BUTTON5_PRESSED
            else if (me.bstate & BUTTON5_PRESSED)
                what = TM_WHEEL_DOWN;
#endif
            if (what && apply_effects(ex, tui_ui_mouse(&ex->ui, &ex->p, &ex->L, me.x, me.y, what)))
                return 1;
            continue;
        }
        int fx = tui_ui_key(&ex->ui, &ex->p, translate_key(ch));
        if (!ex->L.ok && (fx & TE_QUIT))
            return 1;
        if (apply_effects(ex, fx))
            return 1;
    }
    return 0;
}

/* ---- setup and the loop ---- */

static void help_text(FILE *f)
{
    fputs("usage: capsule tui [run options] [--speed N|max] [--fps N] [--ascii] [--mono]\n"
          "       capsule tui --bench SECONDS [run options]\n"
          "The live explorer: integrates the capsule while you change its parameters.\n"
          "Press ? inside for the keys (listed below).\n"
          "  --speed N|max   initial speed: multiple of real time (1, 2, 4, ... 1024) or max\n"
          "  --fps N         frame rate (default 60)\n"
          "  --ascii         ASCII borders and plots even in a UTF-8 locale\n"
          "  --mono          no colours\n"
          "  --bench SECONDS run the frame loop headless (a virtual 120x36 screen) and print\n"
          "                  frames per second and the CPU share at the chosen speed\n",
          f);
    cli_run_help(f);
    size_t n;
    const char *const *lines = tui_help_lines(&n);
    fputs("\nInside:\n", f);
    for (size_t i = 1; i < n; i++)
        fprintf(f, "  %s\n", lines[i]);
}

static int explorer_loop(explorer *ex, double fps_target, double bench_secs)
{
    double frame = 1.0 / fps_target;
    double t_last = tui_now();
    ex->t_meas = t_last;
    ex->tau_meas = sim_tau(ex->s);
    double t_start = t_last, c_start = cpu_s(), tau_start = sim_tau(ex->s);
    long frames = 0;
    struct pollfd pfd = {STDIN_FILENO, POLLIN, 0};
    for (;;) {
        double t0 = tui_now();
        if (g_signal)
            break;
        if (!ex->bench && handle_input(ex))
            break;
        double wall = t0 - t_last;
        t_last = t0;
        if (wall > 0.25)
            wall = 0.25;
        if (!ex->ui.paused && !ex->status) {
            double f = tui_speed_factor(ex->ui.speed);
            double wn = params_omega_n(&ex->p);
            double tau = sim_tau(ex->s);
            if (f > 0) {
                ex->goal += f * wn * wall;
                /* Do not build up a debt the machine cannot pay back. */
                if (ex->goal - tau > f * wn * 0.25)
                    ex->goal = tau + f * wn * 0.25;
                /* the run may be up to a quantum ahead of the goal (it stops on its grid):
                 * the goal catches up by itself, so it is not moved up to the run */
            } else {
                ex->goal = HUGE_VAL;
            }
            integrate(ex, t0 + 0.6 * frame);
            if (f == 0)
                ex->goal = sim_tau(ex->s);
        } else {
            ex->goal = sim_tau(ex->s);
        }
        if (ex->sweep_live && ex->sw.started && atomic_load(&ex->sw.finished)) {
            pthread_join(ex->sw.th, NULL);
            ex->sw.started = 0;
            if (!atomic_load(&ex->sw.cancel))
                tui_msg(ex, 0, 6, "sweep done: %d values in %.1f s", ex->sw.ndone,
                        ex->sw.t_end - ex->sw.t_start);
        }
        tui_draw(ex);
        frames++;
        ex->frames_meas++;
        double t1 = tui_now();
        if (t1 - ex->t_meas >= 1.0) {
            ex->fps = ex->frames_meas / (t1 - ex->t_meas);
            ex->speed_now =
                (sim_tau(ex->s) - ex->tau_meas) / (params_omega_n(&ex->p) * (t1 - ex->t_meas));
            ex->t_meas = t1;
            ex->tau_meas = sim_tau(ex->s);
            ex->frames_meas = 0;
        }
        if (bench_secs > 0 && t1 - t_start >= bench_secs)
            break;
        double wait = t0 + frame - tui_now();
        if (wait > 0) {
            if (ex->bench) {
                struct timespec ts = {0, (long)(wait * 1e9)};
                nanosleep(&ts, NULL);
            } else {
                poll(&pfd, 1, (int)ceil(wait * 1000));
            }
        }
    }
    if (bench_secs > 0) {
        double wall = tui_now() - t_start, cpu = cpu_s() - c_start;
        double tau = sim_tau(ex->s) - tau_start;
        char sp[16];
        tui_speed_label(ex->ui.speed, sp, sizeof sp);
        restore_terminal();
        printf("tui bench: %.1f s on a %dx%d screen at speed %s: %.1f fps, CPU %.1f%% of one "
               "core, simulated %.2fx real time (tau %.1f)%s\n",
               wall, ex->L.cols, ex->L.rows, sp, frames / wall, 100 * cpu / wall,
               tau / (params_omega_n(&ex->p) * wall), tau, ex->status ? " -- the run stopped" : "");
    }
    return 0;
}

int cmd_tui(int argc, char **argv)
{
    cli_run r;
    cli_run_init(&r);
    double bench = 0, fps = 60;
    int speed = -1, force_ascii = 0, mono = 0;
    for (int i = 1; i < argc; i++) {
        int k = cli_run_option(argc, argv, &i, &r);
        if (k < 0) {
            cli_run_free(&r);
            return EXIT_USAGE;
        }
        if (k > 0)
            continue;
        const char *a = argv[i];
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            help_text(stdout);
            cli_run_free(&r);
            return EXIT_OK;
        } else if (strcmp(a, "--bench") == 0) {
            const char *v = cli_value(argc, argv, &i);
            if (!v || cli_double("--bench", v, &bench) || !(bench > 0)) {
                if (v && !(bench > 0))
                    cli_error("--bench: '%s' is not a positive number of seconds", v);
                cli_run_free(&r);
                return EXIT_USAGE;
            }
        } else if (strcmp(a, "--fps") == 0) {
            const char *v = cli_value(argc, argv, &i);
            if (!v || cli_double("--fps", v, &fps) || !(fps >= 1 && fps <= 240)) {
                if (v)
                    cli_error("--fps: '%s' must be between 1 and 240", v);
                cli_run_free(&r);
                return EXIT_USAGE;
            }
        } else if (strcmp(a, "--speed") == 0) {
            const char *v = cli_value(argc, argv, &i);
            if (!v) {
                cli_run_free(&r);
                return EXIT_USAGE;
            }
            for (int s = 0; s < TUI_NSPEEDS; s++) {
                char lab[16];
                tui_speed_label(s, lab, sizeof lab);
                if (strcmp(v, lab) == 0 ||
                    (lab[strlen(lab) - 1] == 'x' && strncmp(v, lab, strlen(lab) - 1) == 0 &&
                     strlen(v) == strlen(lab) - 1))
                    speed = s;
            }
            if (speed < 0) {
                cli_error("--speed: '%s' is not one of 1 2 4 ... 1024 max", v);
                cli_run_free(&r);
                return EXIT_USAGE;
            }
        } else if (strcmp(a, "--ascii") == 0) {
            force_ascii = 1;
        } else if (strcmp(a, "--mono") == 0) {
            mono = 1;
        } else {
            cli_error("tui: unknown option '%s' (try capsule tui --help)", a);
            cli_run_free(&r);
            return EXIT_USAGE;
        }
    }
    if (cli_run_finish(&r)) {
        cli_run_free(&r);
        return EXIT_USAGE;
    }
    if (bench <= 0 && (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO))) {
        cli_error("tui: the explorer needs a terminal (stdin and stdout are not both one); "
                  "try `capsule run` for text output");
        cli_run_free(&r);
        return EXIT_FAIL;
    }
    explorer *ex = calloc(1, sizeof *ex);
    if (!ex) {
        cli_error("tui: out of memory");
        cli_run_free(&r);
        return EXIT_FAIL;
    }
    ex->p = r.p;
    ex->opt = r.rc.opt;
    ex->bench = bench > 0;
    snprintf(ex->preset, sizeof ex->preset, "%s",
             r.have_preset ? r.ps.name
             : r.nsets     ? "custom"
                           : "table1-ps1");
    if (ex->opt.method && ex->opt.method->adaptive)
        snprintf(ex->method, sizeof ex->method, "%s %.0e", ex->opt.method->name,
                 ex->opt.tol > 0 ? ex->opt.tol : 1e-10);
    else if (ex->opt.method)
        snprintf(ex->method, sizeof ex->method, "%s dt %.2g", ex->opt.method->name,
                 ex->opt.dt > 0 ? ex->opt.dt : params_period(&ex->p) / 1000);
    else
        snprintf(ex->method, sizeof ex->method, "dopri5");
    ex->sweep_transient = r.rc.transient;
    ex->sweep_periods = r.rc.periods;
    ex->ps_sweep_param = -1;
    if (r.have_preset && r.ps.has_sweep) {
        ex->ps_sweep_param = params_find(r.ps.sweep_param);
        ex->ps_sweep_from = r.ps.sweep_from;
        ex->ps_sweep_to = r.ps.sweep_to;
        ex->ps_sweep_ic = r.ps.sweep_ic;
    }
    /* what w saves starts from these parameters; a preset's timeline is played back */
    preset_init(&ex->playps);
    int capt = preset_capture(&ex->recp, NULL, &ex->p, NULL, ex->preset);
    int have_timeline = r.have_preset && r.ps.timeline.n > 0;
    if (capt == 0 && have_timeline)
        capt = preset_capture(&ex->playps, &r.ps, &ex->p, NULL, r.ps.name);
    cli_run_free(&r);
    if (capt != 0) {
        cli_error("tui: out of memory");
        preset_free(&ex->recp);
        preset_free(&ex->playps);
        free(ex);
        return EXIT_FAIL;
    }
    ex->s = sim_new(&ex->p, &ex->opt);
    if (!ex->s) {
        cli_error("tui: cannot start the simulation with these parameters or options");
        free(ex);
        return EXIT_FAIL;
    }
    const char *cs = nl_langinfo(CODESET);
    ex->utf8 = !force_ascii && cs && (strcmp(cs, "UTF-8") == 0 || strcmp(cs, "utf8") == 0);
    ex->color = !mono && !getenv("NO_COLOR");

    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGHUP, &sa, NULL);
    sigaction(SIGQUIT, &sa, NULL);
    atexit(restore_terminal);

    SCREEN *scr = NULL;
    FILE *bench_out = NULL, *bench_in = NULL;
    if (ex->bench) {
        /* A virtual 120x36 xterm writing to /dev/null: the same drawing, nobody watching. */
        bench_out = fopen("/dev/null", "w");
        bench_in = fopen("/dev/null", "r");
        setenv("LINES", "36", 1);
        setenv("COLUMNS", "120", 1);
        if (bench_out && bench_in)
            scr = newterm("xterm-256color", bench_out, bench_in);
        if (!scr && bench_out && bench_in)
            scr = newterm("vt100", bench_out, bench_in);
    } else {
        scr = newterm(NULL, stdout, stdin);
    }
    if (!scr) {
        cli_error("tui: cannot initialise the terminal (TERM=%s)",
                  getenv("TERM") ? getenv("TERM") : "unset");
        sim_free(ex->s);
        free(ex);
        return EXIT_FAIL;
    }
    set_term(scr);
    g_curses = 1;
    if (!ex->bench)
        quiet_stderr();
    cbreak();
    noecho();
    nonl();
    keypad(stdscr, TRUE);
    nodelay(stdscr, TRUE);
    curs_set(0);
    set_escdelay(25);
    if (!ex->bench)
        mousemask(BUTTON1_CLICKED | BUTTON1_PRESSED | BUTTON4_PRESSED
#ifdef BUTTON5_PRESSED
                      | BUTTON5_PRESSED
#endif
                  ,
                  NULL);
    mouseinterval(0);
    tui_init_colors(ex);
    tui_ui_init(&ex->ui, &ex->p);
    if (speed >= 0)
        ex->ui.speed = speed;
    else if (ex->bench)
        ex->ui.speed = 0; /* real time: 1x */
    if (ex->bench && speed < 0)
        ex->ui.speed = 0;
    tui_canvas_init(&ex->cv_plot, 1, 1);
    tui_canvas_init(&ex->cv_cap, 1, 1);
    tui_canvas_init(&ex->cv_time, 1, 1);
    ex->range_mode = -1;
    ex->time_mode = -1;
    relayout(ex);
    reset_run(ex);
    if (have_timeline) {
        ex->playing = 1;
        ex->play_next = 0;
        tui_msg(ex, 0, 6, "playing back %s: %zu changes to τ = %.2f (a change of yours ends it)",
                ex->playps.name, ex->playps.timeline.n,
                ex->playps.timeline.entries[ex->playps.timeline.n - 1].tau);
    }
    explorer_loop(ex, fps, bench);
    int sig = g_signal;
    restore_terminal();
    delscreen(scr);
    if (bench_out)
        fclose(bench_out);
    if (bench_in)
        fclose(bench_in);
    if (ex->sweep_live) {
        tui_sweep_free(&ex->sw);
        pthread_mutex_destroy(&ex->sw.mx);
    }
    if (ex->exported)
        tui_export_cleanup();
    tui_canvas_free(&ex->cv_plot);
    tui_canvas_free(&ex->cv_cap);
    tui_canvas_free(&ex->cv_time);
    sim_free(ex->s);
    preset_free(&ex->recp);
    preset_free(&ex->playps);
    free(ex);
    if (sig) {
        fprintf(stderr, "capsule: stopped by signal %d\n", sig);
        return 128 + sig;
    }
    return EXIT_OK;
}

/* Export the current view (tui_export.c does the drawing). */
static int do_export(explorer *ex)
{
    size_t ntime = tui_record_trail(&ex->rec, TIME_PERS);
    size_t npc = tui_record_npc(&ex->rec, NPC_SHOWN);
    size_t nsw = 0;
    live_sweep *w = &ex->sw;
    int sweep = ex->ui.sweeping && ex->sweep_live;
    if (sweep) {
        pthread_mutex_lock(&w->mx);
        for (int i = 0; i < w->npts; i++)
            nsw += (size_t)(w->count[i] > 0 ? w->count[i] : 0);
        pthread_mutex_unlock(&w->mx);
    }
    tui_sample *tt = malloc((ntime ? ntime : 1) * sizeof *tt);
    double(*pc)[4] = malloc((npc ? npc : 1) * sizeof *pc);
    double *sx = malloc((nsw ? nsw : 1) * sizeof *sx), *sy = malloc((nsw ? nsw : 1) * sizeof *sy);
    size_t nav = sweep ? (size_t)w->npts : 0, jav = 0;
    double *av = malloc((nav ? nav : 1) * sizeof *av), *avv = malloc((nav ? nav : 1) * sizeof *avv);
    if (!tt || !pc || !sx || !sy || !av || !avv) {
        free(tt);
        free(pc);
        free(sx);
        free(sy);
        free(av);
        free(avv);
        tui_msg(ex, 1, 6, "export: out of memory");
        return -1;
    }
    for (size_t k = 0; k < ntime; k++)
        tt[k] = *tui_record_sample(&ex->rec, ntime - 1 - k);
    for (size_t k = 0; k < npc; k++)
        memcpy(pc[k], tui_record_pc(&ex->rec, k), sizeof pc[0]);
    if (sweep) {
        size_t j = 0;
        pthread_mutex_lock(&w->mx);
        for (int i = 0; i < w->npts; i++)
            for (int k = 0; k < w->count[i] && j < nsw; k++, j++) {
                sx[j] = w->value[i];
                sy[j] = w->theta[i * w->per + k];
            }
        for (int i = 0; i < w->npts && jav < nav; i++)
            if (isfinite(w->avg[i])) {
                avv[jav] = w->value[i];
                av[jav++] = w->avg[i];
            }
        pthread_mutex_unlock(&w->mx);
        nsw = j;
    }
    tui_stats st;
    tui_record_stats(&ex->rec, &st);
    char stat[512];
    tui_status_text(ex, &st, 400, stat, sizeof stat);
    const char *sym = sweep ? params_info((size_t)w->param)->symbol : NULL;
    tui_view v = {0};
    v.p = &ex->p;
    v.preset = ex->preset;
    v.trail = tt;
    v.ntrail = ntime;
    v.pc = (const double(*)[4])pc;
    v.npc = npc;
    v.plot = ex->ui.plot;
    v.timeplot = ex->ui.timeplot;
    v.tau = sim_tau(ex->s);
    v.periods = TIME_PERS;
    v.method = ex->method;
    v.stats = stat;
    v.sweep_x = sx;
    v.sweep_y = sy;
    v.nsweep = nsw;
    v.sweep_label = sym;
    v.sweep_v = avv;
    v.sweep_avg = av;
    v.nsweep_avg = jav;
    char path[256], err[256];
    for (int k = 1; k < 1000; k++) {
        snprintf(path, sizeof path, "capsule-%s%s-tau%.0f%s%.0d.png", ex->preset,
                 sweep ? "-sweep" : "", sim_tau(ex->s), k > 1 ? "-" : "", k > 1 ? k : 0);
        if (access(path, F_OK) != 0)
            break;
    }
    int rc = tui_export_png(&v, path, err, sizeof err);
    ex->exported = 1;
    if (rc == 0) {
        char cwd[4096];
        tui_msg(ex, 0, 10, "exported %s/%s", getcwd(cwd, sizeof cwd) ? cwd : ".", path);
    } else {
        tui_msg(ex, 1, 10, "export failed: %s", err);
    }
    free(tt);
    free(pc);
    free(sx);
    free(sy);
    free(av);
    free(avv);
    return rc;
}
