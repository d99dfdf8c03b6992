/*
 * Attractors and basins (core/attractor.c, core/basins.c), checked against what is known
 * independently: a basin cell against a plain run of the driver from that start (it ends on
 * the catalogue's orbit and moves at its speed); the mirror partner of an asymmetric
 * attractor reached by integrating the mirror image of the first's state, and travelling the
 * other way at the same speed; a self-symmetric orbit with no drift; the catalogue the same
 * whatever the thread count; its canonical order, names and mirror links on made-up orbits;
 * anisotropic friction without mirrors; a cancelled identification.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "attractor.h"
#include "basins.h"
#include "sim.h"
#include "status.h"

/* Table 2 PS2 at nu (docs/MODEL.md 6): lambda 3.6, rho 0.9, h 1, omega 1.7, mu 0.01. */
static void ps2(capsule_params *p, double nu)
{
    params_default(p);
    params_set(p, params_find("nu"), nu);
}

static void config(basins_config *c, int n, int threads, double tol)
{
    memset(c, 0, sizeof *c);
    c->x = (map_axis){params_find("theta0"), -2.5, 2.5, n};
    c->y = (map_axis){params_find("dtheta0"), -1.5, 1.5, n};
    c->threads = threads;
    analysis_config_default(&c->run);
    c->run.transient = 100;
    c->run.periods = 40;
    c->run.samples = 0;
    if (tol > 0)
        c->run.opt.tol = tol;
    attractor_config_default(&c->attr);
    c->attr.opt = c->run.opt;
}

static int find_entry(const attractor_catalogue *cat, const char *id)
{
    for (int k = 0; k < cat->n; k++)
        if (!strcmp(cat->e[k].id, id))
            return k;
    return -1;
}

static double dist_to_orbit(const attractor_orbit *o, const double y[3])
{
    double best = HUGE_VAL;
    for (int n = 0; n < o->period; n++)
        best = fmin(best, fmax(fabs(o->pts[n][0] - y[0]),
                               fmax(fabs(o->pts[n][1] - y[1]), fabs(o->pts[n][2] - y[2]))));
    return best;
}

/* A plain run of the driver from (theta0, theta'0) for `periods` periods: its state at the end
 * (reduced) and its average progression over the last `last` periods. */
static void plain_run(const capsule_params *p, double th, double dth, int periods, int last,
                      double y[3], double *avg)
{
    capsule_params q = *p;
    q.theta0 = th;
    q.dtheta0 = dth;
    sim_options o;
    sim_options_default(&o);
    sim *s = sim_new(&q, &o);
    assert_non_null(s);
    double T = params_period(&q), z[4], X0 = 0;
    for (int n = 1; n <= periods; n++) {
        assert_int_equal(sim_advance_to(s, n * T, NULL), CAP_OK);
        if (n == periods - last) {
            sim_state(s, z);
            X0 = z[2];
        }
    }
    sim_state(s, z);
    y[0] = z[0];
    y[1] = z[1];
    y[2] = z[3];
    *avg = (z[2] - X0) / last;
    sim_free(s);
}

/* nu = 1.3: the forward attractor P1+ and its mirror P1-, found from a grid of starts; a cell
 * of each reaches that orbit in a plain run from its start, at its speed. */
static void cell_against_plain_run(void **state)
{
    (void)state;
    capsule_params p;
    ps2(&p, 1.3);
    basins_config c;
    config(&c, 5, 2, 0);
    basins_result b;
    assert_int_equal(basins_run(&p, &c, &b, NULL, NULL), CAP_OK);
    assert_true(basins_by_state(&c));
    int fwd = find_entry(&b.cat, "P1+"), bwd = find_entry(&b.cat, "P1-");
    assert_true(fwd >= 0 && bwd >= 0);
    int checked[2] = {0, 0};
    for (size_t k = 0; k < 25; k++) {
        const basins_cell *cell = &b.cells[k];
        int which = cell->entry == fwd ? 0 : cell->entry == bwd ? 1 : -1;
        if (which < 0 || checked[which])
            continue;
        checked[which] = 1;
        const attractor_orbit *o = &b.cat.e[cell->entry].orbit;
        double y[3], avg;
        plain_run(&p, cell->x, cell->y, 300, 50, y, &avg);
        assert_true(dist_to_orbit(o, y) < 1e-7 * (1 + o->size));
        assert_true(fabs(avg - o->drift) < 1e-8 * fabs(o->drift));
        /* and the cell's own run moved at that speed too */
        assert_true(fabs(cell->avg_progression - o->drift) < 1e-7 * fabs(o->drift));
        assert_int_equal(cell->period, 1);
        assert_int_equal(cell->status, CAP_OK);
    }
    assert_true(checked[0] && checked[1]);
    /* the speed the issue quotes: 1.14 cm per period forward at nu = 1.3 */
    assert_true(fabs(analysis_cm_per_period(&p, b.cat.e[fwd].orbit.drift) - 1.136) < 1e-3);
    basins_result_free(&b);
}

/* The mirror image of P1+'s state half a period on, integrated from tau = 0, is a point of the
 * P1- orbit; the two travel at the same speed the other way (1e-9 relative) and are each
 * other's mirror_of. */
static void mirror_partner(void **state)
{
    (void)state;
    capsule_params p;
    ps2(&p, 0.1);
    basins_config c;
    config(&c, 6, 2, 1e-13);
    basins_result b;
    assert_int_equal(basins_run(&p, &c, &b, NULL, NULL), CAP_OK);
    int fwd = find_entry(&b.cat, "P1+"), bwd = find_entry(&b.cat, "P1-");
    assert_true(fwd >= 0 && bwd >= 0);
    const attractor_orbit *f = &b.cat.e[fwd].orbit, *g = &b.cat.e[bwd].orbit;
    assert_int_equal(b.cat.e[fwd].mirror, bwd);
    assert_int_equal(b.cat.e[bwd].mirror, fwd);
    assert_false(f->symmetric || g->symmetric);
    assert_true(f->drift > 0 && g->drift < 0);
    assert_true(fabs(f->drift + g->drift) <= 1e-9 * fabs(f->drift));
    /* independently: one period of the driver from the mirror point stays on P1- */
    capsule_params q = p;
    q.theta0 = f->mirror[0];
    q.dtheta0 = f->mirror[1];
    q.dX0 = f->mirror[2];
    double y[3], avg;
    sim_options o;
    sim_options_default(&o);
    o.tol = 1e-13;
    sim *s = sim_new(&q, &o);
    assert_non_null(s);
    assert_int_equal(sim_advance_to(s, params_period(&q), NULL), CAP_OK);
    double z[4];
    sim_state(s, z);
    sim_free(s);
    y[0] = z[0];
    y[1] = z[1];
    y[2] = z[3];
    avg = z[2];
    assert_true(dist_to_orbit(g, f->mirror) < 1e-6);
    assert_true(dist_to_orbit(g, y) < 1e-6);
    assert_true(fabs(avg + f->drift) <= 1e-9 * fabs(f->drift));
    /* the same multipliers: the mirror map conjugates the two orbits */
    assert_true(fabs(f->mod[0] - g->mod[0]) < 1e-8);
    basins_result_free(&b);
}

/* rho > 1 (single well): the run settles on an orbit that is its own mirror image, and the
 * symmetry leaves it no drift. */
static void self_symmetric(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    params_set(&p, params_find("rho"), 1.2);
    run_config rc;
    analysis_config_default(&rc);
    rc.samples = 0;
    steady_summary s;
    assert_int_equal(analysis_run(&p, &rc, NULL, &s, NULL), CAP_OK);
    attractor_config c;
    attractor_config_default(&c);
    attractor_orbit o;
    assert_int_equal(attractor_identify(&p, &c, &s, &o), CAP_OK);
    analysis_summary_free(&s);
    assert_int_equal(o.cls, ATTR_PERIODIC);
    assert_int_equal(o.newton, CAP_OK);
    assert_true(o.symmetric && o.has_mirror);
    assert_int_equal(o.direction, 0);
    assert_true(fabs(o.drift) < 1e-11);
    char k[ATTRACTOR_ID_LEN];
    assert_string_equal(attractor_kind(&o, k, sizeof k), "P1s");
    /* the mirror point is a point of the orbit itself */
    assert_true(dist_to_orbit(&o, o.mirror) < 1e-8);
    assert_true(o.stable && o.mod[0] < 1);
}

/* The catalogue and every cell are the same on 1 and 3 threads. */
static void threads_do_not_change_ids(void **state)
{
    (void)state;
    capsule_params p;
    ps2(&p, 0.1);
    basins_config c1, c3;
    config(&c1, 5, 1, 0);
    config(&c3, 5, 3, 0);
    basins_result a, b;
    assert_int_equal(basins_run(&p, &c1, &a, NULL, NULL), CAP_OK);
    assert_int_equal(basins_run(&p, &c3, &b, NULL, NULL), CAP_OK);
    assert_int_equal(a.cat.n, b.cat.n);
    assert_true(a.cat.n >= 2);
    for (int k = 0; k < a.cat.n; k++) {
        assert_string_equal(a.cat.e[k].id, b.cat.e[k].id);
        assert_int_equal(a.cat.e[k].count, b.cat.e[k].count);
        assert_int_equal(a.cat.e[k].mirror, b.cat.e[k].mirror);
        assert_memory_equal(&a.cat.e[k].orbit, &b.cat.e[k].orbit, sizeof a.cat.e[k].orbit);
    }
    assert_memory_equal(a.cells, b.cells, 25 * sizeof *a.cells);
    basins_result_free(&a);
    basins_result_free(&b);
}

/* A made-up periodic orbit. */
static attractor_orbit fake(int period, int dir, int sym, double th)
{
    attractor_orbit o;
    memset(&o, 0, sizeof o);
    o.cls = ATTR_PERIODIC;
    o.period = period;
    o.direction = dir;
    o.symmetric = sym;
    o.has_mirror = 1;
    o.drift = 0.01 * dir;
    o.size = 1;
    for (int n = 0; n < period; n++) {
        o.pts[n][0] = th + n;
        o.pts[n][1] = 0.5;
    }
    o.mirror[0] = sym ? th : -th;
    o.mirror[1] = 0.5;
    return o;
}

/* Order (period, then direction, then canonical point), ids with #2, mirror links, the other
 * classes counted, a cyclic shift recognised; by kind: grouped by period and direction. */
static void catalogue_order_and_names(void **state)
{
    (void)state;
    attractor_orbit o[8];
    o[0] = fake(2, 1, 0, 0.3);
    o[1] = fake(1, -1, 0, -0.7); /* the mirror of o[2] */
    o[2] = fake(1, 1, 0, 0.7);
    o[3] = fake(1, 1, 0, 0.2); /* a second forward P1 */
    o[4] = fake(1, 0, 1, 0.1); /* self-symmetric */
    o[5] = o[0];               /* o[0] seen from its other point: a cyclic shift */
    memcpy(o[5].pts[0], o[0].pts[1], sizeof o[5].pts[0]);
    memcpy(o[5].pts[1], o[0].pts[0], sizeof o[5].pts[1]);
    memset(&o[6], 0, sizeof o[6]);
    o[6].cls = ATTR_CHAOTIC;
    memset(&o[7], 0, sizeof o[7]);
    o[7].cls = ATTR_STOPPED;
    o[7].status = CAP_LIFTOFF;
    const attractor_orbit *ptr[9] = {&o[0], &o[1], &o[2], &o[3], &o[4], &o[5], &o[6], &o[7], NULL};
    int index[9];
    attractor_catalogue cat;
    assert_int_equal(attractor_catalogue_build(ptr, 9, 1, 1e-5, &cat, index), CAP_OK);
    assert_int_equal(cat.n, 5);
    assert_int_equal(cat.runs, 8);
    assert_int_equal(cat.chaotic, 1);
    assert_int_equal(cat.stopped, 1);
    static const char *ids[] = {"P1+", "P1+#2", "P1-", "P1s", "P2+"};
    for (int k = 0; k < 5; k++)
        assert_string_equal(cat.e[k].id, ids[k]);
    assert_true(cat.e[0].orbit.pts[0][0] == 0.2); /* the smaller theta first */
    assert_int_equal(index[0], 4);
    assert_int_equal(index[5], 4);
    assert_int_equal(cat.e[4].count, 2);
    assert_int_equal(index[1], 2);
    assert_int_equal(index[6], -1);
    assert_int_equal(index[8], -1);
    assert_int_equal(cat.e[2].mirror, 1); /* P1- <-> P1+#2 (theta 0.7) */
    assert_int_equal(cat.e[1].mirror, 2);
    assert_int_equal(cat.e[3].mirror, 3); /* self */
    assert_int_equal(cat.e[0].mirror, -1);
    attractor_catalogue_free(&cat);
    /* by kind: the two forward P1 are one entry; its mirror is the backward one */
    assert_int_equal(attractor_catalogue_build(ptr, 9, 0, 1e-5, &cat, index), CAP_OK);
    assert_int_equal(cat.n, 4);
    assert_string_equal(cat.e[0].id, "P1+");
    assert_int_equal(cat.e[0].count, 2);
    assert_int_equal(cat.e[0].mirror, 1);
    assert_int_equal(index[3], 0);
    attractor_catalogue_free(&cat);
}

/* Anisotropic friction breaks the symmetry: no mirrors, no self-symmetric orbits. */
static void anisotropic_has_no_mirror(void **state)
{
    (void)state;
    capsule_params p;
    ps2(&p, 1.3);
    p.mu_m = 0.02;
    run_config rc;
    analysis_config_default(&rc);
    rc.samples = 0;
    steady_summary s;
    assert_int_equal(analysis_run(&p, &rc, NULL, &s, NULL), CAP_OK);
    attractor_config c;
    attractor_config_default(&c);
    attractor_orbit o;
    assert_int_equal(attractor_identify(&p, &c, &s, &o), CAP_OK);
    analysis_summary_free(&s);
    assert_int_equal(o.cls, ATTR_PERIODIC);
    assert_false(o.has_mirror || o.symmetric);
    const attractor_orbit *ptr[1] = {&o};
    attractor_catalogue cat;
    assert_int_equal(attractor_catalogue_build(ptr, 1, 1, 1e-5, &cat, NULL), CAP_OK);
    assert_int_equal(cat.e[0].mirror, -1);
    attractor_catalogue_free(&cat);
}

static int always(void *user)
{
    (void)user;
    return 1;
}

/* A run that stopped keeps its status; one without a period is classed by its exponent; a
 * cancel hook stops the identification. */
static void classes_and_cancel(void **state)
{
    (void)state;
    capsule_params p;
    ps2(&p, 1.3);
    run_config rc;
    analysis_config_default(&rc);
    rc.samples = 0;
    steady_summary s;
    memset(&s, 0, sizeof s);
    s.status = CAP_LIFTOFF;
    attractor_config c;
    attractor_config_default(&c);
    attractor_orbit o;
    assert_int_equal(attractor_identify(&p, &c, &s, &o), CAP_OK);
    assert_int_equal(o.cls, ATTR_STOPPED);
    assert_string_equal(attractor_class_name(&o), "liftoff");
    /* the chaotic case of issue 11 (rho 0.542857, nu 0.113878): no period, exponent > 0 */
    params_default(&p);
    params_set(&p, params_find("rho"), 0.542857);
    params_set(&p, params_find("nu"), 0.113878);
    assert_int_equal(analysis_run(&p, &rc, NULL, &s, NULL), CAP_OK);
    assert_int_equal(s.period, 0);
    c.chaos_periods = 200;
    assert_int_equal(attractor_identify(&p, &c, &s, &o), CAP_OK);
    assert_int_equal(o.cls, ATTR_CHAOTIC);
    assert_true(o.lyapunov > ATTRACTOR_CHAOS);
    c.cancel = always;
    assert_int_equal(attractor_identify(&p, &c, &s, &o), CAP_CANCELLED);
    analysis_summary_free(&s);
}

/* The census: every cell of a parameter grid counts the attractors of its own starts, the same
 * as a basin over theta0 x dtheta0 at that cell's parameters gives. */
static void census_counts(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    basins_config c;
    basins_config_default(&c);
    c.x = (map_axis){params_find("rho"), 0.9, 1.2, 2};
    c.y = (map_axis){params_find("nu"), 0.1, 1.3, 2};
    c.threads = 2;
    c.run.transient = 100;
    c.run.periods = 30;
    c.starts = 3;
    basins_result b;
    assert_int_equal(basins_run(&p, &c, &b, NULL, NULL), CAP_OK);
    assert_int_equal(b.starts, 9);
    assert_int_equal(b.cat.runs, 36);
    for (size_t k = 0; k < 4; k++) {
        const basins_cell *cell = &b.cells[k];
        capsule_params q = p;
        params_set(&q, c.x.param, cell->x);
        params_set(&q, c.y.param, cell->y);
        basins_config d;
        basins_config_default(&d);
        d.x = (map_axis){params_find("theta0"), c.box[0], c.box[1], 3};
        d.y = (map_axis){params_find("dtheta0"), c.box[2], c.box[3], 3};
        d.threads = 1;
        d.run = c.run;
        basins_result one;
        assert_int_equal(basins_run(&q, &d, &one, NULL, NULL), CAP_OK);
        assert_int_equal(cell->coexist, one.cat.n);
        char kinds[BASINS_KINDS_LEN] = "";
        for (int e = 0; e < one.cat.n; e++) {
            strcat(kinds, e ? " " : "");
            strcat(kinds, one.cat.e[e].id);
        }
        assert_string_equal(cell->kinds, kinds);
        basins_result_free(&one);
    }
    /* rho 1.2 is single-well: one self-symmetric attractor; rho 0.9, nu 1.3 the mirror pair */
    assert_string_equal(b.cells[3].kinds, "P1s");
    assert_string_equal(b.cells[2].kinds, "P1+ P1-");
    basins_result_free(&b);
    /* a census over theta0 is refused */
    c.x.param = params_find("theta0");
    assert_int_equal(basins_run(&p, &c, &b, NULL, NULL), CAP_EINVAL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(cell_against_plain_run),
        cmocka_unit_test(mirror_partner),
        cmocka_unit_test(self_symmetric),
        cmocka_unit_test(threads_do_not_change_ids),
        cmocka_unit_test(catalogue_order_and_names),
        cmocka_unit_test(anisotropic_has_no_mirror),
        cmocka_unit_test(classes_and_cancel),
        cmocka_unit_test(census_counts),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
