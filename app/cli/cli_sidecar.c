/*
 * The settings of a CSV in a sidecar beside it (cli.h, cli_sidecar): FILE.csv holds one header
 * row and the data, plain RFC 4180 that csv.DictReader, pandas.read_csv and R's read.csv take
 * as they are, and FILE.json what a reader needs to know about them: the command line, the
 * version, the method and tolerance, the transient rule and the periods, the preset and the
 * parameters, what the command adds (a map's grid) and every column with its unit.
 *
 * The units come from one table here, for the columns the commands write (a parameter's
 * column takes the parameter table's unit); a column not in it is written with unit null.
 */
#include "cli.h"

#include <errno.h>
#include <string.h>
#include <sys/stat.h>

/* The units of the columns the commands write ("1": a dimensionless number or a count). */
static const char *const units[][2] = {
    {"tau", "1 (omega_n t)"},
    {"theta", "rad"},
    {"dtheta", "rad per unit tau"},
    {"ddtheta", "rad per unit tau^2"},
    {"X", "l"},
    {"dX", "l per unit tau"},
    {"phase", "-1 sliding back, 0 stuck, 1 sliding forward"},
    {"N", "m g"},
    {"D", "m g"},
    {"F", "m g"},
    {"eq36_margin", "m g"},
    {"lemma1_margin", "m g"},
    {"direction", "up or down: the sweep's pass"},
    {"status", "ok, or what stopped the run"},
    {"avg_progression_l", "l per period"},
    {"avg_progression_cm", "cm per period"},
    {"theta_min", "rad"},
    {"theta_max", "rad"},
    {"stick_fraction", "share of the time stuck"},
    {"period", "periods of the cycle (0: none detected)"},
    {"attractor", "the attractor's id (nan: none)"},
    {"transient", "transient periods integrated"},
    {"residual", "the Poincare map's convergence residual"},
    {"max_multiplier", "1 (largest |Floquet multiplier|)"},
    {"lyapunov_max", "per unit tau"},
    {"W_in_mgl", "m g l per period"},
    {"W_damp_mgl", "m g l per period"},
    {"W_fric_mgl", "m g l per period"},
    {"energy_balance_rel", "1 (of W_in)"},
    {"W_in_J", "J per period"},
    {"power_W", "W"},
    {"cost_of_transport", "1 (inf: no travel)"},
    {"speed_per_watt_m_s_W", "(m/s) per W"},
    {"k", "the cycle point's index"},
    {"attractors", "attractors told apart among the cell's starts"},
    {"kinds", "their ids"},
    {"forward_share", "share of the cell's starts"},
    {"no_period_share", "share of the cell's starts"},
    {"stopped_share", "share of the cell's starts"},
};

static const char *unit_of(const char *col)
{
    for (size_t k = 0; k < sizeof units / sizeof units[0]; k++)
        if (!strcmp(units[k][0], col))
            return units[k][1];
    int i = params_find(col);
    const char *u = i >= 0 ? params_info((size_t)i)->unit : NULL;
    return u && !strcmp(u, "-") ? "1" : u;
}

void cli_sidecar_path(const char *csv, char *buf, size_t len)
{
    size_t n = strlen(csv);
    if (n > 4 && !strcmp(csv + n - 4, ".csv"))
        n -= 4;
    snprintf(buf, len, "%.*s.json", (int)n, csv);
}

/* "transient": the fixed count, or the converging rule's settings */
static void transient_rule(json_writer *w, const run_config *rc)
{
    if (!rc->converge || rc->transient == 0) {
        json_int(w, "transient", rc->transient);
        return;
    }
    json_object(w, "transient", JSON_INLINE);
    json_str(w, "rule", "until the Poincare map has converged to a cycle");
    json_num(w, "tol", rc->conv_tol);
    json_num(w, "coarse_tol", rc->coarse_tol > 0 ? rc->coarse_tol : rc->opt.tol);
    json_int(w, "max", rc->transient_max > 0 ? rc->transient_max : ANALYSIS_TRANSIENT_MAX);
    json_int(w, "fallback", rc->transient);
    json_bool(w, "from_cycle", rc->from_cycle);
    json_end(w);
}

void cli_sidecar_axes(json_writer *w, const map_axis *x, const map_axis *y)
{
    const map_axis *ax[2] = {x, y};
    json_object(w, "grid", JSON_INLINE);
    for (int k = 0; k < 2; k++) {
        json_object(w, k ? "y" : "x", JSON_INLINE);
        json_str(w, "param", params_info((size_t)ax[k]->param)->name);
        json_num(w, "from", ax[k]->from);
        json_num(w, "to", ax[k]->to);
        json_int(w, "n", ax[k]->n);
        json_end(w);
    }
    json_end(w);
}

int cli_sidecar(const char *csv, const cli_sidecar_info *si)
{
    struct stat st;
    if (stat(csv, &st) != 0 || !S_ISREG(st.st_mode))
        return 0; /* a FIFO, a device: no place beside it */
    char path[4200];
    cli_sidecar_path(csv, path, sizeof path);
    fileio_file af;
    if (fileio_open(&af, path) != 0) {
        cli_error("%s: cannot write its settings %s: %s", csv, path, fileio_strerror(errno));
        return -1;
    }
    const char *base = strrchr(csv, '/');
    json_writer w;
    json_begin(&w, af.f);
    json_object(&w, NULL, JSON_LINES);
    json_str(&w, "csv", base ? base + 1 : csv);
    json_array(&w, "command", JSON_INLINE);
    json_str(&w, NULL, "capsule");
    for (int k = 0; k < si->argc; k++)
        json_str(&w, NULL, si->argv[k]);
    json_end(&w);
    json_str(&w, "version", si->version);
    cli_json_method(&w, &si->r->rc);
    transient_rule(&w, &si->r->rc);
    json_int(&w, "periods", si->r->rc.periods);
    cli_json_preset_params(&w, si->r);
    if (si->more)
        si->more(&w, si->user);
    json_array(&w, "columns", JSON_LINES);
    for (const char *p = si->header; *p;) {
        char col[64];
        size_t n = strcspn(p, ",\n");
        snprintf(col, sizeof col, "%.*s", (int)(n < sizeof col ? n : sizeof col - 1), p);
        json_object(&w, NULL, JSON_INLINE);
        json_str(&w, "name", col);
        json_str(&w, "unit", unit_of(col));
        json_end(&w);
        p += n;
        if (*p == ',')
            p++;
        else
            break;
    }
    json_end(&w);
    json_end(&w);
    if (json_finish(&w) != 0) {
        fileio_abort(&af);
        cli_error("%s: the settings' JSON is malformed", path);
        return -1;
    }
    if (fileio_commit(&af) != 0) {
        cli_error("%s: write failed: %s", path, fileio_strerror(errno));
        return -1;
    }
    return 0;
}
