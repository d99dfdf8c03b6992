/*
 * The parameter table and the conversions between dimensionless and dimensional parameters
 * (docs/MODEL.md 1). PARAM_TABLE (params.h) is the only declaration of a parameter: its name,
 * where it is stored (a field of capsule_params, generated from the same line, or a getter and
 * setter here for a derived one), default, kind, range, symbols, unit, figure axis title and
 * help. This file makes the table's entries from it; everything else (defaults, get and set,
 * validation, text input and output, the preset files, --help, the explorer's panel) reads
 * them, so a new parameter is one line of PARAM_TABLE (and a getter and setter if derived).
 */
#include "params.h"
#include "parse.h"
#include "status.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#define INF HUGE_VAL

/* The table's ranges: min, max, min_open, max_open, choices. */
#define PR_GE0        0, INF, 0, 1, NULL
#define PR_GT0        0, INF, 1, 1, NULL
#define PR_CHOICES(s) 0, 0, 0, 0, s
#define PR_BOUNDED    -100, 100, 0, 0, NULL
#define PR_POSITION   -1e6, 1e6, 0, 0, NULL

/* How a parameter is stored (the table's second column): a field, a field whose setter also
 * keeps a related field in step, or derived through a getter and a setter. */
#define STORE_FIELD(n)     offsetof(capsule_params, n), NULL, NULL
#define STORE_FIELD_SET(n) offsetof(capsule_params, n), NULL, set_##n
#define STORE_DERIVED(n)   0, get_##n, set_##n

enum {
#define X(n, ...) P_##n,
    PARAM_TABLE(X)
#undef X
        P_COUNT
};

/* The derived parameters (docs/MODEL.md 1), and the setters that keep lambda = M/m. */
static double mgl(const capsule_params *p)
{
    return p->m * p->g * p->l;
}
static double get_nu(const capsule_params *p)
{
    return p->nu_p;
}
static void set_nu(capsule_params *p, double v)
{
    p->nu_p = p->nu_m = v;
}
static double get_mu(const capsule_params *p)
{
    return p->mu_p;
}
static void set_mu(capsule_params *p, double v)
{
    p->mu_p = p->mu_m = v;
}
static double get_k(const capsule_params *p)
{
    return p->rho * mgl(p);
}
static void set_k(capsule_params *p, double v)
{
    p->rho = v / mgl(p);
}
static double get_c(const capsule_params *p)
{
    return p->nu_p * p->m * p->l * p->l * params_omega_n(p);
}
static void set_c(capsule_params *p, double v)
{
    p->nu_p = p->nu_m = v / (p->m * p->l * p->l * params_omega_n(p));
}
static double get_A(const capsule_params *p)
{
    return p->h * mgl(p);
}
static void set_A(capsule_params *p, double v)
{
    p->h = v / mgl(p);
}
static double get_Omega(const capsule_params *p)
{
    return p->omega * params_omega_n(p);
}
static void set_Omega(capsule_params *p, double v)
{
    p->omega = v / params_omega_n(p);
}
static void set_lambda(capsule_params *p, double v)
{
    p->lambda = v;
    p->M = v * p->m;
}
static void set_M(capsule_params *p, double v)
{
    p->M = v;
    p->lambda = p->M / p->m;
}
static void set_m(capsule_params *p, double v)
{
    p->m = v;
    p->lambda = p->M / p->m;
}

typedef struct entry {
    param_info info;
    size_t offset;                            /* primary: the field in capsule_params */
    double (*get)(const capsule_params *p);   /* derived: the value; NULL: read the field */
    void (*set)(capsule_params *p, double v); /* NULL: write the field */
} entry;

static const entry table[] = {
#define X(n, store, def, kind, range, sym, asc, unit, axis, help)                                  \
    {{#n, sym, asc, unit, axis, help, kind, range, def}, STORE_##store(n)},
    PARAM_TABLE(X)
#undef X
};

/* The field of a primary parameter: choices are ints, everything else doubles. */
static double field_get(const capsule_params *p, const entry *e)
{
    const char *f = (const char *)p + e->offset;
    if (e->info.kind == PK_CHOICE)
        return *(const int *)(const void *)f;
    return *(const double *)(const void *)f;
}

static void field_set(capsule_params *p, const entry *e, double v)
{
    char *f = (char *)p + e->offset;
    if (e->info.kind == PK_CHOICE)
        *(int *)(void *)f = (int)v;
    else
        *(double *)(void *)f = v;
}

void params_default(capsule_params *p)
{
    memset(p, 0, sizeof *p);
    for (size_t i = 0; i < P_COUNT; i++)
        if (!table[i].get)
            field_set(p, &table[i], table[i].info.def);
}

size_t params_count(void)
{
    return P_COUNT;
}

const param_info *params_info(size_t i)
{
    return i < P_COUNT ? &table[i].info : NULL;
}

int params_find(const char *name)
{
    for (int i = 0; i < P_COUNT; i++)
        if (strcmp(table[i].info.name, name) == 0)
            return i;
    return -1;
}

int params_is_primary(int i)
{
    return i >= 0 && i < P_COUNT && table[i].get == NULL;
}

double params_omega_n(const capsule_params *p)
{
    return sqrt(p->g / p->l);
}

double params_period(const capsule_params *p)
{
    return 2.0 * M_PI / p->omega;
}

double params_get(const capsule_params *p, int i)
{
    if (i < 0 || i >= P_COUNT)
        return NAN;
    const entry *e = &table[i];
    return e->get ? e->get(p) : field_get(p, e);
}

static int in_range(const param_info *e, double v)
{
    if (!isfinite(v))
        return 0;
    if (e->kind == PK_CHOICE)
        return v >= 0 && v == floor(v) && v < parse_choice_count(e->choices);
    if (e->min_open ? !(v > e->min) : !(v >= e->min))
        return 0;
    if (e->max_open ? !(v < e->max) : !(v <= e->max))
        return 0;
    return 1;
}

/*
 * The derived values must be usable numbers: m g l, omega_n, m l^2 omega_n, the period in
 * seconds and the dimensional k, c, A, Omega finite, and not flushed to zero (below DBL_MIN)
 * when what they scale is not zero. Otherwise a description of the first bad one goes into
 * what ("k = rho m g l = inf") and 1 is returned.
 */
static int derived_bad(const capsule_params *p, char *what, size_t len)
{
    double wn = params_omega_n(p), ml2wn = p->m * p->l * p->l * wn;
    struct {
        const char *name;
        double v, scale; /* scale: what it multiplies (0: may be 0) */
    } d[] = {
        {"m g l", mgl(p), 1},
        {"omega_n = sqrt(g/l)", wn, 1},
        {"m l^2 omega_n", ml2wn, 1},
        {"M = lambda m", p->lambda * p->m, 1},
        {"the period in seconds 2 pi/(omega omega_n)", params_period(p) / wn, 1},
        {"k = rho m g l", get_k(p), p->rho},
        {"c = nu m l^2 omega_n", get_c(p), p->nu_p},
        {"c- = nu- m l^2 omega_n", p->nu_m * ml2wn, p->nu_m},
        {"A = h m g l", get_A(p), p->h},
        {"Omega = omega omega_n", get_Omega(p), p->omega},
    };
    for (size_t k = 0; k < sizeof d / sizeof d[0]; k++) {
        int bad = !isfinite(d[k].v) || (d[k].scale != 0 && !(fabs(d[k].v) >= DBL_MIN));
        if (bad) {
            snprintf(what, len, "%s = %g (%s)", d[k].name, d[k].v,
                     isfinite(d[k].v) ? "too small to hold" : "not finite");
            return 1;
        }
    }
    return 0;
}

/* Set without checks beyond the table's range; the state may be left unusable. */
static void set_raw(capsule_params *p, int i, double v)
{
    const entry *e = &table[i];
    if (e->set)
        e->set(p, v);
    else
        field_set(p, e, v);
}

/* Set i to v on a copy and keep it only if every stored value is in range, the derived values
 * are usable (derived_bad) and a derived parameter reads back as v (to 1e-9: no overflow or
 * underflow in its conversion). what (may be NULL) says what went wrong. */
static int set_checked(capsule_params *p, int i, double v, char *what, size_t len)
{
    char tmp[160];
    if (!what) {
        what = tmp;
        len = sizeof tmp;
    }
    capsule_params q = *p;
    set_raw(&q, i, v);
    for (int k = 0; k < P_COUNT; k++)
        if (!table[k].get && !in_range(&table[k].info, field_get(&q, &table[k]))) {
            snprintf(what, len, "%s = %g (out of range)", table[k].info.name,
                     field_get(&q, &table[k]));
            return CAP_EINVAL;
        }
    if (derived_bad(&q, what, len))
        return CAP_EINVAL;
    if (table[i].get) {
        double back = table[i].get(&q);
        if (!(fabs(back - v) <= 1e-9 * fabs(v))) {
            snprintf(what, len, "%s = %g when read back (the conversion overflows or underflows)",
                     table[i].info.name, back);
            return CAP_EINVAL;
        }
    }
    *p = q;
    return CAP_OK;
}

void params_set_unchecked(capsule_params *p, int i, double v)
{
    if (i >= 0 && i < P_COUNT)
        set_raw(p, i, v);
}

int params_set(capsule_params *p, int i, double v)
{
    if (i < 0 || i >= P_COUNT || !in_range(&table[i].info, v))
        return CAP_EINVAL;
    return set_checked(p, i, v, NULL, 0);
}

unsigned long long params_writes(int i)
{
    if (i < 0 || i >= P_COUNT)
        return 0;
    if (!table[i].set)
        return 1ull << i;
    /* what the setter writes: set two different values and see which fields differ */
    capsule_params a, b;
    params_default(&a);
    params_default(&b);
    table[i].set(&a, 1.0);
    table[i].set(&b, 2.0);
    unsigned long long mask = 0;
    for (int k = 0; k < P_COUNT; k++)
        if (!table[k].get && field_get(&a, &table[k]) != field_get(&b, &table[k]))
            mask |= 1ull << k;
    return mask;
}

static void range_text(const param_info *e, char *buf, size_t len)
{
    if (e->kind == PK_CHOICE)
        snprintf(buf, len, "one of %s", e->choices);
    else if (e->max == INF)
        snprintf(buf, len, "%s %g", e->min_open ? ">" : ">=", e->min);
    else
        snprintf(buf, len, "in [%g, %g]", e->min, e->max);
}

int params_parse(int i, const char *text, double *v, char *err, size_t errlen)
{
    const param_info *e = params_info((size_t)i);
    if (!e) {
        snprintf(err, errlen, "no parameter %d", i);
        return CAP_EINVAL;
    }
    double x;
    char qb[64];
    const char *full = text;
    text = parse_quote(full, qb, sizeof qb);
    if (e->kind == PK_CHOICE) {
        int c = parse_choice(e->choices, full);
        if (c < 0) {
            snprintf(err, errlen, "parameter '%s': '%s' is not one of %s", e->name, text,
                     e->choices);
            return CAP_EINVAL;
        }
        x = c;
    } else {
        int st = parse_number(full, &x);
        if (st == PARSE_EUNDERFLOW) {
            snprintf(err, errlen, "parameter '%s': %s is refused: too small to hold (%s)", e->name,
                     text, PARSE_TINY);
            return CAP_EINVAL;
        }
        if (st != PARSE_OK) {
            snprintf(err, errlen, "parameter '%s': '%s' is not %s", e->name, text,
                     st == PARSE_ESYNTAX ? "a number" : "finite");
            return CAP_EINVAL;
        }
    }
    if (!in_range(e, x)) {
        char r[64];
        range_text(e, r, sizeof r);
        snprintf(err, errlen, "parameter '%s': %s is out of range (must be %s)", e->name, text, r);
        return CAP_EINVAL;
    }
    *v = x;
    return CAP_OK;
}

int params_set_text(capsule_params *p, const char *name, const char *text, char *err, size_t errlen)
{
    int i = params_find(name);
    char qb[64];
    if (i < 0) {
        snprintf(err, errlen, "unknown parameter '%s'", parse_quote(name, qb, sizeof qb));
        return CAP_EINVAL;
    }
    double v;
    if (params_parse(i, text, &v, err, errlen) != CAP_OK)
        return CAP_EINVAL;
    char what[160];
    if (set_checked(p, i, v, what, sizeof what) != CAP_OK) {
        snprintf(err, errlen,
                 "parameter '%s': %s is refused: with the other parameters it makes %s", name,
                 parse_quote(text, qb, sizeof qb), what);
        return CAP_EINVAL;
    }
    return CAP_OK;
}

void params_format(const capsule_params *p, int i, char *buf, size_t len)
{
    const param_info *e = params_info((size_t)i);
    if (!e) {
        snprintf(buf, len, "?");
        return;
    }
    double v = params_get(p, i);
    if (e->kind == PK_CHOICE)
        parse_choice_name(e->choices, (int)v, buf, len);
    else
        snprintf(buf, len, "%.17g", v);
}

void params_axis_label(int i, char *buf, size_t len)
{
    const param_info *e = params_info((size_t)i);
    if (!e)
        snprintf(buf, len, "?");
    else if (e->axis)
        snprintf(buf, len, "%s", e->axis);
    else if (strcmp(e->unit, "-") != 0)
        snprintf(buf, len, "%s (%s)", e->symbol, e->unit);
    else
        snprintf(buf, len, "%s", e->symbol);
}

int params_validate(const capsule_params *p, char *err, size_t errlen)
{
    for (int i = 0; i < P_COUNT; i++) {
        const entry *e = &table[i];
        if (e->get)
            continue; /* derived: follows from the stored ones */
        double v = field_get(p, e);
        if (!in_range(&e->info, v)) {
            char r[64];
            range_text(&e->info, r, sizeof r);
            snprintf(err, errlen, "parameter '%s' = %g is out of range (must be %s)", e->info.name,
                     v, r);
            return CAP_EINVAL;
        }
    }
    /* Eq. 18 as printed has Sign(X') in every term and the paper's normal force built in */
    if (p->equations == EQUATIONS_EQ18 && p->friction != FRICTION_SIGN) {
        snprintf(err, errlen,
                 "equations=eq18 is the paper's Eq. 18 as printed, with Sign(X') and no stick "
                 "phase: it needs friction=sign, not exact");
        return CAP_EINVAL;
    }
    if (p->equations == EQUATIONS_EQ18 && p->normal_force != NORMAL_PAPER) {
        snprintf(err, errlen,
                 "equations=eq18 is written with the paper's normal force (Eq. 4): it needs "
                 "normal_force=paper, not rigid");
        return CAP_EINVAL;
    }
    char what[160];
    if (derived_bad(p, what, sizeof what)) {
        snprintf(err, errlen,
                 "the parameters make %s (M = %g, m = %g, l = %g, g = %g, rho = %g, nu = %g, "
                 "h = %g, omega = %g)",
                 what, p->M, p->m, p->l, p->g, p->rho, p->nu_p, p->h, p->omega);
        return CAP_EINVAL;
    }
    return CAP_OK;
}
