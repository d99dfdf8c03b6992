/*
 * The parameter table and the conversions between dimensionless and dimensional parameters
 * (MODEL.md 1). Each entry is one line of the X-macro below; get and set go through a switch
 * on the entry's name so that a derived parameter writes the primary one it stands for.
 */
#include "params.h"
#include "status.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define INF HUGE_VAL
/* X(name, symbol, ascii, unit, kind, min, max, min_open, max_open, choices, help) */
#define PARAM_TABLE(X)                                                                             \
    X(rho, "ρ", "rho", "-", PK_DIMLESS, 0, INF, 0, 1, NULL, "stiffness k/(m g l)")                 \
    X(nu, "ν", "nu", "-", PK_DIMLESS, 0, INF, 0, 1, NULL, "pivot damping c/(m l^2 omega_n)")       \
    X(nu_p, "ν+", "nu+", "-", PK_DIMLESS, 0, INF, 0, 1, NULL, "pivot damping for theta' >= 0")     \
    X(nu_m, "ν-", "nu-", "-", PK_DIMLESS, 0, INF, 0, 1, NULL, "pivot damping for theta' < 0")      \
    X(h, "h", "h", "-", PK_DIMLESS, 0, INF, 0, 1, NULL, "torque amplitude A/(m g l)")              \
    X(omega, "ω", "omega", "-", PK_DIMLESS, 0, INF, 1, 1, NULL, "forcing frequency Omega/omega_n") \
    X(lambda, "λ", "lambda", "-", PK_DIMLESS, 0, INF, 1, 1, NULL, "mass ratio M/m")                \
    X(mu, "μ", "mu", "-", PK_DIMLESS, 0, INF, 0, 1, NULL, "Coulomb friction coefficient")          \
    X(mu_p, "μ+", "mu+", "-", PK_DIMLESS, 0, INF, 0, 1, NULL, "friction when sliding forward")     \
    X(mu_m, "μ-", "mu-", "-", PK_DIMLESS, 0, INF, 0, 1, NULL, "friction when sliding backward")    \
    X(k, "k", "k", "N·m/rad", PK_DIMENSIONAL, 0, INF, 0, 1, NULL, "torsion stiffness")             \
    X(c, "c", "c", "kg·m²/s", PK_DIMENSIONAL, 0, INF, 0, 1, NULL, "pivot damping coefficient")     \
    X(A, "A", "A", "N·m", PK_DIMENSIONAL, 0, INF, 0, 1, NULL, "torque amplitude")                  \
    X(Omega, "Ω", "Omega", "rad/s", PK_DIMENSIONAL, 0, INF, 1, 1, NULL, "torque frequency")        \
    X(M, "M", "M", "kg", PK_PHYSICAL, 0, INF, 1, 1, NULL, "capsule (base) mass")                   \
    X(m, "m", "m", "kg", PK_PHYSICAL, 0, INF, 1, 1, NULL, "ball mass")                             \
    X(l, "l", "l", "m", PK_PHYSICAL, 0, INF, 1, 1, NULL, "rod length")                             \
    X(g, "g", "g", "m/s²", PK_PHYSICAL, 0, INF, 1, 1, NULL, "gravity")                             \
    X(theta0, "θ₀", "theta0", "rad", PK_INITIAL, -INF, INF, 1, 1, NULL, "initial angle")           \
    X(dtheta0, "θ′₀", "dtheta0", "-", PK_INITIAL, -INF, INF, 1, 1, NULL, "initial d theta/d tau")  \
    X(X0, "X₀", "X0", "l", PK_INITIAL, -INF, INF, 1, 1, NULL, "initial position x/l")              \
    X(dX0, "X′₀", "dX0", "-", PK_INITIAL, -INF, INF, 1, 1, NULL, "initial dX/dtau")                \
    X(normal_force, "N", "N", "-", PK_CHOICE, 0, 1, 0, 0, "paper|rigid",                           \
      "normal force: paper (Eq. 4) or rigid-body (MODEL.md 2.3)")                                  \
    X(friction, "F", "F", "-", PK_CHOICE, 0, 1, 0, 0, "exact|sign",                                \
      "friction: exact stick-slip events, or the paper's Sign(0) = 0")

enum {
#define X(n, ...) P_##n,
    PARAM_TABLE(X)
#undef X
        P_COUNT
};

static const param_info table[] = {
#define X(n, sym, asc, unit, kind, lo, hi, lo_open, hi_open, ch, help)                             \
    {#n, sym, asc, unit, help, kind, lo, hi, lo_open, hi_open, ch},
    PARAM_TABLE(X)
#undef X
};

void params_default(capsule_params *p)
{
    memset(p, 0, sizeof *p);
    /* lambda as Table 1 prints it (its dimensionless equations use 3.6); m = 0.138 kg kept,
     * so M = lambda m = 0.4968 kg (the paper's M = 0.5 kg gives M/m = 3.623) */
    p->lambda = 3.6;
    p->m = 0.138;
    p->M = p->lambda * p->m;
    p->l = 0.3;
    p->g = 9.81;
    p->rho = 0.9;
    p->nu_p = p->nu_m = 0.8;
    p->h = 1.0;
    p->omega = 1.7;
    p->mu_p = p->mu_m = 0.01;
    p->theta0 = M_PI / 3.0;
    p->normal_force = NORMAL_PAPER;
    p->friction = FRICTION_EXACT;
}

size_t params_count(void)
{
    return P_COUNT;
}

const param_info *params_info(size_t i)
{
    return i < P_COUNT ? &table[i] : NULL;
}

int params_find(const char *name)
{
    for (int i = 0; i < P_COUNT; i++)
        if (strcmp(table[i].name, name) == 0)
            return i;
    return -1;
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
    double wn = params_omega_n(p), mgl = p->m * p->g * p->l;
    switch (i) {
    case P_rho:
        return p->rho;
    case P_nu:
    case P_nu_p:
        return p->nu_p;
    case P_nu_m:
        return p->nu_m;
    case P_h:
        return p->h;
    case P_omega:
        return p->omega;
    case P_lambda:
        return p->lambda;
    case P_mu:
    case P_mu_p:
        return p->mu_p;
    case P_mu_m:
        return p->mu_m;
    case P_k:
        return p->rho * mgl;
    case P_c:
        return p->nu_p * p->m * p->l * p->l * wn;
    case P_A:
        return p->h * mgl;
    case P_Omega:
        return p->omega * wn;
    case P_M:
        return p->M;
    case P_m:
        return p->m;
    case P_l:
        return p->l;
    case P_g:
        return p->g;
    case P_theta0:
        return p->theta0;
    case P_dtheta0:
        return p->dtheta0;
    case P_X0:
        return p->X0;
    case P_dX0:
        return p->dX0;
    case P_normal_force:
        return p->normal_force;
    case P_friction:
        return p->friction;
    }
    return NAN;
}

static int in_range(const param_info *e, double v)
{
    if (!isfinite(v))
        return 0;
    if (e->min_open ? !(v > e->min) : !(v >= e->min))
        return 0;
    if (e->max_open ? !(v < e->max) : !(v <= e->max))
        return 0;
    return 1;
}

int params_set(capsule_params *p, int i, double v)
{
    if (i < 0 || i >= P_COUNT || !in_range(&table[i], v))
        return CAP_EINVAL;
    double wn = params_omega_n(p), mgl = p->m * p->g * p->l;
    switch (i) {
    case P_rho:
        p->rho = v;
        break;
    case P_nu:
        p->nu_p = p->nu_m = v;
        break;
    case P_nu_p:
        p->nu_p = v;
        break;
    case P_nu_m:
        p->nu_m = v;
        break;
    case P_h:
        p->h = v;
        break;
    case P_omega:
        p->omega = v;
        break;
    case P_lambda:
        p->lambda = v;
        p->M = v * p->m;
        break;
    case P_mu:
        p->mu_p = p->mu_m = v;
        break;
    case P_mu_p:
        p->mu_p = v;
        break;
    case P_mu_m:
        p->mu_m = v;
        break;
    case P_k:
        p->rho = v / mgl;
        break;
    case P_c:
        p->nu_p = p->nu_m = v / (p->m * p->l * p->l * wn);
        break;
    case P_A:
        p->h = v / mgl;
        break;
    case P_Omega:
        p->omega = v / wn;
        break;
    case P_M:
        p->M = v;
        p->lambda = p->M / p->m;
        break;
    case P_m:
        p->m = v;
        p->lambda = p->M / p->m;
        break;
    case P_l:
        p->l = v;
        break;
    case P_g:
        p->g = v;
        break;
    case P_theta0:
        p->theta0 = v;
        break;
    case P_dtheta0:
        p->dtheta0 = v;
        break;
    case P_X0:
        p->X0 = v;
        break;
    case P_dX0:
        p->dX0 = v;
        break;
    case P_normal_force:
        if (v != 0 && v != 1)
            return CAP_EINVAL;
        p->normal_force = (int)v;
        break;
    case P_friction:
        if (v != 0 && v != 1)
            return CAP_EINVAL;
        p->friction = (int)v;
        break;
    }
    return CAP_OK;
}

static void range_text(const param_info *e, char *buf, size_t len)
{
    if (e->max == INF)
        snprintf(buf, len, "%s %g", e->min_open ? ">" : ">=", e->min);
    else
        snprintf(buf, len, "in [%g, %g]", e->min, e->max);
}

static int choice_index(const char *choices, const char *text)
{
    size_t n = strlen(text);
    int idx = 0;
    for (const char *c = choices; *c; idx++) {
        const char *bar = strchr(c, '|');
        size_t len = bar ? (size_t)(bar - c) : strlen(c);
        if (len == n && strncmp(c, text, n) == 0)
            return idx;
        if (!bar)
            break;
        c = bar + 1;
    }
    return -1;
}

int params_set_text(capsule_params *p, const char *name, const char *text, char *err, size_t errlen)
{
    int i = params_find(name);
    if (i < 0) {
        snprintf(err, errlen, "unknown parameter '%s'", name);
        return CAP_EINVAL;
    }
    const param_info *e = &table[i];
    double v;
    if (e->kind == PK_CHOICE) {
        int c = choice_index(e->choices, text);
        if (c < 0) {
            snprintf(err, errlen, "parameter '%s': '%s' is not one of %s", name, text, e->choices);
            return CAP_EINVAL;
        }
        v = c;
    } else {
        char *end = NULL;
        v = strtod(text, &end);
        if (end == text || *end != '\0') {
            snprintf(err, errlen, "parameter '%s': '%s' is not a number", name, text);
            return CAP_EINVAL;
        }
        if (!isfinite(v)) {
            snprintf(err, errlen, "parameter '%s': '%s' is not finite", name, text);
            return CAP_EINVAL;
        }
    }
    if (params_set(p, i, v) != CAP_OK) {
        char r[64];
        range_text(e, r, sizeof r);
        snprintf(err, errlen, "parameter '%s': %s is out of range (must be %s)", name, text, r);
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
    if (e->kind == PK_CHOICE) {
        const char *c = e->choices;
        for (int k = 0; k < (int)v && strchr(c, '|'); k++)
            c = strchr(c, '|') + 1;
        const char *bar = strchr(c, '|');
        int n = bar ? (int)(bar - c) : (int)strlen(c);
        snprintf(buf, len, "%.*s", n, c);
    } else {
        snprintf(buf, len, "%.17g", v);
    }
}

int params_validate(const capsule_params *p, char *err, size_t errlen)
{
    static const int primary[] = {
        P_rho, P_nu_p, P_nu_m, P_h,      P_omega,   P_lambda, P_mu_p, P_mu_m,         P_M,
        P_m,   P_l,    P_g,    P_theta0, P_dtheta0, P_X0,     P_dX0,  P_normal_force, P_friction};
    for (size_t k = 0; k < sizeof primary / sizeof primary[0]; k++) {
        const param_info *e = &table[primary[k]];
        double v = params_get(p, primary[k]);
        if (!in_range(e, v)) {
            char r[64];
            range_text(e, r, sizeof r);
            snprintf(err, errlen, "parameter '%s' = %g is out of range (must be %s)", e->name, v,
                     r);
            return CAP_EINVAL;
        }
    }
    return CAP_OK;
}
