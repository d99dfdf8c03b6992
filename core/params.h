/*
 * The model's parameters (MODEL.md 1): one transparent struct and one table that drives the
 * CLI's --set, the preset parser, the explorer's panel and --help.
 *
 * Dimensionless parameters are primary and stored; the dimensional ones (k, c, A, Omega) are
 * derived from them and the physical base (M, m, l, g) and convert both ways: setting k sets
 * rho = k/(m g l), c sets nu = c/(m l^2 omega_n), A sets h = A/(m g l), Omega sets
 * omega = Omega/omega_n, M or m sets lambda = M/m, lambda sets M = lambda m.
 */
#ifndef CAPSULE_PARAMS_H
#define CAPSULE_PARAMS_H

#include <stddef.h>

enum normal_force_model { NORMAL_PAPER = 0, NORMAL_RIGID = 1 };
enum friction_mode { FRICTION_EXACT = 0, FRICTION_SIGN = 1 };

typedef struct capsule_params {
    double rho;        /* stiffness k/(m g l) */
    double nu_p, nu_m; /* pivot damping for theta' >= 0 and theta' < 0 (paper Eq. 6) */
    double h;          /* torque amplitude A/(m g l) */
    double omega;      /* forcing frequency Omega/omega_n */
    double lambda;     /* mass ratio M/m */
    double mu_p, mu_m; /* Coulomb friction forward and backward (paper Eq. 5) */
    double M, m, l, g; /* physical base: kg, kg, m, m/s^2 */
    double theta0, dtheta0, X0, dX0; /* initial state at tau = 0 */
    int normal_force;                /* enum normal_force_model */
    int friction;                    /* enum friction_mode */
} capsule_params;

enum param_kind { PK_DIMLESS, PK_DIMENSIONAL, PK_PHYSICAL, PK_INITIAL, PK_CHOICE };

typedef struct param_info {
    const char *name;   /* key used by --set and presets */
    const char *symbol; /* UTF-8 symbol, e.g. "ρ" */
    const char *ascii;  /* ASCII symbol, e.g. "rho" */
    const char *unit;   /* unit or "-" */
    const char *help;   /* one line */
    int kind;           /* enum param_kind */
    double min, max;    /* allowed range (inclusive unless min_open/max_open) */
    int min_open, max_open;
    const char *choices; /* PK_CHOICE: "paper|rigid" */
} param_info;

/* The defaults: Table 1 PS1 (MODEL.md 6) and the initial state (pi/3, 0, 0, 0). */
void params_default(capsule_params *p);

/* Number of entries in the parameter table, and entry i. */
size_t params_count(void);
const param_info *params_info(size_t i);
/* Index of a parameter by name, or -1. */
int params_find(const char *name);

/* Current value of parameter i (choices return their index). */
double params_get(const capsule_params *p, int i);
/* Set parameter i to v; returns CAP_EINVAL (p unchanged) when v is out of range or non-finite. */
int params_set(capsule_params *p, int i, double v);
/*
 * Set a parameter from text ("0.9", "paper"). On error returns CAP_EINVAL and writes one
 * sentence naming the parameter and what was wrong into err (size errlen).
 */
int params_set_text(capsule_params *p, const char *name, const char *text, char *err,
                    size_t errlen);
/* Format parameter i's value as text that params_set_text reads back exactly (%.17g). */
void params_format(const capsule_params *p, int i, char *buf, size_t len);
/* Check every value and the derived constraints; err as above. */
int params_validate(const capsule_params *p, char *err, size_t errlen);

/* omega_n = sqrt(g/l) in rad/s; period T = 2 pi/omega in tau. */
double params_omega_n(const capsule_params *p);
double params_period(const capsule_params *p);

#endif
