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

#include <nvector/nvector_serial.h>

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
			for (sunindextype i = 0; i < n; i++)
				zd[i] += src[i];
		else if (c == -1)
			for (sunindextype i = 0; i < n; i++)
				zd[i] -= src[i];
		else
			for (sunindextype i = 0; i < n; i++)
				zd[i] += c * src[i];
		return;
	}
	if (a == 1 && b == 1) {
		for (sunindextype i = 0; i < n; i++)
			zd[i] = xd[i] + yd[i];
		return;
	}
	int test;
	if ((test = (a == 1 && b == -1)) || (a == -1 && b == 1)) {
		sunrealtype *v1 = test ? yd : xd, *v2 = test ? xd : yd;
		for (sunindextype i = 0; i < n; i++)
			zd[i] = v2[i] - v1[i];
		return;
	}
	if ((test = (a == 1)) || b == 1) { /* VLin1 */
		sunrealtype c = test ? b : a;
		sunrealtype *v1 = test ? yd : xd, *v2 = test ? xd : yd;
		for (sunindextype i = 0; i < n; i++)
			zd[i] = (c * v1[i]) + v2[i];
		return;
	}
	if ((test = (a == -1)) || b == -1) { /* VLin2 */
		sunrealtype c = test ? b : a;
		sunrealtype *v1 = test ? yd : xd, *v2 = test ? xd : yd;
		for (sunindextype i = 0; i < n; i++)
			zd[i] = (c * v1[i]) - v2[i];
		return;
	}
	if (a == b) {
		for (sunindextype i = 0; i < n; i++)
			zd[i] = a * (xd[i] + yd[i]);
		return;
	}
	if (a == -b) {
		for (sunindextype i = 0; i < n; i++)
			zd[i] = a * (xd[i] - yd[i]);
		return;
	}
	for (sunindextype i = 0; i < n; i++)
		zd[i] = (a * xd[i]) + (b * yd[i]);
}

/* z = c x (N_VScale_Serial: in place, copy, negation, product) */
static void nv_scale(sunrealtype c, N_Vector x, N_Vector z)
{
	sunindextype n = NV_LENGTH_S(x);
	sunrealtype *xd = NV_DATA_S(x), *zd = NV_DATA_S(z);
	if (z == x) {
		for (sunindextype i = 0; i < n; i++)
			xd[i] *= c;
	} else if (c == 1) {
		for (sunindextype i = 0; i < n; i++)
			zd[i] = xd[i];
	} else if (c == -1) {
		for (sunindextype i = 0; i < n; i++)
			zd[i] = -xd[i];
	} else {
		for (sunindextype i = 0; i < n; i++)
			zd[i] = c * xd[i];
	}
}

static void nv_const(sunrealtype c, N_Vector z)
{
	sunindextype n = NV_LENGTH_S(z);
	sunrealtype *zd = NV_DATA_S(z);
	for (sunindextype i = 0; i < n; i++)
		zd[i] = c;
}

static void nv_prod(N_Vector x, N_Vector y, N_Vector z)
{
	sunindextype n = NV_LENGTH_S(x);
	sunrealtype *xd = NV_DATA_S(x), *yd = NV_DATA_S(y), *zd = NV_DATA_S(z);
	for (sunindextype i = 0; i < n; i++)
		zd[i] = xd[i] * yd[i];
}

static void nv_div(N_Vector x, N_Vector y, N_Vector z)
{
	sunindextype n = NV_LENGTH_S(x);
	sunrealtype *xd = NV_DATA_S(x), *yd = NV_DATA_S(y), *zd = NV_DATA_S(z);
	for (sunindextype i = 0; i < n; i++)
		zd[i] = xd[i] / yd[i];
}

static void nv_abs(N_Vector x, N_Vector z)
{
	sunindextype n = NV_LENGTH_S(x);
	sunrealtype *xd = NV_DATA_S(x), *zd = NV_DATA_S(z);
	for (sunindextype i = 0; i < n; i++)
		zd[i] = fabs(xd[i]);
}

static void nv_inv(N_Vector x, N_Vector z)
{
	sunindextype n = NV_LENGTH_S(x);
	sunrealtype *xd = NV_DATA_S(x), *zd = NV_DATA_S(z);
	for (sunindextype i = 0; i < n; i++)
		zd[i] = 1 / xd[i];
}

static void nv_addconst(N_Vector x, sunrealtype b, N_Vector z)
{
	sunindextype n = NV_LENGTH_S(x);
	sunrealtype *xd = NV_DATA_S(x), *zd = NV_DATA_S(z);
	for (sunindextype i = 0; i < n; i++)
		zd[i] = xd[i] + b;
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
