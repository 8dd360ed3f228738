"""The DOP853 integrator in C: SciPy's ``solve_ivp(method="DOP853")``, step for step.

:data:`SOURCE` is C99 text that :mod:`lagrange_cli.compiled` appends to a system's generated
right-hand side ``lg_model_rhs``. ``lg_integrate`` is an embedded Runge–Kutta method of order 8
with error estimators of orders 5 and 3 (Hairer, Nørsett & Wanner, *Solving Ordinary
Differential Equations I*, sec. II.10; Dormand & Prince 1980), written after SciPy's
``scipy/integrate/_ivp/rk.py``: the same coefficients (``dop853_coefficients.py``), initial step
(``select_initial_step``), error norm, step-size controller (safety 0.9, factors 0.2 to 10) and
7th-order dense output, evaluated at the requested sample times as they are passed. The
results agree with SciPy's to rounding, usually with the same number of steps. Only SciPy's
import (about 0.6 s) and its per-step Python overhead are saved.

``int lg_integrate(params, y0, n_grid, grid, rtol, atol, out, counts, t_fail)`` writes the state
at each ``grid[k]`` (``grid[0]`` the start time, increasing) into ``out[k * N_STATE ...]``,
``counts[0]`` the accepted steps and ``counts[1]`` the right-hand-side evaluations, and returns
0, ``-1`` where the mass matrix became singular, ``-3`` where the step size fell below the
spacing of floating-point numbers (``*t_fail`` the time reached).
"""

COEFFICIENTS = """\
static const double lg_A[256] = {
    0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    0.05260015195876773, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    0.0, 0.0197250569845379, 0.0591751709536137, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    0.0, 0.0, 0.0, 0.0, 0.02958758547680685, 0.0, 0.08876275643042054, 0.0, 0.0, 0.0, 0.0, 0.0,
    0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.2413651341592667, 0.0, -0.8845494793282861,
    0.924834003261792, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    0.037037037037037035, 0.0, 0.0, 0.17082860872947386, 0.12546768756682242, 0.0, 0.0, 0.0, 0.0,
    0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.037109375, 0.0, 0.0, 0.17025221101954405,
    0.06021653898045596, -0.017578125, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    0.03709200011850479, 0.0, 0.0, 0.17038392571223998, 0.10726203044637328,
    -0.015319437748624402, 0.008273789163814023, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    0.6241109587160757, 0.0, 0.0, -3.3608926294469414, -0.868219346841726, 27.59209969944671,
    20.154067550477894, -43.48988418106996, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    0.47766253643826434, 0.0, 0.0, -2.4881146199716677, -0.590290826836843, 21.230051448181193,
    15.279233632882423, -33.28821096898486, -0.020331201708508627, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    0.0, -0.9371424300859873, 0.0, 0.0, 5.186372428844064, 1.0914373489967295, -8.149787010746927,
    -18.52006565999696, 22.739487099350505, 2.4936055526796523, -3.0467644718982196, 0.0, 0.0,
    0.0, 0.0, 0.0, 0.0, 2.273310147516538, 0.0, 0.0, -10.53449546673725, -2.0008720582248625,
    -17.9589318631188, 27.94888452941996, -2.8589982771350235, -8.87285693353063,
    12.360567175794303, 0.6433927460157636, 0.0, 0.0, 0.0, 0.0, 0.0, 0.054293734116568765, 0.0,
    0.0, 0.0, 0.0, 4.450312892752409, 1.8915178993145003, -5.801203960010585, 0.3111643669578199,
    -0.1521609496625161, 0.20136540080403034, 0.04471061572777259, 0.0, 0.0, 0.0, 0.0,
    0.056167502283047954, 0.0, 0.0, 0.0, 0.0, 0.0, 0.25350021021662483, -0.2462390374708025,
    -0.12419142326381637, 0.15329179827876568, 0.00820105229563469, 0.007567897660545699,
    -0.008298, 0.0, 0.0, 0.0, 0.03183464816350214, 0.0, 0.0, 0.0, 0.0, 0.028300909672366776,
    0.053541988307438566, -0.05492374857139099, 0.0, 0.0, -0.00010834732869724932,
    0.0003825710908356584, -0.00034046500868740456, 0.1413124436746325, 0.0, 0.0,
    -0.42889630158379194, 0.0, 0.0, 0.0, 0.0, -4.697621415361164, 7.683421196062599,
    4.06898981839711, 0.3567271874552811, 0.0, 0.0, 0.0, -0.0013990241651590145,
    2.9475147891527724, -9.15095847217987, 0.0
};
static const double lg_B[12] = {
    0.054293734116568765, 0.0, 0.0, 0.0, 0.0, 4.450312892752409, 1.8915178993145003,
    -5.801203960010585, 0.3111643669578199, -0.1521609496625161, 0.20136540080403034,
    0.04471061572777259
};
static const double lg_C[16] = {
    0.0, 0.05260015195876773, 0.0789002279381516, 0.1183503419072274, 0.2816496580927726,
    0.3333333333333333, 0.25, 0.3076923076923077, 0.6512820512820513, 0.6, 0.8571428571428571,
    1.0, 1.0, 0.1, 0.2, 0.7777777777777778
};
static const double lg_E3[13] = {
    -0.18980075407240762, 0.0, 0.0, 0.0, 0.0, 4.450312892752409, 1.8915178993145003,
    -5.801203960010585, -0.4226823213237919, -0.1521609496625161, 0.20136540080403034,
    0.02265179219836082, 0.0
};
static const double lg_E5[13] = {
    0.01312004499419488, 0.0, 0.0, 0.0, 0.0, -1.2251564463762044, -0.4957589496572502,
    1.6643771824549864, -0.35032884874997366, 0.3341791187130175, 0.08192320648511571,
    -0.022355307863886294, 0.0
};
static const double lg_D[64] = {
    -8.428938276109013, 0.0, 0.0, 0.0, 0.0, 0.5667149535193777, -3.0689499459498917,
    2.38466765651207, 2.117034582445028, -0.871391583777973, 2.2404374302607883,
    0.6315787787694688, -0.08899033645133331, 18.148505520854727, -9.194632392478356,
    -4.436036387594894, 10.427508642579134, 0.0, 0.0, 0.0, 0.0, 242.28349177525817,
    165.20045171727028, -374.5467547226902, -22.113666853125306, 7.733432668472264,
    -30.674084731089398, -9.332130526430229, 15.697238121770845, -31.139403219565178,
    -9.35292435884448, 35.81684148639408, 19.985053242002433, 0.0, 0.0, 0.0, 0.0,
    -387.0373087493518, -189.17813819516758, 527.8081592054236, -11.57390253995963,
    6.8812326946963, -1.0006050966910838, 0.7777137798053443, -2.778205752353508,
    -60.19669523126412, 84.32040550667716, 11.99229113618279, -25.69393346270375, 0.0, 0.0, 0.0,
    0.0, -154.18974869023643, -231.5293791760455, 357.6391179106141, 93.40532418362432,
    -37.45832313645163, 104.0996495089623, 29.8402934266605, -43.53345659001114,
    96.32455395918828, -39.17726167561544, -149.72683625798564
};
"""

INTEGRATOR = """\
#define LG_NS 12  /* stages of the step; stage 12 is f at the new point */
#define LG_NSE 16 /* with the three extra stages of the dense output */

static double lg_rms(int n, const double *v)
{
    double s = 0.0;
    for (int i = 0; i < n; i++)
        s += v[i] * v[i];
    return sqrt(s / n);
}

int lg_integrate(const double *params, const double *y0, int n_grid, const double *grid,
                 double rtol, double atol, double *out, long *counts, double *t_fail)
{
    enum { N = LG_MODEL_N_STATE };
    double K[LG_NSE][N], y[N], y_new[N], f[N], f_new[N], w[N], scale[N], F[7][N];
    long nfev = 0, steps = 0;
    double t = grid[0], t_bound = grid[n_grid - 1];
    int g = 0;
#define LG_RHS(tt, yy, ff) \\
    do { \\
        nfev++; \\
        if (lg_model_rhs((tt), (yy), params, (ff)) != 0) { \\
            counts[0] = steps; counts[1] = nfev; *t_fail = t; \\
            return -1; \\
        } \\
    } while (0)
    for (int i = 0; i < N; i++)
        y[i] = y0[i];
    LG_RHS(t, y, f);
    /* the initial step: SciPy's select_initial_step with the error estimator's order 7 */
    double interval = fabs(t_bound - t);
    for (int i = 0; i < N; i++)
        scale[i] = atol + fabs(y[i]) * rtol;
    for (int i = 0; i < N; i++)
        w[i] = y[i] / scale[i];
    double d0 = lg_rms(N, w);
    for (int i = 0; i < N; i++)
        w[i] = f[i] / scale[i];
    double d1 = lg_rms(N, w);
    double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    if (h0 > interval)
        h0 = interval;
    for (int i = 0; i < N; i++)
        w[i] = y[i] + h0 * f[i];
    LG_RHS(t + h0, w, f_new);
    for (int i = 0; i < N; i++)
        w[i] = (f_new[i] - f[i]) / scale[i];
    double d2 = lg_rms(N, w) / h0;
    double h1 = (d1 <= 1e-15 && d2 <= 1e-15) ? fmax(1e-6, h0 * 1e-3)
                                             : pow(0.01 / fmax(d1, d2), 1.0 / 8.0);
    double h_abs = fmin(fmin(100 * h0, h1), interval);
    const double exponent = -1.0 / 8.0;
    while (t < t_bound) {
        double min_step = 10 * fabs(nextafter(t, INFINITY) - t);
        if (h_abs < min_step)
            h_abs = min_step;
        int rejected = 0;
        double h, t_new;
        for (;;) {
            if (h_abs < min_step) {
                counts[0] = steps; counts[1] = nfev; *t_fail = t;
                return -3;
            }
            t_new = t + h_abs;
            if (t_new > t_bound)
                t_new = t_bound;
            h = t_new - t;
            h_abs = fabs(h);
            for (int i = 0; i < N; i++)
                K[0][i] = f[i];
            for (int s = 1; s < LG_NS; s++) {
                for (int i = 0; i < N; i++) {
                    double dy = 0.0;
                    for (int j = 0; j < s; j++)
                        dy += K[j][i] * lg_A[s * LG_NSE + j];
                    w[i] = y[i] + dy * h;
                }
                LG_RHS(t + lg_C[s] * h, w, K[s]);
            }
            for (int i = 0; i < N; i++) {
                double dy = 0.0;
                for (int j = 0; j < LG_NS; j++)
                    dy += K[j][i] * lg_B[j];
                y_new[i] = y[i] + h * dy;
            }
            LG_RHS(t + h, y_new, f_new);
            for (int i = 0; i < N; i++)
                K[LG_NS][i] = f_new[i];
            double e5 = 0.0, e3 = 0.0;
            for (int i = 0; i < N; i++) {
                double s = atol + fmax(fabs(y[i]), fabs(y_new[i])) * rtol;
                double a5 = 0.0, a3 = 0.0;
                for (int j = 0; j <= LG_NS; j++) {
                    a5 += K[j][i] * lg_E5[j];
                    a3 += K[j][i] * lg_E3[j];
                }
                e5 += (a5 / s) * (a5 / s);
                e3 += (a3 / s) * (a3 / s);
            }
            double error_norm = 0.0;
            if (!(e5 == 0.0 && e3 == 0.0))
                error_norm = h_abs * e5 / sqrt((e5 + 0.01 * e3) * N);
            if (error_norm < 1) {
                double factor = error_norm == 0 ? 10.0
                                                : fmin(10.0, 0.9 * pow(error_norm, exponent));
                if (rejected && factor > 1)
                    factor = 1;
                h_abs *= factor;
                break;
            }
            double shrink = 0.9 * pow(error_norm, exponent);
            h_abs *= shrink > 0.2 ? shrink : 0.2; /* a NaN error shrinks by 0.2, as in SciPy */
            rejected = 1;
        }
        steps++;
        int last = t_new >= t_bound;
        if (g < n_grid && (grid[g] <= t_new || last)) {
            /* dense output over [t, t_new]: three more stages, then the interpolant */
            for (int s = LG_NS + 1; s < LG_NSE; s++) {
                for (int i = 0; i < N; i++) {
                    double dy = 0.0;
                    for (int j = 0; j < s; j++)
                        dy += K[j][i] * lg_A[s * LG_NSE + j];
                    w[i] = y[i] + dy * h;
                }
                LG_RHS(t + lg_C[s] * h, w, K[s]);
            }
            for (int i = 0; i < N; i++) {
                double delta = y_new[i] - y[i];
                F[0][i] = delta;
                F[1][i] = h * f[i] - delta;
                F[2][i] = 2 * delta - h * (f_new[i] + f[i]);
                for (int r = 0; r < 4; r++) {
                    double d = 0.0;
                    for (int j = 0; j < LG_NSE; j++)
                        d += lg_D[r * LG_NSE + j] * K[j][i];
                    F[3 + r][i] = h * d;
                }
            }
            while (g < n_grid && (grid[g] <= t_new || last)) {
                double x = (grid[g] - t) / h;
                for (int i = 0; i < N; i++) {
                    double v = 0.0;
                    for (int r = 6; r >= 0; r--) {
                        v += F[r][i];
                        v *= ((6 - r) % 2 == 0) ? x : 1 - x;
                    }
                    out[(long)g * N + i] = v + y[i];
                }
                g++;
            }
        }
        t = t_new;
        for (int i = 0; i < N; i++) {
            y[i] = y_new[i];
            f[i] = f_new[i];
        }
    }
#undef LG_RHS
    counts[0] = steps;
    counts[1] = nfev;
    *t_fail = t;
    return 0;
}
"""

SOURCE = COEFFICIENTS + "\n" + INTEGRATOR
