/*
 * The model's parameters (docs/MODEL.md 1): one transparent struct and one table that drives the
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
/* The slip equations: Eqs. 14-15 solved (docs/MODEL.md 2.1), or the paper's Eq. 18 as printed
 * (model.h, model_eq18; needs friction = sign and normal_force = paper). */
enum equations_form { EQUATIONS_DERIVED = 0, EQUATIONS_EQ18 = 1 };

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
    int equations;                   /* enum equations_form */
} capsule_params;

enum param_kind { PK_DIMLESS, PK_DIMENSIONAL, PK_PHYSICAL, PK_INITIAL, PK_CHOICE };

/* One entry of the parameter table (params.c), the only place a parameter is declared. */
typedef struct param_info {
    const char *name;   /* key used by --set and presets */
    const char *symbol; /* UTF-8 symbol, e.g. "ρ" */
    const char *ascii;  /* ASCII symbol, e.g. "rho" */
    const char *unit;   /* unit or "-" */
    const char *axis;   /* figure axis title ("ρ = k/(m g l)"); NULL: symbol and unit */
    const char *help;   /* one line */
    int kind;           /* enum param_kind */
    double min, max;    /* allowed range (inclusive unless min_open/max_open); not for choices */
    int min_open, max_open;
    const char *choices; /* PK_CHOICE: "paper|rigid"; the value is the index */
    double def;          /* primary: the default (Table 1 PS1, docs/MODEL.md 6) */
} param_info;

/* The defaults: Table 1 PS1 (docs/MODEL.md 6) and the initial state (pi/3, 0, 0, 0). */
void params_default(capsule_params *p);

/* Number of entries in the parameter table, and entry i. */
size_t params_count(void);
const param_info *params_info(size_t i);
/* Index of a parameter by name, or -1. */
int params_find(const char *name);

/* 1 if parameter i is stored in capsule_params, 0 if it is derived (nu, mu, k, c, A, Omega). */
int params_is_primary(int i);
/*
 * The primary parameters whose stored values setting parameter i determines, as a bit mask
 * over table indices (bit j = parameter j): a primary parameter itself, plus what its setter
 * also writes (M and m write lambda; lambda writes M); k writes rho, nu writes nu_p and nu_m.
 */
unsigned long long params_writes(int i);

/* Current value of parameter i (choices return their index). */
double params_get(const capsule_params *p, int i);
/* Set parameter i to v; returns CAP_EINVAL (p unchanged) when v is out of range or non-finite,
 * or when with the other parameters it makes a derived value unusable: m g l, omega_n,
 * m l^2 omega_n, the period in seconds, k, c, A or Omega not finite or flushed to zero, or a
 * dimensional value that does not read back as set (overflow or underflow in the conversion). */
int params_set(capsule_params *p, int i, double v);
/* Set parameter i to v as given, no checks: for readers that set several values and then
 * check them together with params_validate (a preset file). */
void params_set_unchecked(capsule_params *p, int i, double v);
/*
 * Read the value of parameter i from text: a number in the parameter's range, or for a choice
 * its name ("rigid"), giving its index. On error returns CAP_EINVAL and writes one sentence
 * ("parameter 'rho': '0.9x' is not a number") into err.
 */
int params_parse(int i, const char *text, double *v, char *err, size_t errlen);
/*
 * Set a parameter from text ("0.9", "paper"). On error returns CAP_EINVAL and writes one
 * sentence naming the parameter and what was wrong into err (size errlen).
 */
int params_set_text(capsule_params *p, const char *name, const char *text, char *err,
                    size_t errlen);
/* Format parameter i's value as text that params_set_text reads back exactly (%.17g). */
void params_format(const capsule_params *p, int i, char *buf, size_t len);
/* The axis title of parameter i for figures: its axis label, else "symbol (unit)" or the
 * symbol alone for a dimensionless one. */
void params_axis_label(int i, char *buf, size_t len);
/* Check every stored value against its range, the choices that need each other
 * (equations = eq18 needs friction = sign and normal_force = paper; params_set, one value at a
 * time, does not check them), and the derived values as params_set does; err as above, naming
 * the derived value and the parameters that make it. */
int params_validate(const capsule_params *p, char *err, size_t errlen);

/* omega_n = sqrt(g/l) in rad/s; period T = 2 pi/omega in tau. */
double params_omega_n(const capsule_params *p);
double params_period(const capsule_params *p);

#endif
