/*
 * sin and cos near a point whose sin and cos are known, for the right-hand side's hot path
 * (sim.c). An anchor keeps x0, sin x0 and cos x0; for x within TRIG_REACH of it
 *
 *     sin x = sin x0 cos d + cos x0 sin d,   cos x = cos x0 cos d - sin x0 sin d,   d = x - x0,
 *
 * with sin d and cos d from their Taylor series (|d| <= 0.4: the first omitted terms are below
 * 1e-18 of the result), a few multiply-adds instead of a libm call; farther away the anchor moves
 * to x (one sin and cos from libm). The result agrees with libm's to a few units in the last place,
 * absolute, and depends only on the sequence of arguments, never on threads or timing.
 */
#ifndef CAPSULE_TRIG_H
#define CAPSULE_TRIG_H

#include <math.h>

#define TRIG_REACH 0.4

typedef struct trig_anchor {
    double x0, s0, c0;
    int valid;
} trig_anchor;

/* sin and cos of |d| <= TRIG_REACH by their series (Horner in d^2). */
static inline void trig_near(double d, double *s, double *c)
{
    double z = d * d;
    *s = d * (1.0 +
              z * (-1.0 / 6 +
                   z * (1.0 / 120 +
                        z * (-1.0 / 5040 + z * (1.0 / 362880 + z * (-1.0 / 39916800 +
                                                                    z * (1.0 / 6227020800.0)))))));
    *c = 1.0 + z * (-0.5 + z * (1.0 / 24 +
                                z * (-1.0 / 720 +
                                     z * (1.0 / 40320 + z * (-1.0 / 3628800 +
                                                             z * (1.0 / 479001600.0 +
                                                                  z * (-1.0 / 87178291200.0)))))));
}

/* sin x and cos x through the anchor a (moved to x when x is out of its reach). */
static inline void trig_sincos(trig_anchor *a, double x, double *s, double *c)
{
    double d = x - a->x0;
    if (!a->valid || !(fabs(d) <= TRIG_REACH)) {
        a->x0 = x;
        a->s0 = sin(x);
        a->c0 = cos(x);
        a->valid = 1;
        *s = a->s0;
        *c = a->c0;
        return;
    }
    double sd, cd;
    trig_near(d, &sd, &cd);
    *s = a->s0 * cd + a->c0 * sd;
    *c = a->c0 * cd - a->s0 * sd;
}

#endif
