/* The registry of steppers, the work area's set-up, and the cubic Hermite dense output used by
 * those without their own continuous extension. */
#include "stepper.h"
#include "status.h"

#include <string.h>

static const stepper_type *const registry[] = {&stepper_dop853, &stepper_dopri5, &stepper_rk4,
                                               &stepper_euler_cromer};

size_t stepper_count(void)
{
    return sizeof registry / sizeof registry[0];
}

const stepper_type *stepper_at(size_t i)
{
    return i < stepper_count() ? registry[i] : NULL;
}

const stepper_type *stepper_find(const char *name)
{
    for (size_t i = 0; i < stepper_count(); i++)
        if (strcmp(registry[i]->name, name) == 0)
            return registry[i];
    return NULL;
}

int stepper_work_init(stepper_work *w, int n)
{
    memset(w, 0, sizeof *w);
    if (n < 1 || n > STEPPER_MAX_DIM) {
        w->n = STEPPER_DIM;
        return CAP_EINVAL;
    }
    w->n = n;
    return CAP_OK;
}

STEPPER_FLATTEN void hermite_n(const stepper_work *w, double u, double *y, const int n)
{
    double u2 = u * u, u3 = u2 * u;
    double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
    for (int i = 0; i < n; i++)
        y[i] = h00 * w->y0[i] + h10 * w->dt * w->f0[i] + h01 * w->y1[i] + h11 * w->dt * w->f1[i];
}

void stepper_hermite(const stepper_work *w, double u, double *y)
{
    const int n = stepper_dim(w);
    STEPPER_BY_DIM(n, hermite_n, w, u, y);
}
