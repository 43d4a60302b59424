/* Serial vector operations compiled with the project's flags (why: numerics/num_nvector.h). Each follows the semantics of
 * its NVECTOR_SERIAL counterpart, including the aliasing that CVODE relies on (z may be x
 * or y; in the linear combination z may be X[0]). */
#include "numerics/num_nvector.h"

#include <math.h>

#define DATA(v) NV_DATA_S(v)
#define LEN(v) NV_LENGTH_S(v)

static void vec_linear_sum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z)
{
    const sunrealtype *xd = DATA(x), *yd = DATA(y);
    sunrealtype *zd = DATA(z);
    for (sunindextype i = 0, n = LEN(z); i < n; i++)
        zd[i] = a * xd[i] + b * yd[i];
}

static void vec_const(sunrealtype c, N_Vector z)
{
    sunrealtype *zd = DATA(z);
    for (sunindextype i = 0, n = LEN(z); i < n; i++)
        zd[i] = c;
}

static void vec_prod(N_Vector x, N_Vector y, N_Vector z)
{
    const sunrealtype *xd = DATA(x), *yd = DATA(y);
    sunrealtype *zd = DATA(z);
    for (sunindextype i = 0, n = LEN(z); i < n; i++)
        zd[i] = xd[i] * yd[i];
}

static void vec_div(N_Vector x, N_Vector y, N_Vector z)
{
    const sunrealtype *xd = DATA(x), *yd = DATA(y);
    sunrealtype *zd = DATA(z);
    for (sunindextype i = 0, n = LEN(z); i < n; i++)
        zd[i] = xd[i] / yd[i];
}

static void vec_scale(sunrealtype c, N_Vector x, N_Vector z)
{
    const sunrealtype *xd = DATA(x);
    sunrealtype *zd = DATA(z);
    for (sunindextype i = 0, n = LEN(z); i < n; i++)
        zd[i] = c * xd[i];
}

static void vec_abs(N_Vector x, N_Vector z)
{
    const sunrealtype *xd = DATA(x);
    sunrealtype *zd = DATA(z);
    for (sunindextype i = 0, n = LEN(z); i < n; i++)
        zd[i] = fabs(xd[i]);
}

static void vec_inv(N_Vector x, N_Vector z)
{
    const sunrealtype *xd = DATA(x);
    sunrealtype *zd = DATA(z);
    for (sunindextype i = 0, n = LEN(z); i < n; i++)
        zd[i] = 1.0 / xd[i];
}

static void vec_add_const(N_Vector x, sunrealtype b, N_Vector z)
{
    const sunrealtype *xd = DATA(x);
    sunrealtype *zd = DATA(z);
    for (sunindextype i = 0, n = LEN(z); i < n; i++)
        zd[i] = xd[i] + b;
}

/* sqrt(sum (x_i w_i)^2 / n), as N_VWrmsNorm_Serial */
static sunrealtype vec_wrms_norm(N_Vector x, N_Vector w)
{
    const sunrealtype *xd = DATA(x), *wd = DATA(w);
    sunindextype n = LEN(x);
    sunrealtype sum = 0.0;
    for (sunindextype i = 0; i < n; i++) {
        sunrealtype p = xd[i] * wd[i];
        sum += p * p;
    }
    return sqrt(sum / (sunrealtype)n);
}

/* z = sum_k c[k] X[k]; z may be X[0] (not another X[k]), as N_VLinearCombination_Serial */
static int vec_linear_combination(int nvec, sunrealtype *c, N_Vector *X, N_Vector z)
{
    if (nvec < 1) return -1;
    sunrealtype *zd = DATA(z);
    sunindextype n = LEN(z);
    const sunrealtype *x0 = DATA(X[0]);
    if (X[0] != z || c[0] != 1.0)
        for (sunindextype i = 0; i < n; i++)
            zd[i] = c[0] * x0[i];
    for (int k = 1; k < nvec; k++) {
        const sunrealtype *xk = DATA(X[k]);
        const sunrealtype ck = c[k];
        for (sunindextype i = 0; i < n; i++)
            zd[i] += ck * xk[i];
    }
    return 0;
}

/* Z[k] = a[k] x + Y[k] (Z[k] may be Y[k]), as N_VScaleAddMulti_Serial */
static int vec_scale_add_multi(int nvec, sunrealtype *a, N_Vector x, N_Vector *Y, N_Vector *Z)
{
    if (nvec < 1) return -1;
    const sunrealtype *xd = DATA(x);
    sunindextype n = LEN(x);
    for (int k = 0; k < nvec; k++) {
        const sunrealtype *yd = DATA(Y[k]);
        sunrealtype *zd = DATA(Z[k]);
        const sunrealtype ak = a[k];
        for (sunindextype i = 0; i < n; i++)
            zd[i] = ak * xd[i] + yd[i];
    }
    return 0;
}

int num_nvector_use_fast_ops(N_Vector v)
{
    if (!v || !v->ops) return -1;
    v->ops->nvlinearsum = vec_linear_sum;
    v->ops->nvconst = vec_const;
    v->ops->nvprod = vec_prod;
    v->ops->nvdiv = vec_div;
    v->ops->nvscale = vec_scale;
    v->ops->nvabs = vec_abs;
    v->ops->nvinv = vec_inv;
    v->ops->nvaddconst = vec_add_const;
    v->ops->nvwrmsnorm = vec_wrms_norm;
    v->ops->nvlinearcombination = vec_linear_combination;
    v->ops->nvscaleaddmulti = vec_scale_add_multi;
    return 0;
}
