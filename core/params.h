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
enum param_kind { PK_DIMLESS, PK_DIMENSIONAL, PK_PHYSICAL, PK_INITIAL, PK_CHOICE };

/*
 * PARAM_TABLE is the only declaration of a parameter: one line
 *   X(name, storage, default, kind, range, symbol, ascii, unit, axis title, help)
 * that generates its field of capsule_params below and its entry of the table params.c reads
 * (defaults, get and set, validation, text, presets, --help, the explorer's panel).
 *   storage  FIELD (a field of capsule_params), FIELD_SET (a field whose setter set_NAME in
 *            params.c also writes a related one), DERIVED (no field: get_NAME and set_NAME)
 *   kind     enum param_kind; a PK_CHOICE field is an int (the index of its choice), every
 *            other field a double
 *   range    PR_GE0 (>= 0), PR_GT0 (> 0), PR_BOUNDED ([-100, 100]: a typo such as 1e308 is
 *            refused and the explorer's numbers fit), PR_POSITION ([-1e6, 1e6]),
 *            PR_CHOICES("a|b") (defined in params.c, where the table's entries are made)
 *   default  of a stored parameter: Table 1 PS1 (docs/MODEL.md 6), the initial state
 *            (pi/3, 0, 0, 0); derived ones have 0 there and follow from the stored ones.
 * The fields are in the table's order; nothing depends on the struct's layout.
 */
#define PARAM_TABLE(X)                                                                             \
    X(rho, FIELD, 0.9, PK_DIMLESS, PR_GE0, "ρ", "rho", "-", "ρ = k/(m g l)",                       \
      "stiffness k/(m g l)")                                                                       \
    X(nu, DERIVED, 0, PK_DIMLESS, PR_GE0, "ν", "nu", "-", "ν = c/(m l^{2} ω_{n})",                 \
      "pivot damping c/(m l^2 omega_n)")                                                           \
    X(nu_p, FIELD, 0.8, PK_DIMLESS, PR_GE0, "ν+", "nu+", "-", "ν_{+} = c_{+}/(m l^{2} ω_{n})",     \
      "pivot damping for theta' >= 0")                                                             \
    X(nu_m, FIELD, 0.8, PK_DIMLESS, PR_GE0, "ν-", "nu-", "-", "ν_{−} = c_{−}/(m l^{2} ω_{n})",     \
      "pivot damping for theta' < 0")                                                              \
    X(h, FIELD, 1.0, PK_DIMLESS, PR_GE0, "h", "h", "-", "h = A/(m g l)",                           \
      "torque amplitude A/(m g l)")                                                                \
    X(omega, FIELD, 1.7, PK_DIMLESS, PR_GT0, "ω", "omega", "-", "ω = Ω/ω_{n}",                     \
      "forcing frequency Omega/omega_n")                                                           \
    X(lambda, FIELD_SET, 3.6, PK_DIMLESS, PR_GT0, "λ", "lambda", "-", "λ = M/m", "mass ratio M/m") \
    X(mu, DERIVED, 0, PK_DIMLESS, PR_GE0, "μ", "mu", "-", "μ", "Coulomb friction coefficient")     \
    X(mu_p, FIELD, 0.01, PK_DIMLESS, PR_GE0, "μ+", "mu+", "-", "μ_{+} (sliding forward)",          \
      "friction when sliding forward")                                                             \
    X(mu_m, FIELD, 0.01, PK_DIMLESS, PR_GE0, "μ-", "mu-", "-", "μ_{−} (sliding backward)",         \
      "friction when sliding backward")                                                            \
    X(k, DERIVED, 0, PK_DIMENSIONAL, PR_GE0, "k", "k", "N·m/rad", NULL, "torsion stiffness")       \
    X(c, DERIVED, 0, PK_DIMENSIONAL, PR_GE0, "c", "c", "kg·m²/s", NULL,                            \
      "pivot damping coefficient")                                                                 \
    X(A, DERIVED, 0, PK_DIMENSIONAL, PR_GE0, "A", "A", "N·m", NULL, "torque amplitude")            \
    X(Omega, DERIVED, 0, PK_DIMENSIONAL, PR_GT0, "Ω", "Omega", "rad/s", NULL, "torque frequency")  \
    X(M, FIELD_SET, 3.6 * 0.138, PK_PHYSICAL, PR_GT0, "M", "M", "kg", NULL, "capsule (base) mass") \
    X(m, FIELD_SET, 0.138, PK_PHYSICAL, PR_GT0, "m", "m", "kg", NULL, "ball mass")                 \
    X(l, FIELD, 0.3, PK_PHYSICAL, PR_GT0, "l", "l", "m", NULL, "rod length")                       \
    X(g, FIELD, 9.81, PK_PHYSICAL, PR_GT0, "g", "g", "m/s²", NULL, "gravity")                      \
    X(theta0, FIELD, M_PI / 3.0, PK_INITIAL, PR_BOUNDED, "θ₀", "theta0", "rad", "θ_{0} (rad)",     \
      "initial angle")                                                                             \
    X(dtheta0, FIELD, 0, PK_INITIAL, PR_BOUNDED, "θ′₀", "dtheta0", "-", "θ′_{0} (rad per unit τ)", \
      "initial d theta/d tau")                                                                     \
    X(X0, FIELD, 0, PK_INITIAL, PR_POSITION, "X₀", "X0", "l", "X_{0} = x_{0}/l",                   \
      "initial position x/l")                                                                      \
    X(dX0, FIELD, 0, PK_INITIAL, PR_BOUNDED, "X′₀", "dX0", "-", "X′_{0} (l per unit τ)",           \
      "initial dX/dtau")                                                                           \
    X(normal_force, FIELD, NORMAL_PAPER, PK_CHOICE, PR_CHOICES("paper|rigid"), "N", "N", "-",      \
      NULL, "normal force: paper (Eq. 4) or rigid-body (docs/MODEL.md 2.3)")                       \
    X(friction, FIELD, FRICTION_EXACT, PK_CHOICE, PR_CHOICES("exact|sign"), "F", "F", "-", NULL,   \
      "friction: exact stick-slip events, or the paper's Sign(0) = 0")                             \
    X(equations, FIELD, EQUATIONS_DERIVED, PK_CHOICE, PR_CHOICES("derived|eq18"), "Eq", "Eq", "-", \
      NULL,                                                                                        \
      "slip equations: derived (Eqs. 14-15, docs/MODEL.md 2.1) or eq18 (the paper's Eq. 18 as "    \
      "printed, A42 included, Sign(X'): needs friction=sign)")

#define PARAM_CTYPE_PK_DIMLESS        double
#define PARAM_CTYPE_PK_DIMENSIONAL    double
#define PARAM_CTYPE_PK_PHYSICAL       double
#define PARAM_CTYPE_PK_INITIAL        double
#define PARAM_CTYPE_PK_CHOICE         int
#define PARAM_DECL_FIELD(n, type)     type n;
#define PARAM_DECL_FIELD_SET(n, type) type n;
#define PARAM_DECL_DERIVED(n, type)

/* The stored (primary) parameters, one field per FIELD or FIELD_SET line of the table. */
typedef struct capsule_params {
#define X(n, store, def, kind, ...) PARAM_DECL_##store(n, PARAM_CTYPE_##kind)
    PARAM_TABLE(X)
#undef X
} capsule_params;

/* One entry of the parameter table (a PARAM_TABLE line, made in params.c). */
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
