/*
 * The one prologue of the commands that run the model (cli.h, cli_command): every such command
 * is a table of its options, its checks and its outputs, and cli_main runs the same steps for
 * each in the same order: initialise the run options, parse, the command's checks of its
 * options, the required outputs, the preset and every --set (cli_run_finish), friction=exact
 * where the command linearises, the sweep options, the command's checks of the final
 * parameters and its work estimate, and every output file's format and directory, no two
 * outputs on one file and none on the preset being read, all before any work; then the command's
 * body, under the one SIGINT/SIGTERM handling (cli_interrupted: the body stops its work and says
 * what was done, exit 128 + the signal), and the cleanup whatever happened.
 *
 * The grid axes of map, basins and the surface and basins figures (NAME:FROM:TO:N) are read by
 * one parser here too, with errors that name the option and the part that is wrong.
 */
#include "cli.h"
#include "plot.h"
#include "status.h"

#include <errno.h>
#include <math.h>
#include <string.h>
#include <sys/stat.h>

int cli_require_exact(const cli_run *r, const char *what)
{
    if (r->p.friction != FRICTION_SIGN)
        return 0;
    cli_error("%s: friction=sign (the paper's Sign(0) = 0) has no stick events and no exact "
              "linearisation; use friction=exact",
              what);
    return -1;
}

/* ".png, .svg or .pdf" for the formats in the bit set. */
static void format_list(unsigned formats, char *buf, size_t len)
{
    static const char *const ext[3] = {".png", ".svg", ".pdf"};
    int n = 0, total = 0, k;
    for (k = 0; k < 3; k++)
        total += (formats >> k) & 1u;
    buf[0] = '\0';
    for (k = 0; k < 3; k++)
        if ((formats >> k) & 1u) {
            size_t at = strlen(buf);
            snprintf(buf + at, len - at, "%s%s",
                     n == 0           ? ""
                     : n == total - 1 ? " or "
                                      : ", ",
                     ext[k]);
            n++;
        }
}

/* An output's path: its image format when it must be an image, and that it can be written. */
static int check_output(const cli_output *o, const char *path)
{
    if (o->formats) {
        char list[64];
        format_list(o->formats, list, sizeof list);
        int f = plot_format_of(path);
        const char *dot = strrchr(path, '.');
        if (f < 0 && dot && !strchr(dot, '/')) {
            cli_error("%s %s: unknown image format '%s' (use %s)", o->opt, path, dot, list);
            return -1;
        }
        if (f < 0) {
            cli_error("%s %s: no image extension (use %s)", o->opt, path, list);
            return -1;
        }
        if (!((o->formats >> f) & 1u)) {
            cli_error("%s %s: the file name must end in %s", o->opt, path, list);
            return -1;
        }
    }
    if (cli_engines.writer && fileio_check_writable(path) != 0) {
        cli_error("%s %s: cannot write there: %s", o->opt, path, fileio_strerror(errno));
        return -1;
    }
    return 0;
}

static const char *output_path(const cli_output *o, void *args)
{
    return *(const char **)(void *)((char *)args + o->offset);
}

/* A preset output: what preset_save will check, before the work. */
static int check_preset_output(const cli_command *c, const cli_output *o, const char *v, void *args)
{
    char err[4400];
    int force = *(const int *)(const void *)((const char *)args + c->force);
    if (preset_save_check(v, force, err, sizeof err) != 0) {
        cli_error("%s: %s", o->opt, err);
        return -1;
    }
    return 0;
}

/* The file an output writes (a preset output's name: the file it saves to) into buf; 0 or -1. */
static int output_file(const cli_output *o, const char *v, char *buf, size_t len)
{
    if (o->formats == CLI_PRESET)
        return preset_save_path(v, buf, len) == 0 ? 0 : -1;
    snprintf(buf, len, "%s", v);
    return 0;
}

/* Two outputs into one character device (/dev/null, a terminal) do not clash. */
static int is_device(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISCHR(st.st_mode);
}

/* With --json on a standard output that keeps what it gets (a file or a pipe, not a terminal
 * or /dev/null), an output written through it would break the JSON. */
static int json_clash(const cli_command *c, const cli_output *o, const char *path, void *args)
{
    struct stat st;
    if (!(c->flags & CLI_JSON) || !*(const int *)(const void *)((const char *)args + c->json) ||
        !cli_engines.writer || fileio_std_stream(path) != 1 || fstat(1, &st) != 0 ||
        S_ISCHR(st.st_mode))
        return 0;
    cli_error("%s %s is standard output, where --json writes: give the output its own file", o->opt,
              path);
    return -1;
}

/* No two outputs on one file, no output on the preset being read, none into the JSON on
 * standard output: 0, or -1 with the error. */
static int check_clashes(const cli_command *c, void *args, const cli_run *r)
{
    char f1[4200], f2[4200];
    const char *in = r->have_preset && r->ps.path[0] ? r->ps.path : NULL;
    for (const cli_output *o = c->outputs; o && o->opt; o++) {
        const char *v = output_path(o, args);
        if (!v || output_file(o, v, f1, sizeof f1) != 0)
            continue;
        if (json_clash(c, o, f1, args))
            return -1;
        if (in && o->formats != CLI_PRESET && fileio_same_file(f1, in)) {
            cli_error("%s %s: that is the preset being read (%s): write the output elsewhere",
                      o->opt, v, in);
            return -1;
        }
        for (const cli_output *q = o + 1; q->opt; q++) {
            const char *w = output_path(q, args);
            if (w && output_file(q, w, f2, sizeof f2) == 0 && fileio_same_file(f1, f2) &&
                !is_device(f1)) {
                cli_error("%s %s and %s %s are the same file: give each output its own", o->opt, v,
                          q->opt, w);
                return -1;
            }
        }
    }
    return 0;
}

static int steps(const cli_command *c, int argc, char **argv, void *args, cli_run *r)
{
    int rc = opt_parse(c->entry, argc, argv, args, &r->given);
    if (rc != OPT_GO)
        return rc;
    if (c->check && c->check(args))
        return EXIT_USAGE;
    for (const cli_output *o = c->outputs; o && o->opt; o++)
        if (o->required && !output_path(o, args)) {
            cli_error("%s: %s FILE is required", c->entry->name, o->opt);
            return EXIT_USAGE;
        }
    if (cli_run_finish(r))
        return EXIT_USAGE;
    if ((c->flags & CLI_EXACT) && cli_require_exact(r, c->entry->name))
        return EXIT_USAGE;
    if ((c->flags & CLI_SWEEP) && cli_sweep_check(r))
        return EXIT_USAGE;
    if (c->prepare && c->prepare(args))
        return EXIT_USAGE;
    if ((c->flags & CLI_WORK_RUN) && cli_run_work(r, 1))
        return EXIT_USAGE;
    for (const cli_output *o = c->outputs; o && o->opt; o++) {
        const char *v = output_path(o, args);
        if (v &&
            (o->formats == CLI_PRESET ? check_preset_output(c, o, v, args) : check_output(o, v)))
            return EXIT_USAGE;
    }
    if (check_clashes(c, args, r))
        return EXIT_USAGE;
    return OPT_GO;
}

int cli_start(const cli_command *c, int argc, char **argv, void *args)
{
    cli_run *r = (cli_run *)(void *)((char *)args + c->run);
    cli_run_init(r);
    r->task = c->task;
    if (c->defaults)
        c->defaults(args);
    return steps(c, argc, argv, args, r);
}

int cli_main(const cli_command *c, int argc, char **argv, void *args)
{
    int rc = cli_start(c, argc, argv, args);
    if (rc == OPT_GO) {
        cli_interrupt_begin(); /* Ctrl-C stops the work: the body says what was done */
        rc = c->body(args);
        cli_interrupt_end();
    }
    if (c->cleanup)
        c->cleanup(args);
    cli_run_free((cli_run *)(void *)((char *)args + c->run));
    return rc;
}

/* Split NAME:FROM:TO:N into its four parts (each < 64 bytes); the number of parts found. */
static int axis_parts(const char *text, char part[4][64])
{
    int n = 0;
    for (const char *p = text;; n++) {
        size_t k = strcspn(p, ":");
        if (n < 4) {
            if (k >= 64)
                return -1;
            memcpy(part[n], p, k);
            part[n][k] = '\0';
        }
        if (!p[k])
            return n + 1;
        p += k + 1;
    }
}

int cli_axis_parse(const char *opt, const char *text, map_axis *a)
{
    char part[4][64], label[96];
    int n = axis_parts(text, part);
    if (n != 4 || !part[0][0]) {
        cli_error("%s: '%s' is not NAME:FROM:TO:N (%s)", opt, text,
                  n < 0    ? "a part is too long"
                  : n != 4 ? (n < 4 ? "too few parts" : "too many parts")
                           : "no NAME");
        return -1;
    }
    int i = params_find(part[0]);
    const param_info *pi = i >= 0 ? params_info((size_t)i) : NULL;
    if (!pi || pi->kind == PK_CHOICE) {
        cli_error("%s: '%s' is not a numeric parameter (see capsule run --help)", opt, part[0]);
        return -1;
    }
    a->param = i;
    snprintf(label, sizeof label, "%s %s FROM", opt, part[0]);
    if (opt_double(label, part[1], -HUGE_VAL, 0, HUGE_VAL, &a->from))
        return -1;
    snprintf(label, sizeof label, "%s %s TO", opt, part[0]);
    if (opt_double(label, part[2], -HUGE_VAL, 0, HUGE_VAL, &a->to))
        return -1;
    snprintf(label, sizeof label, "%s %s N", opt, part[0]);
    if (opt_int(label, part[3], 1, 100000, &a->n))
        return -1;
    if (a->from == a->to && a->n > 1) {
        cli_error("%s: %s FROM and TO are both %g: its %d values would be the same", opt, part[0],
                  a->from, a->n);
        return -1;
    }
    /* the whole range must be allowed for this parameter */
    capsule_params p0;
    params_default(&p0);
    if (params_set(&p0, i, a->from) != CAP_OK || params_set(&p0, i, a->to) != CAP_OK) {
        cli_error("%s: %s range %g to %g is outside what %s allows", opt, part[0], a->from, a->to,
                  part[0]);
        return -1;
    }
    return 0;
}

int cli_axis_option(void *axis, const char *opt, const char *const *v, char *err, size_t len)
{
    (void)len;
    err[0] = '\0'; /* cli_axis_parse prints its own error */
    return cli_axis_parse(opt, v[0], axis);
}

int cli_grid_check(const char *what, unsigned given, const map_axis *x, const map_axis *y,
                   int min_n)
{
    if (!(given & CLI_GIVEN_X) || !(given & CLI_GIVEN_Y)) {
        cli_error("%s: --%s NAME:FROM:TO:N is required", what, given & CLI_GIVEN_X ? "y" : "x");
        return -1;
    }
    if (x->param == y->param) {
        cli_error("%s: --x and --y are both '%s'", what, params_info((size_t)x->param)->name);
        return -1;
    }
    if (x->n < min_n || y->n < min_n) {
        cli_error("%s: give at least %d values on each axis", what, min_n);
        return -1;
    }
    return 0;
}

int cli_grid_work(const cli_run *r, const map_axis *x, const map_axis *y, double runs,
                  double periods, double bytes)
{
    for (int k = 0; k < 4; k++) {
        capsule_params q = r->p;
        params_set(&q, x->param, k & 1 ? x->to : x->from);
        params_set(&q, y->param, k & 2 ? y->to : y->from);
        if (cli_work_check(r, &q, runs, periods * params_period(&q), bytes))
            return -1;
    }
    return 0;
}
