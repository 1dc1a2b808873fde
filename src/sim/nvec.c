/*
 * nvec.c - the serial N_Vector's arithmetic, compiled with the program.
 *
 * Debian's SUNDIALS 6.4.1 library is built without optimisation, so each
 * of CVODE's vector operations on the 7-element state costs some 200
 * instructions, most of the integrator's time.  integ_nvec_fast() puts
 * these functions in a serial vector's operation table (clones copy it,
 * so every vector CVODE makes from the state has them too).  Each one
 * does, element by element and case by case, the arithmetic of the
 * library's N_V*_Serial (nvector_serial.c) or of the generic fallback of
 * a fused operation (sundials_nvector.c), in the same order, so that
 * every result is the same double: the trajectory and every figure are
 * unchanged (tests/unit/test_integ.c compares them bit for bit with the
 * library's).  No restrict: CVODE passes aliased vectors.
 */
#include "sim/integ.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <nvector/nvector_serial.h>

/* body for each i < n; for the state's length unrolled, which the
 * compiler then keeps in registers (the same operations either way) */
#define NV_EACH(n, body)                                             \
	do {                                                         \
		if ((n) == IY_N) {                                   \
			_Pragma("GCC unroll 8")                      \
			for (int i = 0; i < IY_N; i++) { body; }     \
		} else {                                             \
			for (sunindextype i = 0; i < (n); i++) { body; } \
		}                                                    \
	} while (0)

/* z = a x + b y, with the library's special cases (N_VLinearSum_Serial) */
static void nv_linearsum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y,
			 N_Vector z)
{
	sunindextype n = NV_LENGTH_S(x);
	sunrealtype *xd = NV_DATA_S(x), *yd = NV_DATA_S(y), *zd = NV_DATA_S(z);
	if ((b == 1 && z == y) || (a == 1 && z == x)) { /* axpy */
		sunrealtype c = z == y && b == 1 ? a : b;
		sunrealtype *src = z == y && b == 1 ? xd : yd;
		if (c == 1)
			NV_EACH(n, zd[i] += src[i]);
		else if (c == -1)
			NV_EACH(n, zd[i] -= src[i]);
		else
			NV_EACH(n, zd[i] += c * src[i]);
		return;
	}
	if (a == 1 && b == 1) {
		NV_EACH(n, zd[i] = xd[i] + yd[i]);
		return;
	}
	int test;
	if ((test = (a == 1 && b == -1)) || (a == -1 && b == 1)) {
		sunrealtype *v1 = test ? yd : xd, *v2 = test ? xd : yd;
		NV_EACH(n, zd[i] = v2[i] - v1[i]);
		return;
	}
	if ((test = (a == 1)) || b == 1) { /* VLin1 */
		sunrealtype c = test ? b : a;
		sunrealtype *v1 = test ? yd : xd, *v2 = test ? xd : yd;
		NV_EACH(n, zd[i] = (c * v1[i]) + v2[i]);
		return;
	}
	if ((test = (a == -1)) || b == -1) { /* VLin2 */
		sunrealtype c = test ? b : a;
		sunrealtype *v1 = test ? yd : xd, *v2 = test ? xd : yd;
		NV_EACH(n, zd[i] = (c * v1[i]) - v2[i]);
		return;
	}
	if (a == b) {
		NV_EACH(n, zd[i] = a * (xd[i] + yd[i]));
		return;
	}
	if (a == -b) {
		NV_EACH(n, zd[i] = a * (xd[i] - yd[i]));
		return;
	}
	NV_EACH(n, zd[i] = (a * xd[i]) + (b * yd[i]));
}

/* z = c x (N_VScale_Serial: in place, copy, negation, product) */
static void nv_scale(sunrealtype c, N_Vector x, N_Vector z)
{
	sunindextype n = NV_LENGTH_S(x);
	sunrealtype *xd = NV_DATA_S(x), *zd = NV_DATA_S(z);
	if (z == x) {
		NV_EACH(n, xd[i] *= c);
	} else if (c == 1) {
		NV_EACH(n, zd[i] = xd[i]);
	} else if (c == -1) {
		NV_EACH(n, zd[i] = -xd[i]);
	} else {
		NV_EACH(n, zd[i] = c * xd[i]);
	}
}

static void nv_const(sunrealtype c, N_Vector z)
{
	sunindextype n = NV_LENGTH_S(z);
	sunrealtype *zd = NV_DATA_S(z);
	NV_EACH(n, zd[i] = c);
}

static void nv_prod(N_Vector x, N_Vector y, N_Vector z)
{
	sunindextype n = NV_LENGTH_S(x);
	sunrealtype *xd = NV_DATA_S(x), *yd = NV_DATA_S(y), *zd = NV_DATA_S(z);
	NV_EACH(n, zd[i] = xd[i] * yd[i]);
}

static void nv_div(N_Vector x, N_Vector y, N_Vector z)
{
	sunindextype n = NV_LENGTH_S(x);
	sunrealtype *xd = NV_DATA_S(x), *yd = NV_DATA_S(y), *zd = NV_DATA_S(z);
	NV_EACH(n, zd[i] = xd[i] / yd[i]);
}

static void nv_abs(N_Vector x, N_Vector z)
{
	sunindextype n = NV_LENGTH_S(x);
	sunrealtype *xd = NV_DATA_S(x), *zd = NV_DATA_S(z);
	NV_EACH(n, zd[i] = fabs(xd[i]));
}

static void nv_inv(N_Vector x, N_Vector z)
{
	sunindextype n = NV_LENGTH_S(x);
	sunrealtype *xd = NV_DATA_S(x), *zd = NV_DATA_S(z);
	NV_EACH(n, zd[i] = 1 / xd[i]);
}

static void nv_addconst(N_Vector x, sunrealtype b, N_Vector z)
{
	sunindextype n = NV_LENGTH_S(x);
	sunrealtype *xd = NV_DATA_S(x), *zd = NV_DATA_S(z);
	NV_EACH(n, zd[i] = xd[i] + b);
}

/* sum of (x w)^2 in index order (N_VWSqrSumLocal_Serial) */
static sunrealtype nv_wsqrsum(N_Vector x, N_Vector w)
{
	sunindextype n = NV_LENGTH_S(x);
	sunrealtype *xd = NV_DATA_S(x), *wd = NV_DATA_S(w), sum = 0;
	for (sunindextype i = 0; i < n; i++) {
		sunrealtype p = xd[i] * wd[i];
		sum += p * p;
	}
	return sum;
}

static sunrealtype nv_wrmsnorm(N_Vector x, N_Vector w)
{
	return sqrt(nv_wsqrsum(x, w) / (sunrealtype)NV_LENGTH_S(x));
}

static sunrealtype nv_maxnorm(N_Vector x)
{
	sunindextype n = NV_LENGTH_S(x);
	sunrealtype *xd = NV_DATA_S(x), max = 0;
	for (sunindextype i = 0; i < n; i++)
		if (fabs(xd[i]) > max)
			max = fabs(xd[i]);
	return max;
}

/* The generic fallbacks of the fused operations, as sundials_nvector.c
 * has them: a scale, then one axpy per further vector. */
static int nv_linearcombination(int nvec, sunrealtype *c, N_Vector *X,
				N_Vector z)
{
	nv_scale(c[0], X[0], z);
	for (int i = 1; i < nvec; i++)
		nv_linearsum(c[i], X[i], 1, z, z);
	return 0;
}

static int nv_scaleaddmulti(int nvec, sunrealtype *a, N_Vector x, N_Vector *Y,
			    N_Vector *Z)
{
	for (int i = 0; i < nvec; i++)
		nv_linearsum(a[i], x, 1, Y[i], Z[i]);
	return 0;
}

static int nv_scalevectorarray(int nvec, sunrealtype *c, N_Vector *X,
			       N_Vector *Z)
{
	for (int i = 0; i < nvec; i++)
		nv_scale(c[i], X[i], Z[i]);
	return 0;
}

/*
 * The output vector of the integrator: a serial vector whose content also
 * keeps the vectors CVodeGetDky last combined into it, the Nordsieck
 * history zn[q] ... zn[0] of the step (CVODE's own, which stay in place
 * until the next step), so that the further output times of the same
 * step are interpolated here (integ_nvec_interp) without a call each.
 */
#define NV_MAX_TERMS 13 /* CVODE's Adams methods: order 12 at most */

typedef struct nv_dky {
	struct _N_VectorContent_Serial s; /* first: NV_DATA_S etc. work */
	int nvec;                         /* 0: nothing kept */
	N_Vector X[NV_MAX_TERMS];
} nv_dky;

static int nv_linearcombination_kept(int nvec, sunrealtype *c, N_Vector *X,
				     N_Vector z)
{
	nv_dky *k = z->content;
	k->nvec = nvec <= NV_MAX_TERMS ? nvec : 0;
	memcpy(k->X, X, (size_t)k->nvec * sizeof *X);
	return nv_linearcombination(nvec, c, X, z);
}

N_Vector integ_nvec_dky(N_Vector y)
{
	N_Vector v = N_VCloneEmpty(y);
	nv_dky *k = calloc(1, sizeof *k);
	double *data = malloc((size_t)NV_LENGTH_S(y) * sizeof *data);
	if (!v || !k || !data) {
		free(k);
		free(data);
		if (v)
			N_VDestroy(v);
		return NULL;
	}
	free(v->content); /* N_VDestroy frees k and data instead */
	k->s.length = NV_LENGTH_S(y);
	k->s.own_data = SUNTRUE;
	k->s.data = data;
	v->content = k;
	v->ops->nvlinearcombination = nv_linearcombination_kept;
	/* its content is an nv_dky: a clone would be a plain serial vector
	 * with this operation, which writes past it; CVODE never clones the
	 * output vector, and now nothing can */
	v->ops->nvclone = NULL;
	v->ops->nvcloneempty = NULL;
	return v;
}

/*
 * out = the polynomial CVodeGetDky(t, 0) last evaluated into dky, at the
 * new s = (t - tn) / h: the same terms in the same order, c = s^j (j
 * products, as CVODE forms it) times zn[j] from j = q down, so the same
 * doubles as CVodeGetDky's.  -1 when nothing is kept.
 */
int integ_nvec_interp(N_Vector dky, double s, double *out)
{
	const nv_dky *k = dky->content;
	if (k->nvec < 1)
		return -1;
	int q = k->nvec - 1;
	double c[NV_MAX_TERMS];
	c[0] = 1;
	for (int j = 1; j <= q; j++)
		c[j] = c[j - 1] * s;
	sunindextype n = k->s.length;
	const double *x = NV_DATA_S(k->X[0]);
	if (n == IY_N) { /* the state: each element's sum in a register */
		double acc[IY_N];
#pragma GCC unroll 8
		for (int i = 0; i < IY_N; i++)
			acc[i] = c[q] * x[i];
		for (int m = 1; m <= q; m++) {
			x = NV_DATA_S(k->X[m]);
#pragma GCC unroll 8
			for (int i = 0; i < IY_N; i++)
				acc[i] += c[q - m] * x[i];
		}
		memcpy(out, acc, sizeof acc);
		return 0;
	}
	for (sunindextype i = 0; i < n; i++)
		out[i] = c[q] * x[i];
	for (int m = 1; m <= q; m++) {
		x = NV_DATA_S(k->X[m]);
		for (sunindextype i = 0; i < n; i++)
			out[i] += c[q - m] * x[i];
	}
	return 0;
}

void integ_nvec_fast(N_Vector v)
{
	N_Vector_Ops o = v->ops;
	o->nvlinearsum = nv_linearsum;
	o->nvconst = nv_const;
	o->nvprod = nv_prod;
	o->nvdiv = nv_div;
	o->nvscale = nv_scale;
	o->nvabs = nv_abs;
	o->nvinv = nv_inv;
	o->nvaddconst = nv_addconst;
	o->nvmaxnorm = nv_maxnorm;
	o->nvwrmsnorm = nv_wrmsnorm;
	o->nvwsqrsumlocal = nv_wsqrsum;
	o->nvlinearcombination = nv_linearcombination;
	o->nvscaleaddmulti = nv_scaleaddmulti;
	o->nvscalevectorarray = nv_scalevectorarray;
}
