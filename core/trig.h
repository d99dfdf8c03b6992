/*
 * sin and cos for the right-hand side's hot path (sim_step.c, sim.c), by angle addition from
 * the nearest point of a fixed grid x0 = k TRIG_CELL, whose sin and cos an anchor keeps:
 *
 *     sin x = sin x0 cos d + cos x0 sin d,   cos x = cos x0 cos d - sin x0 sin d,   d = x - x0,
 *
 * with sin d and cos d from their Taylor series (|d| <= TRIG_CELL / 2 = 0.4: the first omitted
 * terms are below 1e-18 of the result), a few multiply-adds instead of a libm call; libm is
 * asked only when x moves to a cell other than the last two. The grid is fixed, so the result is a
 * function of x alone, whatever was asked before: a run paused and resumed, or one that evaluates
 * more (a variational run), gets the same bits. It agrees with libm's to a few units in the last
 * place.
 */
#ifndef CAPSULE_TRIG_H
#define CAPSULE_TRIG_H

#include <math.h>

#define TRIG_CELL 0.8

typedef struct trig_cell {
    double k, x0, s0, c0; /* the cell k, x0 = k TRIG_CELL, sin x0, cos x0 */
    int valid;
} trig_cell;

/* The cell last used and the one before it (an evaluation's stages straddle a boundary). */
typedef struct trig_anchor {
    trig_cell cur, prev;
} trig_anchor;

/* sin and cos of |d| <= TRIG_CELL / 2 by their series (Horner in d^2). */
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

/* sin x and cos x through the anchor a (moved to x's cell when x is in another one). Well
 * inside the anchor's cell (1e-9 from its edges, far more than the rounding of x / TRIG_CELL)
 * the cell is known without computing it, and the result is the same. */
static inline void trig_sincos(trig_anchor *a, double x, double *s, double *c)
{
    trig_cell *e = &a->cur;
    double d = x - e->x0;
    if (!(e->valid && fabs(d) < 0.5 * TRIG_CELL - 1e-9)) {
        double k = floor(x * (1.0 / TRIG_CELL) + 0.5);
        if (!e->valid || k != e->k) {
            trig_cell t = a->prev;
            a->prev = a->cur;
            if (!t.valid || t.k != k) {
                t.k = k;
                t.x0 = k * TRIG_CELL;
                t.s0 = sin(t.x0);
                t.c0 = cos(t.x0);
                t.valid = 1;
            }
            a->cur = t;
        }
        d = x - e->x0;
    }
    double sd, cd;
    trig_near(d, &sd, &cd);
    *s = e->s0 * cd + e->c0 * sd;
    *c = e->c0 * cd - e->s0 * sd;
}

#endif
