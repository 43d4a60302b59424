/* The structured Newton Jacobian of the Simbody engine: J = df/dy without differencing the
 * plant (each plant evaluation is a Simbody realize of ~9 us; CVODE's difference quotients
 * need one per column, 37 per Jacobian).
 *
 * f is split into a cheap part and the plant:
 *   - the cheap part c(t, y): the shared controls (demands, autopilot), both servo axes (pure
 *     functions of servo/), the flight plan's rates, the energy integrands, and the plant's
 *     inputs, above all the servo torques tau_az, tau_el. Its rows (servo, plan, energy) and
 *     d tau / dy are difference quotients of c alone (a few hundred ns per column);
 *   - the plant's velocity rows: d ydot_u / dy = sum over the loads k of
 *     (M^-1 g_k)(d load_k / dy), the mass matrix's inverse applied to the generalised force of
 *     a unit load (plant_load_response) times the load's sensitivity: the servo torques (the
 *     stiff coupling: the gearbox springs, k_s N_2^2 ~ 2.5e4 N m/rad on the load, and their
 *     damping; the servo loops close through it), the autopilot's force and torque and the
 *     drag (-c_d v);
 *   - the plant's position rows exactly: x' = v, alpha' = alpha_dot, epsilon' = epsilon_dot,
 *     and the Cardan rates' partial derivatives (docs/model.md section 1);
 *   - left out: the dependence of the accelerations on positions and velocities inside
 *     Simbody (gravity's moments, gyroscopic and centripetal terms, M(q) itself). Their
 *     eigenvalues are of the order of 1 to 10 1/s, against the servo's
 *     1e2 to 2.5e4 1/s: CVODE's modified Newton converges with them missing (its iteration
 *     matrix is an approximation anyway), at no cost in accuracy: the error test judges the
 *     solution, not the Jacobian. tests/sim/sim_jacobian_agree.c compares the results and
 *     the step counts with the difference-quotient Jacobian.
 * The energy columns are zero (nothing depends on the energy integrals).
 * After a restart at a user controller's sample the last matrix is reused (sb_kept_jacobian):
 * at 2 kHz that saves two Jacobians in three (docs/solver-speed.md, "User controllers"). */
#include <math.h>
#include <string.h>

#include <sunmatrix/sunmatrix_dense.h>

#include "sb_internal.h"

/* Exact partial derivatives of the Cardan rates (psi', theta', phi') with respect to theta,
 * phi and the body rates p, q, r, into the position rows of J. */
static void cardan_rows(const double *y, SUNMatrix J)
{
    const double th = y[PLANT_Y_THETA], ph = y[PLANT_Y_PHI];
    const double q = y[PLANT_Y_Q], r = y[PLANT_Y_R];
    const double ct = cos(th), tt = tan(th), sp = sin(ph), cp = cos(ph);
    const double s = q * sp + r * cp; /* psi' cos(theta) */
    const double c = q * cp - r * sp; /* theta' */
#define JX(i, j) SM_ELEMENT_D(J, i, j)
    JX(PLANT_Y_PSI, PLANT_Y_THETA) = s * tt / ct;
    JX(PLANT_Y_PSI, PLANT_Y_PHI) = c / ct;
    JX(PLANT_Y_PSI, PLANT_Y_Q) = sp / ct;
    JX(PLANT_Y_PSI, PLANT_Y_R) = cp / ct;
    JX(PLANT_Y_THETA, PLANT_Y_PHI) = -s;
    JX(PLANT_Y_THETA, PLANT_Y_Q) = cp;
    JX(PLANT_Y_THETA, PLANT_Y_R) = -sp;
    JX(PLANT_Y_PHI, PLANT_Y_THETA) = s / (ct * ct);
    JX(PLANT_Y_PHI, PLANT_Y_PHI) = c * tt;
    JX(PLANT_Y_PHI, PLANT_Y_P) = 1.0;
    JX(PLANT_Y_PHI, PLANT_Y_Q) = sp * tt;
    JX(PLANT_Y_PHI, PLANT_Y_R) = cp * tt;
#undef JX
}

/* The plant's inputs in the order of plant_load_response(). */
static void loads_vector(const plant_inputs *in, double v[PLANT_NLOAD])
{
    v[PLANT_LOAD_TAU_AZ] = in->tau_az;
    v[PLANT_LOAD_TAU_EL] = in->tau_el;
    for (int k = 0; k < 3; k++) {
        v[PLANT_LOAD_F + k] = in->F_c[k] + in->d[k];
        v[PLANT_LOAD_TAU_C + k] = in->tau_c[k];
    }
}

/* The steps taken since the simulation started (the harvested ones and the integrator's since its
 * last ReInit). */
static long total_steps(sb_engine *e)
{
    long v[SB_NCOUNTERS];
    sbi_counters(e, v);
    return e->sim->stats.steps + v[0] - e->cv_seen[0];
}

/* The discrete state with the user controllers' held commands zeroed into *out. */
static void discrete_but_inputs(const scn_sim *sim, sim_discrete *out)
{
    memcpy(out, &sim->disc, sizeof *out);
    out->u_ext[0] = out->u_ext[1] = 0.0;
}

/* dst = src for two dense n x n matrices (SUNDIALS' SUNMatCopy and SUNMatZero, compiled
 * without optimisation in Debian's package, cost ~39 k and ~17 k instructions at n = 40). */
static void dense_copy(SUNMatrix src, SUNMatrix dst)
{
    memcpy(SUNDenseMatrix_Data(dst), SUNDenseMatrix_Data(src),
           (size_t)SUNDenseMatrix_LData(src) * sizeof(sunrealtype));
}

/* The first Jacobian call after a restart may take the kept matrix if nothing but a held
 * command changed and it is younger than CVODE's own limit between two Jacobians (51 steps,
 * CVLS_MSBJ). CVODE counts the age of its Newton matrix from the restart, so a kept one may
 * serve up to ~100 steps in all; what guards the result is Newton's convergence test, and a
 * failure there asks for a fresh matrix (the kept one is reported not current). */
static int reuse_kept(sb_engine *e, SUNMatrix J)
{
    sb_kept_jacobian *k = &e->kept;
    const int first = k->after_restart;
    k->after_restart = 0;
    if (!first || !k->valid || !k->J || e->sim->mission || total_steps(e) - k->step >= 51) return 0;
    sim_discrete now;
    discrete_but_inputs(e->sim, &now);
    if (memcmp(&now, &k->disc, sizeof now) != 0) return 0;
    dense_copy(k->J, J);
    e->prof.jac_reused++;
    return 1;
}

/* Keep J (just formed) for the restarts to come. */
static void keep(sb_engine *e, SUNMatrix J)
{
    sb_kept_jacobian *k = &e->kept;
    k->valid = k->J != NULL;
    if (k->valid) dense_copy(J, k->J);
    k->step = total_steps(e);
    discrete_but_inputs(e->sim, &k->disc);
}

int sb_jacobian(sunrealtype t, N_Vector yv, N_Vector fy, SUNMatrix J, void *user_data,
                N_Vector tmp1, N_Vector tmp2, N_Vector tmp3)
{
    sb_engine *e = user_data;
    (void)fy;
    /* the Jacobian's own time, without its plant and controls evaluations (counted there) */
    const double t_start = sb_now(), inner0 = e->prof.plant + e->prof.controls;
    const double *y = N_VGetArrayPointer(yv);
    double *yp = N_VGetArrayPointer(tmp1), *c0 = N_VGetArrayPointer(tmp2);
    double *ewt = N_VGetArrayPointer(tmp3);
    const int fixed = e->sim->scene.aircraft.fixed;
    if (reuse_kept(e, J)) {
        e->prof.jacobian += sb_now() - t_start;
        return 0;
    }
    memset(SUNDenseMatrix_Data(J), 0, (size_t)SUNDenseMatrix_LData(J) * sizeof(sunrealtype));

    /* the cheap part and the torques at y; the weights set the increments as CVODE's own
     * difference quotients do (srur max(|y_j|, 1/ewt_j)) */
    sb_eval ev;
    if (sb_eval_controls(e, t, y, &ev, c0) != 0) return 1;
    if (sbi_err_weights(e, tmp3)) return -1;
    double load0[PLANT_NLOAD];
    loads_vector(&ev.loads, load0);
    const double srur = sqrt(SUN_UNIT_ROUNDOFF);
    double dload[PLANT_NLOAD][SB_MAX_NY];
    memcpy(yp, y, (size_t)e->ny * sizeof *yp);
    double c1[SB_MAX_NY];
    for (int j = 0; j < e->y_e; j++) {
        if (fixed && ((j >= PLANT_Y_X && j < PLANT_Y_ALPHA) || (j >= PLANT_Y_VX && j < PLANT_Y_ALPHA_DOT))) {
            for (int k = 0; k < PLANT_NLOAD; k++) dload[k][j] = 0.0; /* the aircraft is held */
            continue;
        }
        const double inc = srur * fmax(fabs(y[j]), 1.0 / ewt[j]);
        yp[j] = y[j] + inc;
        sb_eval ev1;
        int rc = sb_eval_controls(e, t, yp, &ev1, c1);
        yp[j] = y[j];
        if (rc != 0) return 1;
        for (int i = SB_Y_AZ; i < e->ny; i++) SM_ELEMENT_D(J, i, j) = (c1[i] - c0[i]) / inc;
        double load1[PLANT_NLOAD];
        loads_vector(&ev1.loads, load1);
        for (int k = 0; k < PLANT_NLOAD; k++) dload[k][j] = (load1[k] - load0[k]) / inc;
    }
    /* the drag -c_d v adds to the force on the aircraft (plant_simbody applies it inside) */
    if (!fixed)
        for (int k = 0; k < 3; k++) dload[PLANT_LOAD_F + k][PLANT_Y_VX + k] -= e->sim->scene.aircraft.drag;

    /* the plant's velocity rows through M^-1 */
    double resp[PLANT_NLOAD][PLANT_NY];
    double tp = sb_now();
    int rc = plant_load_response(e->pl, y, resp);
    e->prof.plant += sb_now() - tp;
    e->prof.plant_evals++;
    if (rc != 0) return rc > 0 ? 1 : -1;
    const int nload = fixed ? 2 : PLANT_NLOAD;
    for (int i = PLANT_NQ; i < PLANT_NY; i++)
        for (int j = 0; j < e->y_e; j++) {
            double sum = 0.0;
            for (int k = 0; k < nload; k++) sum += resp[k][i] * dload[k][j];
            SM_ELEMENT_D(J, i, j) = sum;
        }

    /* the position rows */
    SM_ELEMENT_D(J, PLANT_Y_ALPHA, PLANT_Y_ALPHA_DOT) = 1.0;
    SM_ELEMENT_D(J, PLANT_Y_EPSILON, PLANT_Y_EPSILON_DOT) = 1.0;
    if (!fixed) {
        for (int k = 0; k < 3; k++) SM_ELEMENT_D(J, PLANT_Y_X + k, PLANT_Y_VX + k) = 1.0;
        cardan_rows(y, J);
    }
    keep(e, J);
    e->prof.jacobian += sb_now() - t_start - (e->prof.plant + e->prof.controls - inner0);
    return 0;
}
