/*
 * linear.c - straight-line stability by the linear theory of Appendix 3:
 * the characteristic equation a l^2 + b l + c = 0 (A3.45) with its
 * coefficients (A3.46), the eigenvalues (A3.47), the criterion c > 0
 * (A3.51), and for a stable ship the linear steady turning radius and drift
 * angle of A3/2.9.
 *
 * The derivatives come from the model itself, not from coefficient names:
 * Y'v = (dY/dv) / (rho/2 L^2 U), Y'r = (dY/dr) / (rho/2 L^3 U),
 * N'v = (dN/dv) / (rho/2 L^3 U), N'r = (dN/dr) / (rho/2 L^4 U),
 * Y'delta = (dY/ddelta) / (rho/2 L^2 U^2), N'delta with one more L, all at
 * u = u_c = U (eta = 1, where every (eta - 1) term vanishes), so a cubic
 * model linearises the same way as the Guide's quadratic one.
 */
#include "sim/integ.h"

#include <math.h>
#include <string.h>

/* d(force eq)/d(var) at straight motion; var 0: v, 1: r, 2: delta */
static double deriv(const hyd_model *m, double U, double rpm, int eq, int var)
{
	/* small steps: a |v| term's v|v| has a zero derivative at 0 that a
	 * central difference sees as the step itself (its error ~ Y'v|v| h') */
	double h[3] = {1e-6 * U, 1e-6 * U / m->L_m, 1e-6};
	double f_p[3], f_m[3];
	hyd_state sp = {U, var == 0 ? h[0] : 0, var == 1 ? h[1] : 0};
	hyd_state sm = {U, var == 0 ? -h[0] : 0, var == 1 ? -h[1] : 0};
	/* delta here is Appendix 3's (ITTC: +delta turns to port), whatever
	 * the model's own: delta = -helm, a +delta step is a -helm step */
	hyd_forces(m, sp, var == 2 ? -h[2] : 0, rpm, f_p);
	hyd_forces(m, sm, var == 2 ? h[2] : 0, rpm, f_m);
	return (f_p[eq] - f_m[eq]) / (2 * h[var]);
}

int sim_linearise(const sim_ctx *x, double U, sim_linear *o)
{
	const hyd_model *m = x->m;
	memset(o, 0, sizeof *o);
	double L = m->L_m, q = 0.5 * m->rho;
	o->m = m->mass_kg / (q * L * L * L);
	o->iz = m->iz_kg_m2 / (q * pow(L, 5));
	o->xg = m->x_cg_m / L;
	o->yvdot = hyd_added_mass_prime(m, HYD_Y, HYD_ACC_V);
	o->yrdot = hyd_added_mass_prime(m, HYD_Y, HYD_ACC_R);
	o->nvdot = hyd_added_mass_prime(m, HYD_N, HYD_ACC_V);
	o->nrdot = hyd_added_mass_prime(m, HYD_N, HYD_ACC_R);
	/* at the shaft speed of straight running at U */
	double rpm = hyd_rpm_for_speed(m, U);
	o->yv = deriv(m, U, rpm, HYD_Y, 0) / (q * L * L * U);
	o->yr = deriv(m, U, rpm, HYD_Y, 1) / (q * pow(L, 3) * U);
	o->nv = deriv(m, U, rpm, HYD_N, 0) / (q * pow(L, 3) * U);
	o->nr = deriv(m, U, rpm, HYD_N, 1) / (q * pow(L, 4) * U);
	o->yd = deriv(m, U, rpm, HYD_Y, 2) / (q * L * L * U * U);
	o->nd = deriv(m, U, rpm, HYD_N, 2) / (q * pow(L, 3) * U * U);

	double mx = o->m * o->xg;
	o->a = (o->m - o->yvdot) * (o->iz - o->nrdot) -
	       (o->yrdot - mx) * (o->nvdot - mx);
	o->b = -(o->m - o->yvdot) * (o->nr - mx) - (o->nvdot - mx) * (o->yr - o->m) -
	       (o->yrdot - mx) * o->nv - (o->iz - o->nrdot) * o->yv;
	o->c = o->yv * (o->nr - mx) - (o->yr - o->m) * o->nv; /* (A3.46) */
	double D = o->b * o->b - 4 * o->a * o->c;              /* (A3.47) */
	for (int i = 0; i < 2; i++) {
		double sgn = i == 0 ? 1 : -1;
		if (D >= 0) {
			o->lambda_re[i] = (-o->b + sgn * sqrt(D)) / (2 * o->a);
			o->lambda_im[i] = 0;
		} else {
			o->lambda_re[i] = -o->b / (2 * o->a);
			o->lambda_im[i] = sgn * sqrt(-D) / (2 * o->a);
		}
		o->lambda_s[i] = o->lambda_re[i] * U / L;
	}
	o->stable = o->a > 0 && o->b > 0 && o->c > 0; /* (A3.51) */
	/* A3/2.9 holds for small rudder angles only (its cautionary note):
	 * give the linear turn at 1 deg, R scaling as 1/delta */
	o->rudder_rad = WH_DEG_RAD;
	o->radius_L = o->drift_deg = NAN;
	double den = o->nv * o->yd - o->yv * o->nd;
	if (o->stable && den != 0) {
		double d = o->rudder_rad; /* A3/2.9 */
		o->radius_L = fabs(o->c / (d * den));
		o->drift_deg = wh_rad2deg(
			-d * (o->nd * (o->yr - o->m) - o->yd * o->nr) / o->c);
	}
	return 0;
}
