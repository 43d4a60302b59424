/* Plant parameters: the docs/model.md defaults and their validation. */
#include "plant_simbody/plant.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

plant_params plant_params_default(void)
{
    plant_params p;
    memset(&p, 0, sizeof p);
    /* docs/model.md section 2: aircraft, F-16 class; xz tensor entry is -Jxz = -1331. */
    p.aircraft.mass = 9295.0;
    p.aircraft.Ixx = 12875.0;
    p.aircraft.Iyy = 75674.0;
    p.aircraft.Izz = 85552.0;
    p.aircraft.Ixz = -1331.0;
    /* gimbal box: CG off the azimuth axis */
    p.gimbal.mass = 12.0;
    p.gimbal.cg[0] = -0.05;
    p.gimbal.cg[2] = 0.04;
    p.gimbal.Ixx = 0.25;
    p.gimbal.Iyy = 0.30;
    p.gimbal.Izz = 0.35;
    /* antenna: disc-like plate, CG ahead of the elevation axis */
    p.antenna.mass = 9.0;
    p.antenna.cg[0] = 0.06;
    p.antenna.cg[2] = 0.01;
    p.antenna.Ixx = 0.60;
    p.antenna.Iyy = 0.32;
    p.antenna.Izz = 0.32;
    p.r_S[0] = 5.8;
    p.r_S[2] = 0.4;
    /* section 3 */
    p.c_d = 120.0;
    p.g = 9.80665;
    p.fixed_aircraft = 0;
    return p;
}

static int fail(char *err, size_t len, const char *fmt, ...)
{
    if (err && len > 0) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err, len, fmt, ap);
        va_end(ap);
    }
    return PLANT_ERR_PARAMETER;
}

/* A central inertia tensor I is physical when C = tr(I)/2 * 1 - I (the second moment of
 * the mass distribution, integral of r r^T dm) is positive semi-definite; for a diagonal I
 * that is the triangle inequality Ixx + Iyy >= Izz and its permutations. The test is on the
 * principal minors of C, with a relative slack of 1e-12 for rounding. */
static int check_body(const plant_body *b, const char *name, char *err, size_t len)
{
    const double *c = b->cg;
    if (!(isfinite(b->mass) && b->mass > 0))
        return fail(err, len, "%s.mass: must be a finite value > 0 (kg), got %g", name, b->mass);
    for (int i = 0; i < 3; i++)
        if (!isfinite(c[i])) return fail(err, len, "%s.cg[%d]: must be finite (m)", name, i);
    const double I[6] = {b->Ixx, b->Iyy, b->Izz, b->Ixy, b->Ixz, b->Iyz};
    const char *nm[6] = {"Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz"};
    for (int i = 0; i < 6; i++)
        if (!isfinite(I[i])) return fail(err, len, "%s.%s: must be finite (kg m^2)", name, nm[i]);
    for (int i = 0; i < 3; i++)
        if (!(I[i] > 0))
            return fail(err, len, "%s.%s: must be > 0 (kg m^2), got %g", name, nm[i], I[i]);
    double h = 0.5 * (b->Ixx + b->Iyy + b->Izz);
    double C[3][3] = {{h - b->Ixx, -b->Ixy, -b->Ixz},
                      {-b->Ixy, h - b->Iyy, -b->Iyz},
                      {-b->Ixz, -b->Iyz, h - b->Izz}};
    double tol = 1e-12 * h;
    for (int i = 0; i < 3; i++)
        if (C[i][i] < -tol)
            return fail(err, len,
                        "%s.inertia: violates the triangle inequality (%s > sum of the other "
                        "two moments)",
                        name, nm[i]);
    double tol2 = 1e-12 * h * h;
    for (int i = 0; i < 3; i++) {
        int j = (i + 1) % 3;
        if (C[i][i] * C[j][j] - C[i][j] * C[i][j] < -tol2)
            return fail(err, len,
                        "%s.inertia: products of inertia too large for the moments (not a "
                        "physical tensor)",
                        name);
    }
    double det = C[0][0] * (C[1][1] * C[2][2] - C[1][2] * C[2][1]) -
                 C[0][1] * (C[1][0] * C[2][2] - C[1][2] * C[2][0]) +
                 C[0][2] * (C[1][0] * C[2][1] - C[1][1] * C[2][0]);
    if (det < -1e-12 * h * h * h)
        return fail(err, len,
                    "%s.inertia: not a physical tensor (mass distribution with a "
                    "negative second moment)",
                    name);
    return 0;
}

int plant_params_check(const plant_params *p, char *err, size_t errlen)
{
    if (!p) return fail(err, errlen, "params: NULL pointer");
    int rc;
    if ((rc = check_body(&p->aircraft, "aircraft", err, errlen)) != 0) return rc;
    if ((rc = check_body(&p->gimbal, "gimbal", err, errlen)) != 0) return rc;
    if ((rc = check_body(&p->antenna, "antenna", err, errlen)) != 0) return rc;
    for (int i = 0; i < 3; i++)
        if (p->aircraft.cg[i] != 0.0)
            return fail(err, errlen,
                        "aircraft.cg[%d]: must be 0: the origin of B is the aircraft CG", i);
    for (int i = 0; i < 3; i++)
        if (!isfinite(p->r_S[i])) return fail(err, errlen, "r_S[%d]: must be finite (m)", i);
    if (!(isfinite(p->c_d) && p->c_d >= 0))
        return fail(err, errlen, "c_d: must be a finite value >= 0 (N s/m), got %g", p->c_d);
    if (!(isfinite(p->g) && p->g >= 0))
        return fail(err, errlen, "g: must be a finite value >= 0 (m/s^2), got %g", p->g);
    if (err && errlen > 0) err[0] = '\0';
    return 0;
}
