/*
 * The explorer's session (tui_run.h): one loop at a fixed frame rate reads the keys and the
 * mouse (the key table of tui_keys.c turns a key into effects, carried out here through
 * tui_act.c), integrates the capsule for a slice of wall time (in quanta of the sim's stop
 * grid, so a slow step never stalls the display), and redraws the whole screen (tui_draw.c);
 * ncurses sends only what changed. Signals only set a flag; every way out restores the
 * terminal (endwin, stderr back).
 */
#define _XOPEN_SOURCE_EXTENDED 1
#include "tui_run.h"
#include "tui_app.h"
#include "tui_clock.h"
#include "tui_draw.h"

#include <curses.h>
#include <term.h>
#include <fcntl.h>
#include <langinfo.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static volatile sig_atomic_t g_signal;
static int g_curses, g_drag_mode;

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
    if (g_drag_mode) {
        g_drag_mode = 0;
        fputs("\033[?1002l", stdout);
        fflush(stdout);
    }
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

/* Input: the terminal's keys and mouse turned into the explorer's keys (tui_keys.h). */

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
    case KEY_DC:
        return TK_DELETE;
    case 3:
        return TK_CTRL_C;
    case 12:
        return TK_CTRL_L;
    }
    return ch;
}

/* Carry out the effects of a key (tui_ui.h); returns 1 to quit. */
static int apply_effects(explorer *ex, int fx)
{
    if (fx & TE_MESSAGE) {
        tui_msg(&ex->view.msg, 1, 8, "%s",
                ex->view.ui.msg); /* a refusal: it goes at the next key */
    }
    if (fx & TE_PARAMS)
        tui_act_params_changed(ex);
    if (fx & TE_RESET) {
        ex->view.ui.paused = 0;
        tui_msg_clear(&ex->view.msg);
        tui_act_reset(ex);
    }
    if (fx & TE_PAUSE)
        tui_act_pause(ex);
    if (fx & TE_CANCEL)
        tui_act_cancel(ex);
    if (fx & TE_SWEEP_FORM)
        tui_act_sweep_form(ex);
    if (fx & TE_SWEEP)
        tui_act_sweep(ex);
    if (fx & TE_VIEW)
        tui_act_view(ex);
    if (fx & TE_SCURSOR)
        tui_act_scursor(ex);
    if (fx & TE_SCURSOR_RUN)
        tui_act_scursor_run(ex);
    if (fx & TE_CONTINUE)
        tui_act_continue(ex);
    if (fx & TE_CURVES_FORM)
        tui_act_curves_form(ex);
    if (fx & TE_CURVES)
        tui_act_curves(ex);
    if (fx & TE_START_AT)
        tui_act_start_at(ex);
    if (fx & TE_STATE_INIT)
        tui_act_state_init(ex);
    if (fx & TE_STEP)
        tui_act_step(ex);
    if (fx & TE_SETTINGS)
        tui_act_settings(ex);
    if (fx & TE_CLEAR) {
        tui_strobe_clear(&ex->jobs.strobe);
        tui_msg(&ex->view.msg, 0, 3, "the Poincaré section is cleared");
    }
    if (fx & TE_EXPORT_BEGIN)
        tui_act_export_begin(ex);
    if (fx & TE_EXPORT)
        tui_act_export(ex);
    if (fx & TE_SAVE)
        tui_act_save(ex);
    if (fx & TE_REDRAW)
        clearok(curscr, FALSE);
    return fx & TE_QUIT;
}

static void relayout(explorer *ex)
{
    int rows, cols;
    getmaxyx(stdscr, rows, cols);
    tui_layout_compute(cols, rows, &ex->view.L);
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
            if (me.bstate & BUTTON1_PRESSED)
                what = TM_PRESS;
            else if (me.bstate & BUTTON1_RELEASED)
                what = TM_RELEASE;
            else if (me.bstate & BUTTON1_CLICKED)
                what = TM_CLICK;
            else if (me.bstate & REPORT_MOUSE_POSITION)
                what = TM_DRAG; /* a move with the button down (button-event tracking) */
            else if (me.bstate & BUTTON4_PRESSED)
                what = TM_WHEEL_UP;
#ifdef BUTTON5_PRESSED
            else if (me.bstate & BUTTON5_PRESSED)
                what = TM_WHEEL_DOWN;
#endif
            if (what && what != TM_DRAG)
                tui_msg_key(&ex->view.msg);
            if (what && apply_effects(ex, tui_ui_mouse(&ex->view.ui, &ex->run.p, &ex->view.L, me.x,
                                                       me.y, what)))
                return 1;
            continue;
        }
        tui_msg_key(&ex->view.msg);
        int fx = tui_ui_key(&ex->view.ui, &ex->run.p, translate_key(ch));
        if (!ex->view.L.ok && (fx & TE_QUIT))
            return 1;
        if (apply_effects(ex, fx))
            return 1;
    }
    return 0;
}

/* The frame loop, and the session around it. */

static void explorer_loop(explorer *ex, double fps_target, double bench_secs, tui_outcome *out)
{
    double frame = 1.0 / fps_target;
    double t_last = tui_now();
    ex->run.t_meas = t_last;
    ex->run.tau_meas = sim_tau(ex->run.s);
    double t_start = t_last, c_start = tui_cpu_now(), tau_start = sim_tau(ex->run.s);
    long frames = 0;
    struct pollfd pfd = {STDIN_FILENO, POLLIN, 0};
    for (;;) {
        double t0 = tui_now();
        if (g_signal)
            break;
        if (!ex->view.bench && handle_input(ex))
            break;
        double wall = t0 - t_last;
        t_last = t0;
        if (wall > 0.25)
            wall = 0.25;
        if (!ex->view.ui.paused && !ex->run.status) {
            double f = tui_speed_factor(ex->view.ui.speed);
            double wn = params_omega_n(&ex->run.p);
            double tau = sim_tau(ex->run.s);
            if (f > 0) {
                ex->run.goal += f * wn * wall;
                /* Do not build up a debt the machine cannot pay back. */
                if (ex->run.goal - tau > f * wn * 0.25)
                    ex->run.goal = tau + f * wn * 0.25;
                /* the run stops at the goal, inside a quantum if need be (tui_act.c) */
            } else {
                ex->run.goal = HUGE_VAL;
            }
            tui_act_integrate(ex, t0 + 0.6 * frame);
            if (f == 0)
                ex->run.goal = sim_tau(ex->run.s);
        } else if (ex->run.step_to > sim_tau(ex->run.s) && !ex->run.status) {
            /* n: one period on while paused, in frame-sized slices */
            ex->run.goal = ex->run.step_to;
            tui_act_integrate(ex, t0 + 0.6 * frame);
            if (sim_tau(ex->run.s) >= ex->run.step_to)
                ex->run.step_to = 0;
        } else {
            ex->run.goal = sim_tau(ex->run.s);
        }
        tui_stats st;
        tui_record_stats(&ex->run.rec, &st);
        tui_strip_update(&ex->run.strip, st.avg, st.n);
        tui_stab_frame(&ex->jobs.stabw, &ex->run.p, &ex->run.opt, &ex->run.rec, &st,
                       ex->run.status != 0, &ex->jobs.stab);
        tui_motion_of(&st, &ex->jobs.stab, ex->run.p.friction, ex->run.status != 0,
                      &ex->jobs.motion);
        tui_act_jobs_frame(ex);
        tui_draw(ex);
        frames++;
        ex->run.frames_meas++;
        double t1 = tui_now();
        if (t1 - ex->run.t_meas >= 1.0) {
            ex->run.fps = ex->run.frames_meas / (t1 - ex->run.t_meas);
            ex->run.speed_now = (sim_tau(ex->run.s) - ex->run.tau_meas) /
                                (params_omega_n(&ex->run.p) * (t1 - ex->run.t_meas));
            ex->run.t_meas = t1;
            ex->run.tau_meas = sim_tau(ex->run.s);
            ex->run.frames_meas = 0;
        }
        if (bench_secs > 0 && t1 - t_start >= bench_secs)
            break;
        double wait = t0 + frame - tui_now();
        if (wait > 0) {
            if (ex->view.bench) {
                struct timespec ts = {0, (long)(wait * 1e9)};
                nanosleep(&ts, NULL);
            } else {
                poll(&pfd, 1, (int)ceil(wait * 1000));
            }
        }
    }
    if (bench_secs > 0) {
        out->wall = tui_now() - t_start;
        out->cpu = tui_cpu_now() - c_start;
        out->tau = sim_tau(ex->run.s) - tau_start;
        out->realtime = out->tau / (params_omega_n(&ex->run.p) * out->wall);
        out->frames = frames;
        out->cols = ex->view.L.cols;
        out->rows = ex->view.L.rows;
        tui_speed_label(ex->view.ui.speed, out->speed, sizeof out->speed);
        out->stopped = ex->run.status != 0;
    }
}

/* The explorer for configuration c, its simulation and its presets; NULL with err set. */
static explorer *explorer_new(const tui_config *c, char *err, size_t errlen)
{
    explorer *ex = calloc(1, sizeof *ex);
    if (!ex) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    ex->run.p = c->p;
    ex->jobs.stab.multiplier = ex->jobs.stab.lyapunov = NAN;
    tui_stab_init(&ex->jobs.stabw);
    ex->run.opts = c->opts;
    ex->run.opt = c->opts.rc.opt;
    ex->view.bench = c->bench > 0;
    snprintf(ex->run.preset, sizeof ex->run.preset, "%s", c->name);
    const sim_options *o = &ex->run.opt;
    snprintf(ex->run.method, sizeof ex->run.method, "dop853");
    tui_act_method_label(ex);
    /* the run has settled when its Poincare map has converged to 10 x tol, as capsule run's
     * transient ends (its fixed count the one it falls back to) */
    ex->run.rec.conv_tol = 10 * (o->tol > 0 ? o->tol : 1e-11);
    ex->run.rec.settle_min = c->opts.rc.transient > 0 ? c->opts.rc.transient : 100;
    ex->jobs.strobe_p = ex->run.p;
    ex->jobs.ps_sweep_param = -1;
    if (c->ps && c->ps->has_sweep) {
        ex->jobs.ps_sweep_param = params_find(c->ps->sweep_param);
        ex->jobs.ps_sweep_from = c->ps->sweep_from;
        ex->jobs.ps_sweep_to = c->ps->sweep_to;
        ex->jobs.ps_sweep_ic = c->ps->sweep_ic;
        ex->jobs.ps_sweep_steps = c->ps->sweep_steps;
        ex->jobs.ps_sweep_dir = c->ps->sweep_direction;
    }
    /* what w saves starts from these parameters; a preset's timeline is played back */
    preset_init(&ex->run.playps);
    int capt = preset_capture(&ex->run.recp, NULL, &ex->run.p, NULL, ex->run.preset);
    if (capt == 0 && c->ps && c->ps->timeline.n > 0)
        capt = preset_capture(&ex->run.playps, c->ps, &ex->run.p, NULL, c->ps->name);
    if (capt != 0) {
        snprintf(err, errlen, "out of memory");
        preset_free(&ex->run.recp);
        preset_free(&ex->run.playps);
        free(ex);
        return NULL;
    }
    ex->run.s = sim_new(&ex->run.p, &ex->run.opt);
    if (!ex->run.s) {
        snprintf(err, errlen, "cannot start the simulation with these parameters or options");
        preset_free(&ex->run.recp);
        preset_free(&ex->run.playps);
        free(ex);
        return NULL;
    }
    const char *cs = nl_langinfo(CODESET);
    ex->view.utf8 = !c->ascii && cs && (strcmp(cs, "UTF-8") == 0 || strcmp(cs, "utf8") == 0);
    ex->view.color = !c->mono && !getenv("NO_COLOR");
    return ex;
}

static void explorer_free(explorer *ex)
{
    /* a job's step that does not end in a moment is left to the process's exit */
    if (tui_act_jobs_stop(ex, 1.0) != 0)
        return;
    if (ex->view.exported)
        tui_export_cleanup();
    tui_canvas_free(&ex->view.cv_plot);
    tui_canvas_free(&ex->view.cv_cap);
    tui_canvas_free(&ex->view.cv_time);
    sim_free(ex->run.s);
    preset_free(&ex->run.recp);
    preset_free(&ex->run.playps);
    free(ex);
}

/* The terminal in the explorer's modes: the real one, or for --bench a virtual 120x36 xterm
 * writing to /dev/null (the same drawing, nobody watching). */
static SCREEN *open_screen(int bench, FILE **bout, FILE **bin)
{
    SCREEN *scr = NULL;
    *bout = *bin = NULL;
    if (bench) {
        *bout = fopen("/dev/null", "w");
        *bin = fopen("/dev/null", "r");
        setenv("LINES", "36", 1);
        setenv("COLUMNS", "120", 1);
        if (*bout && *bin)
            scr = newterm("xterm-256color", *bout, *bin);
        if (!scr && *bout && *bin)
            scr = newterm("vt100", *bout, *bin);
    } else {
        scr = newterm(NULL, stdout, stdin);
    }
    if (!scr)
        return NULL;
    set_term(scr);
    g_curses = 1;
    if (!bench)
        quiet_stderr();
    cbreak();
    noecho();
    nonl();
    keypad(stdscr, TRUE);
    nodelay(stdscr, TRUE);
    curs_set(0);
    set_escdelay(25);
    if (!bench) {
        mousemask(BUTTON1_CLICKED | BUTTON1_PRESSED | BUTTON1_RELEASED | BUTTON4_PRESSED |
                      REPORT_MOUSE_POSITION
#ifdef BUTTON5_PRESSED
                      | BUTTON5_PRESSED
#endif
                  ,
                  NULL);
        /* moves with a button down too (xterm's button-event tracking), for drags */
        fputs("\033[?1002h", stdout);
        fflush(stdout);
        g_drag_mode = 1;
    }
    mouseinterval(0);
    return scr;
}

/* 0 when the terminal TERM names can move the cursor (terminfo's cup), else -1 with why: a
 * dumb terminal would take keys on a blank screen and leave borders behind (issue 23.4). */
static int terminal_usable(char *err, size_t errlen)
{
    const char *term = getenv("TERM");
    int e = 0;
    TERMINAL *saved = cur_term;
    int ok = term && term[0] && setupterm(term, STDOUT_FILENO, &e) == OK;
    if (ok) {
        const char *cup = tigetstr("cup");
        ok = cup && cup != (char *)-1;
        del_curterm(cur_term);
    }
    set_curterm(saved);
    if (!ok)
        snprintf(err, errlen,
                 "the terminal (TERM=%s) cannot move the cursor, which the explorer needs; run "
                 "it in one that can (xterm, tmux, screen), or use `capsule run` for text output",
                 term && term[0] ? term : "unset");
    return ok ? 0 : -1;
}

int tui_run(const tui_config *c, tui_outcome *out, char *err, size_t errlen)
{
    memset(out, 0, sizeof *out);
    if (c->bench <= 0 && terminal_usable(err, errlen) != 0)
        return -1;
    explorer *ex = explorer_new(c, err, errlen);
    if (!ex)
        return -1;
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGHUP, &sa, NULL);
    sigaction(SIGQUIT, &sa, NULL);
    atexit(restore_terminal);

    FILE *bench_out, *bench_in;
    SCREEN *scr = open_screen(ex->view.bench, &bench_out, &bench_in);
    if (!scr) {
        snprintf(err, errlen, "cannot initialise the terminal (TERM=%s)",
                 getenv("TERM") ? getenv("TERM") : "unset");
        if (bench_out)
            fclose(bench_out);
        if (bench_in)
            fclose(bench_in);
        explorer_free(ex);
        return -1;
    }
    tui_init_colors(ex);
    tui_ui_init(&ex->view.ui, &ex->run.p);
    /* a preset made for a sweep starts on its swept parameter (b sweeps it as the preset says) */
    for (int r = 0; r < ex->view.ui.nrows && ex->jobs.ps_sweep_param >= 0; r++)
        if (ex->view.ui.rows[r].param == ex->jobs.ps_sweep_param)
            tui_ui_select(&ex->view.ui, r);
    if (c->speed >= 0)
        ex->view.ui.speed = c->speed;
    else if (ex->view.bench)
        ex->view.ui.speed = tui_speed_index(1); /* real time */
    tui_canvas_init(&ex->view.cv_plot, 1, 1);
    tui_canvas_init(&ex->view.cv_cap, 1, 1);
    tui_canvas_init(&ex->view.cv_time, 1, 1);
    ex->view.range_mode = -1;
    ex->view.time_mode = -1;
    relayout(ex);
    tui_act_reset(ex);
    if (ex->run.playps.timeline.n > 0) {
        ex->run.playing = 1;
        ex->run.play_next = 0;
        tui_msg(&ex->view.msg, 0, 6,
                "playing back %s: %zu changes to τ = %.2f (a change of yours ends it)",
                ex->run.playps.name, ex->run.playps.timeline.n,
                ex->run.playps.timeline.entries[ex->run.playps.timeline.n - 1].tau);
    }
    explorer_loop(ex, c->fps, c->bench, out);
    out->signal = g_signal;
    restore_terminal();
    delscreen(scr);
    if (bench_out)
        fclose(bench_out);
    if (bench_in)
        fclose(bench_in);
    explorer_free(ex);
    return 0;
}
