/*
 * steady.c - steady states of the model with SUNDIALS KINSOL.
 *
 * A steady state at commanded speed u_c and yaw rate r solves
 * udot = vdot = rdot = 0 for (u, v, helm).  At r = 0 it is the straight
 * line, whose helm is the "rudder angle for neutral effect" the poster
 * prints.  Taken over a range of r it is the steady-turn curve r(helm) of
 * the spiral test (Appendix 3 Figure 9): parametrised by r, the curve is a
 * function even where r(helm) folds back, so continuation in r walks both
 * stable branches and the unstable one between them.
 *
 * Stability of a steady state: the 3x3 Jacobian of (udot, vdot, rdot) in
 * (u, v, r) at fixed helm, by central differences; Routh-Hurwitz on its
 * characteristic polynomial l^3 + a2 l^2 + a1 l + a0.
 */
#include "sim/integ.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

typedef struct eq_data {
	const hyd_model *m;
	double uc, r;
	double u_ref, r_ref; /* scales: the residual is made non-dimensional */
} eq_data;

static int eq_residual(N_Vector z, N_Vector f, void *ud)
{
	const eq_data *e = ud;
	const double *zz = N_VGetArrayPointer(z);
	double *ff = N_VGetArrayPointer(f);
	hyd_state s = {zz[0], zz[1], e->r};
	double acc[3];
	hyd_accel(e->m, s, zz[2], e->uc, acc);
	/* accelerations in units of u_ref^2/L and r_ref u_ref/L */
	double L = e->m->L_m, k = e->u_ref * e->u_ref / L;
	ff[0] = acc[0] / k;
	ff[1] = acc[1] / k;
	ff[2] = acc[2] / (k / L);
	return 0;
}

/* KINSOL's messages are not the user's: a failed solve is reported by
 * the caller, which knows what was being solved. */
static void quiet(int code, const char *module, const char *fn, char *msg,
		  void *ud)
{
}

int sim_equilibrium(const sim_ctx *x, double uc, double r,
		    const sim_steady *guess, sim_steady *out)
{
	SUNContext ctx = x->sunctx;
	eq_data e = {x->m, uc, r, fmax(fabs(uc), 0.5), 0};
	N_Vector z = N_VNew_Serial(3, ctx), us = N_VNew_Serial(3, ctx),
		 fs = N_VNew_Serial(3, ctx);
	double *zz = N_VGetArrayPointer(z);
	if (guess) {
		zz[0] = guess->u_mps, zz[1] = guess->v_mps, zz[2] = guess->helm_rad;
	} else {
		zz[0] = uc, zz[1] = 0, zz[2] = 0;
	}
	double *u_s = N_VGetArrayPointer(us);
	u_s[0] = u_s[1] = 1.0 / e.u_ref;
	u_s[2] = 1.0 / 0.1;
	N_VConst(1.0, fs);
	SUNMatrix J = SUNDenseMatrix(3, 3, ctx);
	SUNLinearSolver LS = SUNLinSol_Dense(z, J, ctx);
	void *mem = KINCreate(ctx);
	int rc = -1;
	if (mem && KINInit(mem, eq_residual, z) == KIN_SUCCESS &&
	    KINSetUserData(mem, &e) == KIN_SUCCESS &&
	    KINSetLinearSolver(mem, LS, J) == KIN_SUCCESS &&
	    KINSetFuncNormTol(mem, 1e-13) == KIN_SUCCESS &&
	    KINSetScaledStepTol(mem, 1e-14) == KIN_SUCCESS &&
	    KINSetNumMaxIters(mem, 200) == KIN_SUCCESS &&
	    KINSetMaxSetupCalls(mem, 1) == KIN_SUCCESS &&
	    KINSetErrHandlerFn(mem, quiet, NULL) == KIN_SUCCESS) {
		int flag = KINSol(mem, z, KIN_LINESEARCH, us, fs);
		/* accept only a true root, whatever the flag says */
		N_Vector f = N_VClone(z);
		eq_residual(z, f, &e);
		double nrm = N_VMaxNorm(f);
		N_VDestroy(f);
		if (flag >= 0 && nrm < 1e-9 && zz[0] > 0 && isfinite(zz[2])) {
			out->u_mps = zz[0];
			out->v_mps = zz[1];
			out->helm_rad = zz[2];
			out->r_rad_s = r;
			out->stable = sim_steady_stable(x->m, out, uc);
			rc = 0;
		}
	}
	KINFree(&mem);
	SUNLinSolFree(LS);
	SUNMatDestroy(J);
	N_VDestroy(z);
	N_VDestroy(us);
	N_VDestroy(fs);
	return rc;
}

int sim_steady_stable(const hyd_model *m, const sim_steady *s, double uc)
{
	double x0[3] = {s->u_mps, s->v_mps, s->r_rad_s};
	double h[3] = {1e-5 * fmax(fabs(s->u_mps), 1), 1e-5, 1e-7};
	double J[3][3];
	for (int j = 0; j < 3; j++) {
		double xp[3], xm[3], ap[3], am[3];
		memcpy(xp, x0, sizeof xp);
		memcpy(xm, x0, sizeof xm);
		xp[j] += h[j];
		xm[j] -= h[j];
		hyd_accel(m, (hyd_state){xp[0], xp[1], xp[2]}, s->helm_rad, uc, ap);
		hyd_accel(m, (hyd_state){xm[0], xm[1], xm[2]}, s->helm_rad, uc, am);
		for (int i = 0; i < 3; i++)
			J[i][j] = (ap[i] - am[i]) / (2 * h[j]);
	}
	double tr = J[0][0] + J[1][1] + J[2][2];
	double minors = J[0][0] * J[1][1] - J[0][1] * J[1][0] +
			J[0][0] * J[2][2] - J[0][2] * J[2][0] +
			J[1][1] * J[2][2] - J[1][2] * J[2][1];
	double det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) -
		     J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
		     J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
	double a2 = -tr, a1 = minors, a0 = -det;
	return a2 > 0 && a0 > 0 && a2 * a1 > a0;
}

/* Walk from r = 0 in steps of dr until |helm| passes the maximum. */
static int walk(const sim_ctx *x, double uc, const sim_steady *start,
		double dr, sim_steady *buf, int max)
{
	int n = 0;
	sim_steady prev = *start;
	for (int i = 1; n < max; i++) {
		sim_steady s;
		if (sim_equilibrium(x, uc, dr * i, &prev, &s) < 0)
			break;
		buf[n++] = s;
		prev = s;
		if (fabs(s.helm_rad) > x->m->max_helm_rad)
			break;
	}
	return n;
}

/* The yaw rate on the stable branch whose side is `sign` at helm h. */
static double branch_r_at(const sim_curve *c, double h, double sign)
{
	for (int i = 0; i + 1 < c->n; i++) {
		const sim_steady *a = &c->p[i], *b = &c->p[i + 1];
		if (!a->stable || !b->stable || a->r_rad_s * sign <= 0)
			continue;
		if ((a->helm_rad - h) * (b->helm_rad - h) <= 0 &&
		    a->helm_rad != b->helm_rad)
			return a->r_rad_s + (b->r_rad_s - a->r_rad_s) *
						    (h - a->helm_rad) /
						    (b->helm_rad - a->helm_rad);
	}
	return NAN;
}

int sim_steady_curve(const sim_ctx *x, double uc, sim_curve *c)
{
	memset(c, 0, sizeof *c);
	sim_steady s0;
	if (sim_equilibrium(x, uc, 0, NULL, &s0) < 0)
		return -1;
	/* step in r' = r L / u of 0.004 */
	double dr = 0.004 * uc / x->m->L_m;
	enum { MAXP = 1000 };
	sim_steady *up = wh_xcalloc(MAXP, sizeof *up);
	sim_steady *dn = wh_xcalloc(MAXP, sizeof *dn);
	int nu = walk(x, uc, &s0, dr, up, MAXP);
	int nd = walk(x, uc, &s0, -dr, dn, MAXP);
	c->n = nu + nd + 1;
	c->p = wh_xcalloc((size_t)c->n, sizeof *c->p);
	int k = 0;
	for (int i = nd - 1; i >= 0; i--)
		c->p[k++] = dn[i];
	c->p[k++] = s0;
	for (int i = 0; i < nu; i++)
		c->p[k++] = up[i];
	free(up);
	free(dn);

	/* folds: extrema of helm(r), refined by a parabola through 3 points */
	for (int i = 1; i + 1 < c->n && c->n_folds < 4; i++) {
		double h0 = c->p[i - 1].helm_rad, h1 = c->p[i].helm_rad,
		       h2 = c->p[i + 1].helm_rad;
		if ((h1 - h0) * (h2 - h1) < 0) {
			double den = h0 - 2 * h1 + h2;
			double off = den != 0 ? 0.5 * (h0 - h2) / den : 0;
			double r = c->p[i].r_rad_s + off * dr;
			double hf = h1 - 0.25 * (h0 - h2) * off;
			c->fold_helm_rad[c->n_folds] = hf;
			c->fold_r_rad_s[c->n_folds++] = r;
		}
	}
	c->stable = c->n_folds == 0;
	if (c->n_folds >= 2) {
		double a = c->fold_helm_rad[0], b = c->fold_helm_rad[1];
		c->loop_width_rad = fabs(a - b);
		double centre = 0.5 * (a + b);
		c->loop_height_rad_s =
			branch_r_at(c, centre, 1) - branch_r_at(c, centre, -1);
	}
	return 0;
}
