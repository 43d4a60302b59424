/* Frequency responses of the linearised axis; the maths is in srv_bode.h. */
#include "scansim/units.h"
#include "servo/rig/srv_bode.h"
#include "servo/rig/srv_rig.h"

#include <complex.h>
#include <math.h>


const char *srv_loop_name(srv_loop l)
{
    switch (l) {
    case SRV_LOOP_CURRENT:
        return "current";
    case SRV_LOOP_VELOCITY:
        return "velocity";
    case SRV_LOOP_POSITION:
        return "position";
    }
    return "unknown";
}

/* Solve (sI - A) z = B by Gaussian elimination with partial pivoting (n = SRV_RIG_NLIN). */
static void solve(const double *A, const double *B, double complex s, double complex *z)
{
    enum { n = SRV_RIG_NLIN };
    double complex M[n][n + 1];
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++)
            M[i][j] = (i == j ? s : 0.0) - A[i * n + j];
        M[i][n] = B[i];
    }
    for (int k = 0; k < n; k++) {
        int piv = k;
        for (int i = k + 1; i < n; i++)
            if (cabs(M[i][k]) > cabs(M[piv][k])) piv = i;
        if (piv != k)
            for (int j = 0; j <= n; j++) {
                double complex tmp = M[k][j];
                M[k][j] = M[piv][j];
                M[piv][j] = tmp;
            }
        for (int i = k + 1; i < n; i++) {
            double complex f = M[i][k] / M[k][k];
            for (int j = k; j <= n; j++)
                M[i][j] -= f * M[k][j];
        }
    }
    for (int i = n - 1; i >= 0; i--) {
        double complex acc = M[i][n];
        for (int j = i + 1; j < n; j++)
            acc -= M[i][j] * z[j];
        z[i] = acc / M[i][i];
    }
}

/* Open loop L and closed loop T of one loop at s. */
static void loop_at(const srv_params *p, const double *A, const double *B, srv_loop loop,
                    double complex s, double complex *L, double complex *T)
{
    double complex z[SRV_RIG_NLIN];
    solve(A, B, s, z);
    double complex g_cs = p->G_cs * p->R_cs * z[1];
    double complex g_tach = z[2] / p->N_2;
    double complex g_th = z[4];
    switch (loop) {
    case SRV_LOOP_CURRENT:
        *L = g_cs / (1.0 - g_cs);
        *T = g_cs;
        break;
    case SRV_LOOP_VELOCITY:
        *L = p->K_vv * g_tach;
        *T = (p->K_vv + p->K_fv) * g_tach / (1.0 + *L);
        break;
    case SRV_LOOP_POSITION:
        *L = (p->K_p + p->K_i / s) * g_th + p->K_v * g_tach;
        *T = (p->K_p + p->K_i / s + p->K_v * s) * g_th / (1.0 + *L);
        break;
    }
}

/* Phase change (deg) of L from f0 to f1, refined by bisection until each piece turns less than
 * 20 deg, so that lightly damped resonances (the gearbox mode has a damping ratio near 0.003)
 * are unwrapped correctly. */
static double phase_step(const srv_params *p, const double *A, const double *B, srv_loop loop,
                         double f0, double complex L0, double f1, double complex L1, int depth)
{
    double d = carg(L1 / L0) * 180 / SCN_PI;
    if (fabs(d) < 20.0 || depth > 40) return d;
    double fm = sqrt(f0 * f1);
    double complex Lm, Tm;
    loop_at(p, A, B, loop, I * 2 * SCN_PI * fm, &Lm, &Tm);
    return phase_step(p, A, B, loop, f0, L0, fm, Lm, depth + 1) +
           phase_step(p, A, B, loop, fm, Lm, f1, L1, depth + 1);
}

int srv_bode_sweep(const srv_params *p, double J_L, srv_loop loop, double f_lo, double f_hi, int n,
                   srv_bode_point *pts, srv_margins *m)
{
    double A[SRV_RIG_NLIN * SRV_RIG_NLIN], B[SRV_RIG_NLIN];
    if (n < 2 || !(f_lo > 0) || !(f_hi > f_lo)) return -1;
    if (loop != SRV_LOOP_CURRENT && loop != SRV_LOOP_VELOCITY && loop != SRV_LOOP_POSITION)
        return -1;
    if (srv_rig_linearize(p, J_L, A, B) < 0) return -1;
    srv_margins mm = {NAN, NAN, INFINITY, NAN, INFINITY, NAN, -INFINITY};
    double prev_f = 0, prev_db = 0, prev_ph = 0, T0 = 0;
    double complex prev_L = 1;
    int have_bw = 0;
    for (int k = 0; k < n; k++) {
        double f = f_lo * pow(f_hi / f_lo, (double)k / (n - 1));
        double complex L, T;
        loop_at(p, A, B, loop, I * 2 * SCN_PI * f, &L, &T);
        double db = 20 * log10(cabs(L));
        /* unwrapped phase: start in (-360, 0], then follow the refined phase steps */
        double ph = k == 0 ? carg(L) * 180 / SCN_PI
                           : prev_ph + phase_step(p, A, B, loop, prev_f, prev_L, f, L, 0);
        if (k == 0 && ph > 0) ph -= 360;
        double tdb = 20 * log10(cabs(T));
        if (k == 0) T0 = tdb;
        if (tdb - T0 > mm.T_peak_db) mm.T_peak_db = tdb - T0;
        if (!have_bw && tdb < T0 - 3.0103) {
            mm.bandwidth_hz = f;
            have_bw = 1;
        }
        if (pts) {
            pts[k].f_hz = f;
            pts[k].L_db = db;
            pts[k].L_phase_deg = ph;
            pts[k].T_db = tdb;
            pts[k].T_phase_deg = carg(T) * 180 / SCN_PI;
        }
        if (k > 0) {
            double lf0 = log(prev_f), lf1 = log(f);
            if ((prev_db >= 0) != (db >= 0)) { /* gain crossover: distance of the phase from
                                                   the nearest -180 + 360 j */
                double a = prev_db / (prev_db - db);
                double phc = prev_ph + a * (ph - prev_ph);
                double w = phc - 360.0 * floor((phc + 180.0) / 360.0); /* [-180, 180) */
                double pm = 180.0 - fabs(w);
                if (isnan(mm.phase_margin_deg) || pm < mm.phase_margin_deg) {
                    mm.phase_margin_deg = pm;
                    mm.f_crossover_hz = exp(lf0 + a * (lf1 - lf0));
                }
            }
            /* phase crossings of -180 + 360 j */
            double q0 = (prev_ph + 180.0) / 360.0, q1 = (ph + 180.0) / 360.0;
            if (floor(q0) != floor(q1)) {
                double target = 360.0 * (q1 > q0 ? floor(q1) : floor(q0)) - 180.0;
                double a = (target - prev_ph) / (ph - prev_ph);
                double dbc = prev_db + a * (db - prev_db);
                if (dbc < 0) {
                    if (-dbc < mm.gain_margin_db) {
                        mm.gain_margin_db = -dbc;
                        mm.f_gain_margin_hz = exp(lf0 + a * (lf1 - lf0));
                    }
                } else if (dbc < mm.gain_margin_low_db) {
                    mm.gain_margin_low_db = dbc;
                }
            }
        }
        prev_f = f;
        prev_db = db;
        prev_ph = ph;
        prev_L = L;
    }
    if (m) *m = mm;
    return 0;
}
