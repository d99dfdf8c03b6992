/*
 * DOP853: Dormand and Prince's explicit Runge-Kutta method of order 8 with Hairer's error
 * estimators of orders 5 and 3 and a 7th-order continuous extension (Hairer, Norsett,
 * Wanner, Solving ODEs I, 2nd ed., Sect. II.10, code DOP853). Twelve stages a step; the
 * thirteenth evaluation, f at the new point, is the next step's first (FSAL) and is done by
 * the driver only for accepted steps. The dense output needs three more stages; dense_prep()
 * computes them only for the steps where an event is located or an observer looks inside.
 *
 * Stage i (1-based, as in the book) lives at w->k + (i - 1) n; stage 13 is f1 (copied in).
 * Each row of the Butcher table is stored sparsely: the method has many zero entries. Any
 * dimension n of the work area (stepper.h); components go four at a time through the stage
 * sums, each summed in the same order whatever n is, so the state's bits do not depend on
 * how many tangent components ride along.
 */
#include "stepper.h"
#include "status.h"

#define N STEPPER_MAX_DIM

typedef struct row {
    double c;
    int n;
    int j[9]; /* 1-based stage numbers */
    double a[9];
} row;

/* Rows 2..12 of the main method, then rows 14, 15, 16 of the continuous extension. */
static const row A[] = {
    {0.526001519587677318785587544488e-01, 1, {1}, {5.26001519587677318785587544488e-2}},
    {0.789002279381515978178381316732e-01,
     2,
     {1, 2},
     {1.97250569845378994544595329183e-2, 5.91751709536136983633785987549e-2}},
    {0.118350341907227396726757197510e+00,
     2,
     {1, 3},
     {2.95875854768068491816892993775e-2, 8.87627564304205475450678981324e-2}},
    {0.281649658092772603273242802490e+00,
     3,
     {1, 3, 4},
     {2.41365134159266685502369798665e-1, -8.84549479328286085344864962717e-1,
      9.24834003261792003115737966543e-1}},
    {0.333333333333333333333333333333e+00,
     3,
     {1, 4, 5},
     {3.7037037037037037037037037037e-2, 1.70828608729473871279604482173e-1,
      1.25467687566822425016691814123e-1}},
    {0.25e+00,
     4,
     {1, 4, 5, 6},
     {3.7109375e-2, 1.70252211019544039314978060272e-1, 6.02165389804559606850219397283e-2,
      -1.7578125e-2}},
    {0.307692307692307692307692307692e+00,
     5,
     {1, 4, 5, 6, 7},
     {3.70920001185047927108779319836e-2, 1.70383925712239993810214054705e-1,
      1.07262030446373284651809199168e-1, -1.53194377486244017527936158236e-2,
      8.27378916381402288758473766002e-3}},
    {0.651282051282051282051282051282e+00,
     6,
     {1, 4, 5, 6, 7, 8},
     {6.24110958716075717114429577812e-1, -3.36089262944694129406857109825e0,
      -8.68219346841726006818189891453e-1, 2.75920996994467083049415600797e1,
      2.01540675504778934086186788979e1, -4.34898841810699588477366255144e1}},
    {0.6e+00,
     7,
     {1, 4, 5, 6, 7, 8, 9},
     {4.77662536438264365890433908527e-1, -2.48811461997166764192642586468e0,
      -5.90290826836842996371446475743e-1, 2.12300514481811942347288949897e1,
      1.52792336328824235832596922938e1, -3.32882109689848629194453265587e1,
      -2.03312017085086261358222928593e-2}},
    {0.857142857142857142857142857142e+00,
     8,
     {1, 4, 5, 6, 7, 8, 9, 10},
     {-9.3714243008598732571704021658e-1, 5.18637242884406370830023853209e0,
      1.09143734899672957818500254654e0, -8.14978701074692612513997267357e0,
      -1.85200656599969598641566180701e1, 2.27394870993505042818970056734e1,
      2.49360555267965238987089396762e0, -3.0467644718982195003823669022e0}},
    {1.0,
     9,
     {1, 4, 5, 6, 7, 8, 9, 10, 11},
     {2.27331014751653820792359768449e0, -1.05344954667372501984066689879e1,
      -2.00087205822486249909675718444e0, -1.79589318631187989172765950534e1,
      2.79488845294199600508499808837e1, -2.85899827713502369474065508674e0,
      -8.87285693353062954433549289258e0, 1.23605671757943030647266201528e1,
      6.43392746015763530355970484046e-1}},
    /* continuous extension: stages 14, 15, 16 */
    {0.1e+00,
     8,
     {1, 7, 8, 9, 10, 11, 12, 13},
     {5.61675022830479523392909219681e-2, 2.53500210216624811088794765333e-1,
      -2.46239037470802489917441475441e-1, -1.24191423263816360469010140626e-1,
      1.5329179827876569731206322685e-1, 8.20105229563468988491666602057e-3,
      7.56789766054569976138603589584e-3, -8.298e-3}},
    {0.2e+00,
     8,
     {1, 6, 7, 8, 11, 12, 13, 14},
     {3.18346481635021405060768473261e-2, 2.83009096723667755288322961402e-2,
      5.35419883074385676223797384372e-2, -5.49237485713909884646569340306e-2,
      -1.08347328697249322858509316994e-4, 3.82571090835658412954920192323e-4,
      -3.40465008687404560802977114492e-4, 1.41312443674632500278074618366e-1}},
    {0.777777777777777777777777777778e+00,
     8,
     {1, 6, 7, 8, 9, 13, 14, 15},
     {-4.28896301583791923408573538692e-1, -4.69762141536116384314449447206e0,
      7.68342119606259904184240953878e0, 4.06898981839711007970213554331e0,
      3.56727187455281109270669543021e-1, -1.39902416515901462129418009734e-3,
      2.9475147891527723389556272149e0, -9.15095847217987001081870187138e0}},
};

/* Weights of the 8th-order solution (stages 1, 6..12; 2..5 are zero). */
static const double B[12] = {5.42937341165687622380535766363e-2,
                             0,
                             0,
                             0,
                             0,
                             4.45031289275240888144113950566e0,
                             1.89151789931450038304281599044e0,
                             -5.8012039600105847814672114227e0,
                             3.1116436695781989440891606237e-1,
                             -1.52160949662516078556178806805e-1,
                             2.01365400804030348374776537501e-1,
                             4.47106157277725905176885569043e-2};
/* 3rd-order estimate: sum B k - (bhh1 k1 + bhh2 k9 + bhh3 k12). */
static const double BHH1 = 0.244094488188976377952755905512e+00,
                    BHH2 = 0.733846688281611857341361741547e+00,
                    BHH3 = 0.220588235294117647058823529412e-01;
/* 5th-order estimate (stages 1, 6..12). */
static const double ER[12] = {0.1312004499419488073250102996e-01,
                              0,
                              0,
                              0,
                              0,
                              -0.1225156446376204440720569753e+01,
                              -0.4957589496572501915214079952e+00,
                              0.1664377182454986536961530415e+01,
                              -0.3503288487499736816886487290e+00,
                              0.3341791187130174790297318841e+00,
                              0.8192320648511571246570742613e-01,
                              -0.2235530786388629525884427845e-01};
/* Dense output: rows d4, d5, d6, d7 over stages 1..16 (2..5 are zero). */
static const double DC[4][16] = {
    {-0.84289382761090128651353491142e+01, 0, 0, 0, 0, 0.56671495351937776962531783590e+00,
     -0.30689499459498916912797304727e+01, 0.23846676565120698287728149680e+01,
     0.21170345824450282767155149946e+01, -0.87139158377797299206789907490e+00,
     0.22404374302607882758541771650e+01, 0.63157877876946881815570249290e+00,
     -0.88990336451333310820698117400e-01, 0.18148505520854727256656404962e+02,
     -0.91946323924783554000451984436e+01, -0.44360363875948939664310572000e+01},
    {0.10427508642579134603413151009e+02, 0, 0, 0, 0, 0.24228349177525818288430175319e+03,
     0.16520045171727028198505394887e+03, -0.37454675472269020279518312152e+03,
     -0.22113666853125306036270938578e+02, 0.77334326684722638389603898808e+01,
     -0.30674084731089398182061213626e+02, -0.93321305264302278729567221706e+01,
     0.15697238121770843886131091075e+02, -0.31139403219565177677282850411e+02,
     -0.93529243588444783865713862664e+01, 0.35816841486394083752465898540e+02},
    {0.19985053242002433820987653617e+02, 0, 0, 0, 0, -0.38703730874935176555105901742e+03,
     -0.18917813819516756882830838328e+03, 0.52780815920542364900561016686e+03,
     -0.11573902539959630126141871134e+02, 0.68812326946963000169666922661e+01,
     -0.10006050966910838403183860980e+01, 0.77771377980534432092869265740e+00,
     -0.27782057523535084065932004339e+01, -0.60196695231264120758267380846e+02,
     0.84320405506677161018159903784e+02, 0.11992291136182789328035130030e+02},
    {-0.25693933462703749003312586129e+02, 0, 0, 0, 0, -0.15418974869023643374053993627e+03,
     -0.23152937917604549567536039109e+03, 0.35763911791061412378285349910e+03,
     0.93405324183624310003907691704e+02, -0.37458323136451633156875139351e+02,
     0.10409964950896230045147246184e+03, 0.29840293426660503123344363579e+02,
     -0.43533456590011143754432175058e+02, 0.96324553959188282948394950600e+02,
     -0.39177261675615439165231486172e+02, -0.14972683625798562581422125276e+03},
};

/* yt = y + h * sum_j a_j k_j over the row's stages, j ascending: four components. */
static inline void combine4(const row *r, const double *k, int n, int i, double h, const double *y,
                            double *yt)
{
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    for (int m = 0; m < r->n; m++) {
        const double a = r->a[m], *km = k + (r->j[m] - 1) * n + i;
        s0 += a * km[0];
        s1 += a * km[1];
        s2 += a * km[2];
        s3 += a * km[3];
    }
    yt[i] = y[i] + h * s0;
    yt[i + 1] = y[i + 1] + h * s1;
    yt[i + 2] = y[i + 2] + h * s2;
    yt[i + 3] = y[i + 3] + h * s3;
}

/* The same for n components, four at a time. */
static void combine(const row *r, const double *k, double h, const double *y, double *yt, int n)
{
    int i = 0;
    for (; i + 4 <= n; i += 4)
        combine4(r, k, n, i, h, y, yt);
    for (; i < n; i++) {
        double s0 = 0.0;
        for (int m = 0; m < r->n; m++)
            s0 += r->a[m] * k[(r->j[m] - 1) * n + i];
        yt[i] = y[i] + h * s0;
    }
}

/*
 * The bodies below are expanded twice (STEPPER_FLATTEN), once with n = 4 known so that the
 * compiler unrolls the capsule state's loops over components as it did before n existed.
 */
STEPPER_FLATTEN int step_n(stepper_work *w, stepper_rhs f, void *ctx, double t, const double *y,
                           const double *f0, double h, double *y1, double *err, const int n)
{
    double *k = w->k, yt[N]; /* stage s at k + s n */
    int s, i;
    for (i = 0; i < n; i++)
        k[i] = f0[i];
    for (s = 1; s < 12; s++) {
        const row *r = &A[s - 1];
        combine(r, k, h, y, yt, n);
        int e = f(ctx, t + r->c * h, yt, k + s * n);
        w->evals++;
        if (e)
            return e;
    }
    for (i = 0; i < n; i++) {
        double b = 0.0, e5 = 0.0;
        for (s = 0; s < 12; s++) {
            b += B[s] * k[s * n + i];
            e5 += ER[s] * k[s * n + i];
        }
        y1[i] = y[i] + h * b;
        err[i] = h * e5;
        w->own.dop853.err3[i] = h * (b - BHH1 * k[i] - BHH2 * k[8 * n + i] - BHH3 * k[11 * n + i]);
    }
    stepper_keep(w, t, y, f0, h, y1, n);
    w->own.dop853.dense_ready = 0;
    return 0;
}

static int step(stepper_work *w, stepper_rhs f, void *ctx, double t, const double *y,
                const double *f0, double h, double *y1, double *err)
{
    const int n = stepper_dim(w);
    return n ? STEPPER_BY_DIM(n, step_n, w, f, ctx, t, y, f0, h, y1, err) : CAP_EINVAL;
}

STEPPER_FLATTEN int dense_prep_n(stepper_work *w, stepper_rhs f, void *ctx, const int n)
{
    double *k = w->k, yt[N];
    double h = w->dt;
    for (int i = 0; i < n; i++)
        k[12 * n + i] = w->f1[i];
    for (int s = 13; s < 16; s++) {
        const row *r = &A[s - 2];
        combine(r, k, h, w->y0, yt, n);
        int e = f(ctx, w->t0 + r->c * h, yt, k + s * n);
        w->evals++;
        if (e)
            return e;
    }
    for (int d = 0; d < 4; d++)
        for (int i = 0; i < n; i++) {
            double sum = 0.0;
            for (int s = 0; s < 16; s++)
                sum += DC[d][s] * k[s * n + i];
            w->own.dop853.dc[d * n + i] = h * sum;
        }
    w->own.dop853.dense_ready = 1;
    return 0;
}

static int dense_prep(stepper_work *w, stepper_rhs f, void *ctx)
{
    const int n = stepper_dim(w);
    return n ? STEPPER_BY_DIM(n, dense_prep_n, w, f, ctx) : CAP_EINVAL;
}

STEPPER_FLATTEN void dense_n(const stepper_work *w, double u, double *y, const int n)
{
    double u1 = 1.0 - u;
    for (int i = 0; i < n; i++) {
        const double *dc = w->own.dop853.dc + i;
        double par = dc[0] + u * (dc[n] + u1 * (dc[2 * n] + u * dc[3 * n]));
        y[i] = stepper_dense_dp(w, i, u, par);
    }
}

static void dense(const stepper_work *w, double u, double *y)
{
    const int n = stepper_dim(w);
    STEPPER_BY_DIM(n, dense_n, w, u, y);
}

static int dense_prepared(const stepper_work *w)
{
    return w->own.dop853.dense_ready;
}

static const double *err_low(const stepper_work *w)
{
    return w->own.dop853.err3;
}

const stepper_type stepper_dop853 = {
    .name = "dop853",
    .help = "Dormand-Prince 8(5,3), adaptive, 7th-order dense output (default)",
    .order = 8,
    .adaptive = 1,
    .step = step,
    .dense = dense,
    .dense_prep = dense_prep,
    .dense_prepared = dense_prepared,
    .err_low = err_low,
};
