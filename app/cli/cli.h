/*
 * Shared command-line handling for the capsule subcommands: the run options every command
 * takes (--preset, --set, --transient, --periods, --method, --tol, --dt, --locate), the sweep
 * options, number parsing with errors that name the input, and the exit codes.
 */
#ifndef CAPSULE_CLI_H
#define CAPSULE_CLI_H

#include <stdio.h>

#include "analysis.h"
#include "basins.h"
#include "fileio.h"
#include "json.h"
#include "map.h"
#include "opt.h"
#include "params.h"
#include "preset.h"
#include "sweep.h"

enum { EXIT_OK = 0, EXIT_FAIL = 1, EXIT_USAGE = 2 };

/* Everything the run options set. */
typedef struct cli_run {
    capsule_params p;
    run_config rc;
    preset ps; /* the loaded preset (defaults when none was given) */
    int have_preset;
    /* sweep options (used by commands that sweep) */
    sweep_config sw;
    int have_sweep_param;
    /* --set assignments, applied on top of the preset by cli_run_finish() */
    char **sets;
    int nsets;
    unsigned given;    /* CLI_GIVEN_* bits: options given on the command line */
    int no_work_limit; /* --no-work-limit: run even when the work estimate is far too high */
    int task;          /* enum cli_task: which defaults cli_run_finish applies */
    int land;          /* --land: 1 yes, 0 no, -1 the task's default (run_config.land) */
} cli_run;

/*
 * The defaults a command's runs get (set r->task before cli_run_finish):
 *   CLI_TASK_TRAJ   fixed transient (100, or the preset's): figures, replay, the explorer;
 *   CLI_TASK_RUN    the transient ends when the Poincare map has converged to 10 x --tol
 *                   (run_config.converge), unless --transient N is given: run, bench;
 *   CLI_TASK_SWEEP  as CLI_TASK_RUN, at the looser default --tol CLI_SWEEP_TOL, with the way
 *                   to the attractor at CLI_SWEEP_COARSE_TOL (run_config.coarse_tol), landing
 *                   on it by Newton's method (run_config.land), and the summary of a
 *                   converged point from one cycle (from_cycle) integrated at CLI_CYCLE_TOL
 *                   times --tol: sweep, map;
 *   CLI_TASK_BASINS as CLI_TASK_SWEEP at the default --tol CLI_BASINS_TOL: basins.
 */
enum cli_task { CLI_TASK_TRAJ = 0, CLI_TASK_RUN, CLI_TASK_SWEEP, CLI_TASK_BASINS };
/* run and bench: avg_progression of Table 2 PS1 and PS2 within 1e-9 relative of tol 1e-13
 * (1.4e-10 and 5.2e-11 at nu = 0.8 and 1.3; the drivers' 1e-11 gives 1.2e-9 and 5.9e-10) */
#define CLI_RUN_TOL          5e-12
#define CLI_SWEEP_TOL        1e-10
#define CLI_SWEEP_COARSE_TOL 1e-6
#define CLI_BASINS_TOL       1e-11
/* a sweep point's one recorded cycle (and the orbit it lands on) at this times --tol: its
 * average progression within 1e-9 of a brute-force run at tol 1e-13 (scripts/bench.sh) */
#define CLI_CYCLE_TOL 1e-2

enum {
    CLI_GIVEN_METHOD = 1u << 0,
    CLI_GIVEN_TOL = 1u << 1,
    CLI_GIVEN_DT = 1u << 2,
    CLI_GIVEN_TRANSIENT = 1u << 3,
    CLI_GIVEN_PERIODS = 1u << 4,
    CLI_GIVEN_IC = 1u << 5,
    CLI_GIVEN_DIR = 1u << 6,
    CLI_GIVEN_X = 1u << 7, /* --x and --y of a grid */
    CLI_GIVEN_Y = 1u << 8
};

/* The run options (--preset, --set, --transient, --periods, --method, --tol, --dt, --locate,
 * --samples) and the sweep options (--param, --from, --to, --steps, --ic, --direction,
 * --threads) as option tables whose target is a cli_run (opt.h). */
extern const opt_spec cli_run_specs[];
extern const opt_spec cli_sweep_specs[];
/* After the run options in --help: the methods and the parameters. */
void cli_run_help_extra(FILE *f);

/* Defaults: Table 1 PS1, 100 + 100 periods, dop853 at 1e-11, threads = cores. */
void cli_run_init(cli_run *r);
void cli_run_free(cli_run *r);

/* What --preset and --set do, for callers that set the run options by value: load preset
 * NAME (a shipped name or a file) into r, or add one NAME=VALUE to the --set list (the value
 * is checked by cli_run_finish); 0, or -1 with the reason in err. */
int cli_run_preset(cli_run *r, const char *name, char *err, size_t len);
int cli_run_add_set(cli_run *r, const char *text, char *err, size_t len);

/* After parsing: check the sweep options are complete (--param, --from, --to, --steps). */
int cli_sweep_check(cli_run *r);

/*
 * After all options are parsed: apply the preset (if any), then every --set in order, and
 * check the result. Prints an error and returns -1 on failure.
 */
int cli_run_finish(cli_run *r);

/* The defaults of task for run options rc as parsed (the preset's and the command line's
 * settings applied; given: CLI_GIVEN_* bits; ps: the preset, NULL without one): what
 * cli_run_finish applies to a command's own task, and what the explorer (a CLI_TASK_TRAJ
 * command) gives its sweeps, so they run as capsule sweep would with the same options; land:
 * --land's 1 or 0, -1 for the task's default (sweeps and basins land by Newton's method). */
void cli_task_config(run_config *rc, int task, unsigned given, const preset *ps, int land);

/*
 * Refuse work that cannot finish or would take far too long: `runs` integrations of tau_span
 * each at parameters p (the worst end of a sweep or map) holding `bytes` of results. A step
 * that does not advance tau is always refused; a work estimate above WORK_LIMIT_EVALS
 * (core/work.h) or more than CLI_MEMORY_LIMIT bytes unless --no-work-limit was given. Prints
 * one line naming the cause and what to change, and returns -1; 0 when the work may start.
 */
int cli_work_check(const cli_run *r, const capsule_params *p, double runs, double tau_span,
                   double bytes);
/* cli_work_check's test with integration o, without printing: 0, or -1 with the sentence it
 * prints in msg (the explorer shows it for a value it refuses). */
int cli_work_text(const sim_options *o, int no_work_limit, const capsule_params *p, double runs,
                  double tau_span, double bytes, char *msg, size_t len);
/* The same for sweep sw from base (cli_sweep_check's: every value, both ends' cost). */
int cli_sweep_work_text(const capsule_params *base, const sweep_config *sw, int no_work_limit,
                        char *msg, size_t len);
/* cli_work_check for `runs` runs of r's transient + periods at r's parameters. */
int cli_run_work(const cli_run *r, double runs);
#define CLI_MEMORY_LIMIT (2.0 * 1024 * 1024 * 1024)
/*
 * A trajectory CSV of about `rows` rows to path, checked before the run (the CSV is streamed, so
 * it is the disk that fills, not memory): refused when it would not fit in the free space of
 * path's file system, or would be over CLI_CSV_LIMIT bytes unless --no-work-limit was given.
 * A path that is not a regular file (a FIFO, a device such as /dev/null) is not measured.
 * Prints one line naming opt and path, and returns -1; 0 when the run may start.
 */
int cli_csv_size_check(const cli_run *r, const char *opt, const char *path, double rows);
#define CLI_CSV_LIMIT     (4.0 * 1024 * 1024 * 1024)
#define CLI_CSV_ROW_BYTES 230.0 /* a row of 12 columns at 17 digits, measured */

/*
 * Long work on the command line: cli_progress_begin installs a SIGINT/SIGTERM handler that
 * only sets a flag (a second Ctrl-C kills as usual) and starts a progress line on stderr when
 * it is a terminal and the work lasts over a second; cli_progress_tau is a run_config
 * progress callback (user = the cli_progress): it prints "what: tau X of Y (Z%)" at most
 * 4 times a second and returns 1 once interrupted, which stops the run with what it has.
 */
typedef struct cli_progress {
    const char *what;
    double total; /* tau at the end, for the percentage */
    double t0;    /* start, seconds on the monotonic clock */
    double shown; /* when the line was last printed */
    int tty;
    long calls;
} cli_progress;
void cli_progress_begin(cli_progress *pg, const char *what, double total);
int cli_progress_tau(void *user, double tau);
/* The progress callback of sweeps, maps and basins (runner.h; user = the cli_progress):
 * "what: done/total  P%  S s elapsed, about L s left" at most 4 times a second once the work
 * has lasted a second, cleared at the end; 1 once interrupted, which stops the engine within a
 * step of every run in progress. */
int cli_progress_points(void *user, size_t index, size_t done, size_t total);
/* After a sweep, map or basins engine run of `what` with status st: 0 to write the results,
 * when the run succeeded or a signal stopped it (then *stopped = 128 + the signal: the exit
 * code once the finished points are written); else prints "what failed: ..." (nothing for
 * CAP_EREMOTE: the distributed backend said why) and returns the exit code (1). */
int cli_engine_verdict(const char *what, int st, int *stopped);
/* The signal (SIGINT or SIGTERM) that came since the outermost cli_progress_begin, or 0; a
 * command stopped by it exits with 128 + that signal (130 for Ctrl-C), as a shell reports a
 * killed one. */
int cli_interrupted(void);
/* Clear the progress line and restore the signal handlers. */
void cli_progress_end(cli_progress *pg);
/* The SIGINT/SIGTERM handling alone, as cli_progress_begin and _end install and restore it;
 * they nest (cli_main holds it over every command's body, a progress line inside keeps the
 * signal that came before it). cli_cancel is the cancel hook of the analyses (floquet.h,
 * lyapunov.h; user unused): 1 once interrupted. */
void cli_interrupt_begin(void);
void cli_interrupt_end(void);
int cli_cancel(void *user);
/* Take signal sig as if it had come here (a distributed run stopped by it on another process). */
void cli_interrupt(int sig);
/* Flush and close stdout at the end of a command: a write that failed on the way (a full disk,
 * a closed pipe) is reported and turns an exit code rc of 0 into 1. Returns the exit code. */
int cli_close_stdout(int rc);

/* capsule report runs its commands as children with CAPSULE_PARENT_ENV=its pid. Such a child
 * asks the kernel for SIGTERM when the report dies (Linux: PR_SET_PDEATHSIG; even a SIGKILL'd
 * report leaves no child running on), or ends at once when the report is already gone; the
 * variable is then cleared. Called first thing by main. */
#define CAPSULE_PARENT_ENV "CAPSULE_PARENT"
void cli_die_with_parent(void);

/* Print "capsule: " + message + newline on stderr. */
void cli_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* Open the output file path of option opt (fileio_open: a temporary name): 0, or -1 with
 * "OPT PATH: cannot write: why" printed. */
int cli_file_open(fileio_file *af, const char *opt, const char *path);
/* Commit it (renamed into place): 0, or -1 with "OPT PATH: write failed: why" printed. */
int cli_file_commit(fileio_file *af, const char *opt, const char *path);

/* Write a trajectory as CSV atomically (tau, states, phase, forces, Eq. 36 and Lemma 1
 * margins); error printed. */
int cli_write_trajectory_csv(const char *path, const capsule_params *p, const trajectory *t);

/*
 * Where the commands run their points (runner.h): the threads of this process unless a
 * distributed program (app/mpi/mpi_main.c, build/capsule-mpi) installs its backend before
 * running a command. A process that is not the writer computes its share and prints and writes
 * nothing: the commands skip their output (and the checks of output paths) there.
 */
typedef struct cli_engine {
    const runner_backend *backend; /* NULL: runner_threads */
    int writer;                    /* 1: this process prints and writes the files */
} cli_engine;
extern cli_engine cli_engines;

/* A trajectory CSV written as the run makes it (--csv of capsule run): open makes t a stream
 * into the file (core/traj.h traj_stream), close checks every write and puts the file in
 * place. Nothing of the trajectory is held in memory. Errors printed; 0 or -1. */
typedef struct cli_csv_stream {
    fileio_file af;
    const char *path;
    const capsule_params *p;
    int failed; /* a write failed: the run was stopped */
} cli_csv_stream;
int cli_csv_stream_open(cli_csv_stream *cs, const char *path, const capsule_params *p,
                        trajectory *t);
int cli_csv_stream_close(cli_csv_stream *cs);

/* Run r->sw with progress on stderr when it is a terminal (capsule sweep's engine); Ctrl-C
 * stops it with the values done so far (CAP_CANCELLED, the rest have done = 0). */
int cli_sweep_run(const cli_run *r, sweep_result *out);
/* Write the done points of sweep sw from parameters base as CSV atomically, one row per value
 * (what capsule sweep --csv writes): 0, or -1 with why in err ("cannot write: ...", "write
 * failed: ..."). */
int cli_sweep_csv_write(const char *path, const capsule_params *base, const sweep_config *sw,
                        const sweep_result *res, char *err, size_t errlen);
/* Write a sweep as CSV atomically, one row per value; error printed. */
int cli_write_sweep_csv(const char *path, const cli_run *r, const sweep_result *res);
/* The sweep's Poincare points in long form, atomically: one row per distinct point of each
 * value's cycle (value, direction, period, k, theta; with no period, every recorded point);
 * error printed. */
int cli_write_poincare_csv(const char *path, const cli_run *r, const sweep_result *res);

/* How the transient of run s ended: "100 transient", or with rc->converge "58 transient
 * (converged to a 1-cycle, residual 7.4e-11)" / "(not converged ...)". */
void cli_transient_text(char *buf, size_t len, const run_config *rc, const steady_summary *s);
/* How the runs of a sweep, map or basins end their transient, for a header: "100 + 100
 * periods", or "transient until converged to 1e-09 or landed on by Newton's method (else 100)
 * + 100 periods (a converged point: its cycle)". */
void cli_transient_policy(char *buf, size_t len, const run_config *rc);
/* The JSON members every command writes alike (app/cli/cli_json.c), into w (json.h): */
/* "transient": the fixed count, or with rc->converge the periods used followed by a
 * "transient_converge" object (converged, cycle, residual, tol, max, fallback, from_cycle,
 * landed, land_tries, newton_evaluations). */
void cli_json_transient(json_writer *w, const run_config *rc, const steady_summary *s);
/* "status": its name ("liftoff"), "status_message": its sentence (core/status.h). */
void cli_json_status(json_writer *w, int status);
/* "method" and "tol" of the run options. */
void cli_json_method(json_writer *w, const run_config *rc);
/* How every run of a sweep or basins was made: transient, converge, land, periods, the method
 * and tol, the parameters. */
void cli_json_engine_run(json_writer *w, const cli_run *r);
/* "preset": its name or null, "params": the parameters (json_params). */
void cli_json_preset_params(json_writer *w, const cli_run *r);
/* capsule run --json of run s with r's settings, to f (the command and libcapsule). */
void cli_run_json(FILE *f, const cli_run *r, const steady_summary *s);
/* An inline array of n multipliers, each {"re", "im", "abs"}. */
void cli_json_multipliers(json_writer *w, const char *key, const double *re, const double *im,
                          const double *mod, int n);
/* "reduced_state": ["theta", "theta'", "X'"] and "note": note. */
void cli_json_reduced(json_writer *w, const char *note);

/*
 * The prologue every command that runs the model goes through (app/cli/cli_start.c):
 * cli_start initialises the command's cli_run (at offset run in its arguments, with task),
 * calls defaults, parses the options, then check (the command's own checks of its options),
 * refuses a missing required output, applies the preset and every --set (cli_run_finish),
 * refuses friction=sign with CLI_EXACT, checks the sweep options and their work with
 * CLI_SWEEP, calls prepare (checks of the final parameters, the work estimate), checks one
 * run's work with CLI_WORK_RUN and every output's image format and directory, and refuses two
 * outputs on one file and an output on the preset being read (a CLI_PRESET output may replace
 * it with --force, as any file it would replace), and with CLI_JSON an output on standard
 * output when --json writes there and it keeps what it gets (a file or pipe). It returns
 * OPT_GO when the work may start, else the exit code (0 after --help, 2 for bad input); the
 * caller frees the cli_run in either case. cli_main is cli_start, then body when it may run
 * (with SIGINT and SIGTERM caught: cli_interrupt_begin), then cleanup and cli_run_free whatever
 * happened; it returns the exit code. A hook returns 0, or -1 with the error printed (exit 2);
 * body returns the exit code (128 + the signal when one stopped its work).
 */
enum { CLI_EXACT = 1u << 0, CLI_SWEEP = 1u << 1, CLI_WORK_RUN = 1u << 2, CLI_JSON = 1u << 3 };
/* The image formats an output takes (bits of enum plot_format); 0: any file. CLI_PRESET: a
 * preset name or file (--save-preset), checked by preset_save_check with the command's --force
 * and compared with the other outputs by the file it saves to. */
#define CLI_PNG    1u
#define CLI_IMAGE  7u
#define CLI_PRESET 0x100u
typedef struct cli_output {
    const char *opt; /* "--csv", "-o" */
    size_t offset;   /* of its path (const char *, NULL when not given) in the arguments */
    unsigned formats;
    int required;
} cli_output;
typedef struct cli_command {
    const cmd_entry *entry;
    size_t run; /* offset of the cli_run in the arguments */
    int task;   /* enum cli_task */
    unsigned flags;
    void (*defaults)(void *args); /* after cli_run_init, before parsing (may be NULL) */
    int (*check)(void *args);
    int (*prepare)(void *args);
    int (*body)(void *args);
    void (*cleanup)(void *args);
    const cli_output *outputs; /* ends with opt NULL; may be NULL */
    size_t force;              /* offset of the --force flag (int) of a CLI_PRESET output */
    size_t json;               /* with CLI_JSON: offset of the --json flag (int) */
} cli_command;
int cli_start(const cli_command *c, int argc, char **argv, void *args);
int cli_main(const cli_command *c, int argc, char **argv, void *args);
/* "WHAT: friction=sign (...) has no stick events ...; use friction=exact" and -1 when r's
 * friction is sign; else 0. */
int cli_require_exact(const cli_run *r, const char *what);

/*
 * A grid axis NAME:FROM:TO:N (map, basins, the surface and basins figures): a numeric
 * parameter, two finite ends that its range allows, and 1 to 100000 values, the ends different
 * when N > 1. 0, or -1 with one line naming the option and the part that is wrong.
 */
int cli_axis_parse(const char *opt, const char *text, map_axis *a);
/* The same, taking NAME:FROM:TO:N:log too (FROM, TO > 0): *spacing is the enum sweep_spacing. */
int cli_axis_parse_spaced(const char *opt, const char *text, map_axis *a, int *spacing);
/* The axis as an option (OPT_CALL at the map_axis's offset, with a CLI_GIVEN bit). */
int cli_axis_option(void *axis, const char *opt, const char *const *v, char *err, size_t len);
#define CLI_AXIS_SPEC(opt, off, bit, text)                                                         \
    {                                                                                              \
        .name = opt, .type = OPT_CALL, .fn = cli_axis_option, .nvalues = 1,                        \
        .arg = "NAME:FROM:TO:N", .offset = off, .given = bit, .help = text                         \
    }
/* --threads N of the parallel engines (sweep, map, basins), into the int at off. */
#define CLI_THREADS_SPEC(off)                                                                      \
    {                                                                                              \
        .name = "threads", .type = OPT_INT, .arg = "N", .offset = off, .lo = 1, .hi = 1024,        \
        .help = "worker threads (default: all cores); results do not\ndepend on it"                \
    }
/* The two axes of a grid: both given (CLI_GIVEN_X, CLI_GIVEN_Y in given), of different
 * parameters, at least min_n values each; 0, or -1 with "what: ..." printed. */
int cli_grid_check(const char *what, unsigned given, const map_axis *x, const map_axis *y,
                   int min_n);
/* cli_work_check of `runs` runs of `periods` periods each, at every corner of the grid. */
int cli_grid_work(const cli_run *r, const map_axis *x, const map_axis *y, double runs,
                  double periods, double bytes);

/*
 * The settings of a CSV beside it (app/cli/cli_sidecar.c): FILE.csv (or FILE) gets FILE.json
 * with the command line, the version, the method, tol, transient rule, periods, preset and
 * parameters, what more() adds, and every column of the header row with its unit. Nothing for
 * a CSV that is not a regular file (a FIFO, /dev/null). 0, or -1 with the error printed.
 */
typedef struct cli_sidecar_info {
    int argc;
    char **argv; /* the command's arguments, argv[0] its name */
    const char *version;
    const cli_run *r;
    const char *header; /* the CSV's header row */
    void (*more)(json_writer *w, const void *user);
    const void *user;
} cli_sidecar_info;
int cli_sidecar(const char *csv, const cli_sidecar_info *si);
/* FILE.csv's sidecar FILE.json (FILE: FILE.json). */
void cli_sidecar_path(const char *csv, char *buf, size_t len);
/* "grid": {"x": {"param", "from", "to", "n"}, "y": ...}, for a more() of map and basins. */
void cli_sidecar_axes(json_writer *w, const map_axis *x, const map_axis *y);

/* Number of online processors (>= 1). */
int cli_cores(void);

#endif
