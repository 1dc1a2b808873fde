/*
 * test_mmg.c - the MMG standard method (src/model/mmg.c) against the
 * paper: its formulas evaluated here term by term as YY2015 writes them
 * (non-dimensional, with J and K_T), the self-propulsion point, the
 * KVLCC2's figures beside the published ones, and Froude similarity (the
 * sample scaled to a 7 m model gives the same non-dimensional figures).
 *
 * YY2015: H. Yasukawa, Y. Yoshimura, J Mar Sci Technol 20 (2015) 37-52.
 * Every expected figure below is the paper's printed value (Tables 4-6,
 * as docs/model.md section 17 lists them); the tolerances are the ones
 * that section argues from the paper's own simulation-to-test agreement.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/app.h"

static void near_frac(const char *what, double got, double want, double frac)
{
	if (!(fabs(got - want) <= fabs(want) * frac)) {
		print_error("%s: got %.6g, want %.6g (tolerance %.3g %%)\n", what,
			    got, want, 100 * frac);
		fail();
	}
}

static void near_abs(const char *what, double got, double want, double tol)
{
	if (!(fabs(got - want) <= tol)) {
		print_error("%s: got %.6g, want %.6g (tolerance %.3g)\n", what, got,
			    want, tol);
		fail();
	}
}

typedef struct ship {
	vsl_vessel *v;
	hyd_model m;
	sim_ctx x;
	wh_diag d;
} ship;

static int load(ship *s, const char *path)
{
	wh_diag_init(&s->d);
	s->v = vsl_load(path, &s->d);
	if (!s->v) {
		wh_diag_print(&s->d, stderr);
		return -1;
	}
	if (hyd_build(s->v, &s->v->conditions[0], &s->m, &s->d) < 0)
		return -1;
	return sim_ctx_init(&s->x, s->v, &s->v->conditions[0], &s->m, &s->d);
}

static void unload(ship *s)
{
	sim_ctx_free(&s->x);
	hyd_free(&s->m);
	vsl_free(s->v);
	wh_diag_free(&s->d);
}

/* ---- the formulas, as the paper writes them ---------------------------- */

/* X, Y, N_m of YY2015 Eqs. 8-26 (hull, propeller, rudder; not the added
 * masses' terms) for the sample's parameters, ahead (n > 0) only. */
static void paper_forces(const vsl_vessel *v, const vsl_condition *c,
			 double u, double vm, double r, double delta, double n,
			 double out[3])
{
	const double *k = c->mmg->val;
	double rho = HYD_RHO_KG_M3, L = v->lpp_m;
	double d = 0.5 * (c->draft_fwd_m + c->draft_aft_m);
	double U = sqrt(u * u + vm * vm);
	double vp = vm / U, rp = r * L / U; /* v'_m, r' */
	double XHp = -k[VSL_MMG_R0] + k[VSL_MMG_XVV] * vp * vp +
		     k[VSL_MMG_XVR] * vp * rp + k[VSL_MMG_XRR] * rp * rp +
		     k[VSL_MMG_XVVVV] * pow(vp, 4);
	double YHp = k[VSL_MMG_YV] * vp + k[VSL_MMG_YR] * rp +
		     k[VSL_MMG_YVVV] * pow(vp, 3) +
		     k[VSL_MMG_YVVR] * vp * vp * rp +
		     k[VSL_MMG_YVRR] * vp * rp * rp + k[VSL_MMG_YRRR] * pow(rp, 3);
	double NHp = k[VSL_MMG_NV] * vp + k[VSL_MMG_NR] * rp +
		     k[VSL_MMG_NVVV] * pow(vp, 3) +
		     k[VSL_MMG_NVVR] * vp * vp * rp +
		     k[VSL_MMG_NVRR] * vp * rp * rp + k[VSL_MMG_NRRR] * pow(rp, 3);
	double q = 0.5 * rho * L * d * U * U;
	/* propeller: beta = tan^-1(-v_m/u), beta_P = beta - x'_P r',
	 * (1 - w_P) = (1 - w_P0)(1 + (1 - exp(-C1 |beta_P|))(C2 - 1)) */
	double beta = atan(-vm / u);
	double bP = beta - k[VSL_MMG_XP] * rp;
	double C2 = bP > 0 ? k[VSL_MMG_C2_PLUS] : k[VSL_MMG_C2_MINUS];
	double wP = 1 - (1 - k[VSL_MMG_WP0]) *
			       (1 + (1 - exp(-k[VSL_MMG_C1] * fabs(bP))) * (C2 - 1));
	double D = v->propellers.diameter_m;
	double J = u * (1 - wP) / (n * D);
	double KT = k[VSL_MMG_K0] + k[VSL_MMG_K1] * J + k[VSL_MMG_K2] * J * J;
	double T = rho * n * n * pow(D, 4) * KT;
	double XP = (1 - k[VSL_MMG_TP]) * T;
	/* rudder */
	double eta = D / v->rudder.span_m;
	double uR = k[VSL_MMG_EPSILON] * u * (1 - wP) *
		    sqrt(eta * pow(1 + k[VSL_MMG_KAPPA] *
					       (sqrt(1 + 8 * KT / (WH_PI * J * J)) - 1),
				   2) +
			 (1 - eta));
	double bR = beta - k[VSL_MMG_LR] * rp;
	double gR = bR > 0 ? k[VSL_MMG_GAMMA_PLUS] : k[VSL_MMG_GAMMA_MINUS];
	double vR = U * gR * bR;
	double aR = delta - atan(vR / uR);
	double FN = 0.5 * rho * v->rudder.area_m2 * (uR * uR + vR * vR) *
		    k[VSL_MMG_F_ALPHA] * sin(aR);
	out[0] = q * XHp + XP - (1 - k[VSL_MMG_TR]) * FN * sin(delta);
	out[1] = q * YHp - (1 + k[VSL_MMG_AH]) * FN * cos(delta);
	out[2] = q * L * NHp -
		 (k[VSL_MMG_XR] + k[VSL_MMG_AH] * k[VSL_MMG_XH]) * L * FN *
			 cos(delta);
}

static ship kv, l7;

/* The sample's value of parameter k as the file gives it (not the built
 * model's copy), and the dimensional constants from its particulars. */
static double val(int k)
{
	return kv.v->conditions[0].mmg->val[k];
}
static double draft_m(void)
{
	const vsl_condition *c = &kv.v->conditions[0];
	return 0.5 * (c->draft_fwd_m + c->draft_aft_m);
}
/* (1 - t_P) T - R at shaft speed n, speed U in straight running, from
 * the paper's K_T(J), J = U (1 - w_P0) / (n D) */
static double surplus(double n, double U)
{
	double rho = HYD_RHO_KG_M3, D = kv.v->propellers.diameter_m;
	double J = U * (1 - val(VSL_MMG_WP0)) / (n * D);
	double KT = val(VSL_MMG_K0) + val(VSL_MMG_K1) * J + val(VSL_MMG_K2) * J * J;
	double R = val(VSL_MMG_R0) * 0.5 * rho * kv.v->lpp_m * draft_m() * U * U;
	return (1 - val(VSL_MMG_TP)) * rho * n * n * pow(D, 4) * KT - R;
}

static int setup(void **state)
{
	return load(&kv, "samples/kvlcc2.yaml") || load(&l7, "tests/ships/kvlcc2-l7.yaml");
}

static int teardown(void **state)
{
	unload(&kv);
	unload(&l7);
	return 0;
}

/* The model's forces are the paper's formulas, in turns both ways, with
 * drift of either sign (both branches of C2 and gamma_R). */
static void test_forces_are_the_papers(void **state)
{
	const hyd_mmg *p = &kv.m.mmg;
	const double cases[][5] = {
		/* u, v, r, delta (deg), rpm */
		{7.5, -0.6, 0.004, 35, 73.7},
		{7.5, 0.6, -0.004, -35, 73.7},
		{5.0, -1.2, 0.008, 20, 60},
		{6.0, 0.3, 0.006, -10, 80},
		{7.9, 0.0, 0.0, 5, 73.7},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		const double *q = cases[i];
		double f[3], want[3], delta = wh_deg2rad(q[3]);
		/* the helm is the paper's delta (delta > 0 turns to starboard) */
		hyd_forces(&kv.m, (hyd_state){q[0], q[1], q[2]}, delta, q[4], f);
		paper_forces(kv.v, &kv.v->conditions[0], q[0], q[1], q[2], delta,
			     q[4] / 60, want);
		/* hyd_forces holds the added masses' m_y v r and -m_x u r too:
		 * m_x = m'_x rho/2 L^2 d, from the file */
		double q2 = 0.5 * HYD_RHO_KG_M3 * kv.v->lpp_m * kv.v->lpp_m * draft_m();
		want[0] += val(VSL_MMG_MY) * q2 * q[1] * q[2];
		want[1] -= val(VSL_MMG_MX) * q2 * q[0] * q[2];
		double scale = 0.5 * HYD_RHO_KG_M3 * kv.v->lpp_m * p->d_m * q[0] * q[0];
		for (int e = 0; e < 3; e++)
			near_abs(e == 0 ? "X" : e == 1 ? "Y" : "N",
				 f[e] / (scale * (e == 2 ? kv.v->lpp_m : 1)),
				 want[e] / (scale * (e == 2 ? kv.v->lpp_m : 1)), 1e-12);
	}
}

/* Straight running: at the rpm hyd_rpm_for_speed gives, thrust balances
 * resistance (X = 0 with the wake at w_P0: at beta_P = 0 Eq. 16 is
 * (1 - w_P) = (1 - w_P0) exactly), and the inverse gives the speed back. */
static void test_self_propulsion_point(void **state)
{
	const double kn[] = {5, 10, 15.5, 18};
	for (size_t i = 0; i < sizeof kn / sizeof kn[0]; i++) {
		double U = kn[i] * WH_KN_MPS;
		double rpm = hyd_rpm_for_speed(&kv.m, U);
		assert_true(rpm > 0);
		double f[3];
		hyd_forces(&kv.m, (hyd_state){U, 0, 0}, 0, rpm, f);
		double R = val(VSL_MMG_R0) * 0.5 * HYD_RHO_KG_M3 * kv.v->lpp_m * draft_m() * U * U;
		near_abs("X / R at the self-propulsion point", f[HYD_X] / R, 0, 1e-12);
		near_abs("Y", f[HYD_Y], 0, 1e-9 * R);
		near_frac("speed back from rpm", hyd_speed_for_rpm(&kv.m, rpm), U, 1e-12);
		/* the resistance R'0 rho/2 L d U^2 against (1 - t_P) T with the
		 * paper's K_T(J): zero at that rpm */
		near_abs("(1 - t_P) T - R, of R", surplus(rpm / 60, U) / R, 0, 1e-10);
		/* and the rpm a bisection of the same balance finds here */
		double lo = 0.01, hi = 10;
		for (int k = 0; k < 200; k++) {
			double mid = 0.5 * (lo + hi);
			if (surplus(mid, U) < 0)
				lo = mid;
			else
				hi = mid;
		}
		near_frac("rpm by bisection", rpm, 60 * 0.5 * (lo + hi), 1e-9);
	}
}

/* Astern (n < 0) the file's second-quadrant K_T; at n = 0 the propeller
 * is a drag k2 rho D^2 u_P^2 (the limit of rho n^2 D^4 K_T(J)). */
static void test_thrust_quadrants(void **state)
{
	const hyd_mmg *p = &kv.m.mmg;
	double D = p->D_m, uP = 5.0, rho = kv.m.rho;
	near_frac("n = 0", hyd_mmg_thrust(p, rho, 0, uP), val(VSL_MMG_K2) * rho * D * D * uP * uP, 1e-12);
	/* continuous in n through 0: ahead and astern meet in the drag */
	near_frac("n -> 0 from astern", hyd_mmg_thrust(p, rho, -1e-9, uP),
		  hyd_mmg_thrust(p, rho, 1e-9, uP), 1e-6);
	double n = -1.0, J = uP / (n * D);
	double KT = val(VSL_MMG_K0_ASTERN) + val(VSL_MMG_K1_ASTERN) * J + val(VSL_MMG_K2) * J * J;
	near_frac("astern", hyd_mmg_thrust(p, rho, n, uP), rho * n * n * pow(D, 4) * KT, 1e-12);
	assert_true(hyd_mmg_thrust(p, rho, n, uP) < 0);
}

/* Added masses into the Guide's prime system for Appendix 3's analysis. */
static void test_added_mass_prime(void **state)
{
	double L = kv.v->lpp_m, d = draft_m();
	/* m'_y over rho/2 L^2 d is Y'vdot = -m'_y d / L over rho/2 L^3 */
	near_frac("Yvdot", hyd_added_mass_prime(&kv.m, HYD_Y, HYD_ACC_V), -val(VSL_MMG_MY) * d / L, 1e-12);
	near_frac("Nrdot", hyd_added_mass_prime(&kv.m, HYD_N, HYD_ACC_R), -val(VSL_MMG_JZ) * d / L, 1e-12);
	near_frac("Xudot", hyd_added_mass_prime(&kv.m, HYD_X, HYD_ACC_U), -val(VSL_MMG_MX) * d / L, 1e-12);
	assert_true(hyd_added_mass_prime(&kv.m, HYD_Y, HYD_ACC_R) == 0);
}

/* ---- figures ------------------------------------------------------------ */

typedef struct figs {
	double adv_L[2], td_L[2];       /* starboard, port */
	double z10[2], z20;             /* 10/10 first, second; 20/20 first (stbd) */
} figs;

static void measure(ship *s, figs *o)
{
	const vsl_condition *c = &s->v->conditions[0];
	double mid = -c->x_cg_m, L = s->v->lpp_m;
	for (int k = 0; k < 2; k++) {
		sim_run run;
		assert_int_equal(sim_turning(&s->x, k ? -1 : 1, &run), 0);
		meas_traj at;
		meas_traj_at_point(&run.traj, mid, &at);
		meas_turning f;
		assert_int_equal(meas_turning_circle(&at, &f), 0);
		o->adv_L[k] = f.advance_m / L;
		o->td_L[k] = f.tactical_diameter_m / L;
		meas_traj_free(&at);
		meas_traj_free(&run.traj);
	}
	for (int a = 10; a <= 20; a += 10) {
		sim_run run;
		assert_int_equal(sim_zigzag(&s->x, 1, wh_deg2rad(a), &run), 0);
		meas_zigzag_fig f;
		assert_int_equal(meas_zigzag(&run.traj, wh_deg2rad(a), &f), 0);
		if (a == 10) {
			o->z10[0] = wh_rad2deg(f.first_overshoot_rad);
			o->z10[1] = wh_rad2deg(f.second_overshoot_rad);
		} else {
			o->z20 = wh_rad2deg(f.first_overshoot_rad);
		}
		meas_traj_free(&run.traj);
	}
}

/* Full scale against YY2015 Table 6 (its full-scale simulation): advance
 * and tactical diameter of the 35 deg turns within 5 % (docs/model.md
 * section 17: the paper's simulations against its free-running tests
 * differ by up to 6 %). */
static void test_full_scale_table6(void **state)
{
	figs f;
	measure(&kv, &f);
	print_message("KVLCC2 full scale: advance %.3f / %.3f L, TD %.3f / %.3f L "
		      "(starboard / port); YY2015 Table 6: 3.62 / 3.56, 3.71 / 3.59\n",
		      f.adv_L[0], f.adv_L[1], f.td_L[0], f.td_L[1]);
	near_frac("advance, starboard", f.adv_L[0], 3.62, 0.05);
	near_frac("advance, port", f.adv_L[1], 3.56, 0.05);
	near_frac("tactical diameter, starboard", f.td_L[0], 3.71, 0.05);
	near_frac("tactical diameter, port", f.td_L[1], 3.59, 0.05);
}

/* The 7 m model with the paper's model-scale values against YY2015
 * Tables 4 and 5 (its simulations of the L7 model): advances within 6 %
 * and overshoots within 2 deg (the paper's simulations differ from its
 * free-running tests by up to 6 % and 6 deg); the tactical diameters
 * within 8 %, beyond the paper's own agreement: docs/model.md section 17
 * says why that gap is not explained. */
static void test_l7_tables4_5(void **state)
{
	figs f;
	measure(&l7, &f);
	print_message("KVLCC2 L7: advance %.3f / %.3f L, TD %.3f / %.3f L; "
		      "10/10 %.2f, %.2f deg; 20/20 %.2f deg; YY2015 Tables 4, 5: "
		      "3.31 / 3.26, 3.36 / 3.26; 5.2, 15.8; 10.9\n",
		      f.adv_L[0], f.adv_L[1], f.td_L[0], f.td_L[1], f.z10[0],
		      f.z10[1], f.z20);
	near_frac("advance, starboard", f.adv_L[0], 3.31, 0.06);
	near_frac("advance, port", f.adv_L[1], 3.26, 0.06);
	near_frac("tactical diameter, starboard", f.td_L[0], 3.36, 0.08);
	near_frac("tactical diameter, port", f.td_L[1], 3.26, 0.08);
	near_abs("10/10 first overshoot", f.z10[0], 5.2, 2.0);
	near_abs("10/10 second overshoot", f.z10[1], 15.8, 2.0);
	near_abs("20/20 first overshoot", f.z20, 10.9, 2.0);
}

/* The factor a figure of key `key` (meas_field) scales by from the 7 m
 * model to the ship, by its unit: lengths lambda, times and speeds
 * sqrt(lambda), yaw rates and rpm 1 / sqrt(lambda), angles and ship
 * lengths 1.  *unit: the ship's own unit of that quantity, for the
 * absolute floor of the comparison. */
static double froude_factor(const meas_field *fd, const char *key, double lam,
			    double L, double U, double *unit)
{
	char stem[64];
	snprintf(stem, sizeof stem, "%s", key);
	char *dot = strchr(stem, '.');
	if (dot)
		*dot = 0; /* time_to_heading_s.90: the stem holds the unit */
	size_t n = strlen(stem);
#define ENDS(sfx) (n >= strlen(sfx) && !strcmp(stem + n - strlen(sfx), sfx))
	double s = sqrt(lam);
	if (fd->conv == MEAS_PER_L || fd->conv == MEAS_DEG || ENDS("_deg"))
		return *unit = 1, 1;
	if (fd->conv == MEAS_KN || ENDS("_kn"))
		return *unit = U, s;
	if (ENDS("_rad_s"))
		return *unit = U / L, 1 / s;
	if (ENDS("_rpm"))
		return *unit = 60 * U / L, 1 / s;
	if (ENDS("_s"))
		return *unit = L / U, s;
	if (ENDS("_m"))
		return *unit = L, lam;
#undef ENDS
	print_error("%s: no unit known for the Froude comparison\n", key);
	fail();
	return 1;
}

/* Froude similarity: tests/ships/kvlcc2-froude.yaml is the sample scaled
 * to 7 m by Froude's law (checked here first), and gives every figure of
 * every run the full-scale sample gives, non-dimensionally, within 0.5 %
 * (or 0.05 % of the ship's own unit of that quantity, for figures near
 * zero such as a residual yaw rate): the model and the manoeuvres hold no
 * full-scale number.  Frictional scale effects are outside the model. */
static void test_froude_similarity(void **state)
{
	ship sm;
	assert_int_equal(load(&sm, "tests/ships/kvlcc2-froude.yaml"), 0);
	const vsl_vessel *a = kv.v, *b = sm.v;
	const vsl_condition *ca = &a->conditions[0], *cb = &b->conditions[0];
	double lam = a->lpp_m / b->lpp_m, s = sqrt(lam);
	near_frac("lambda", lam, 320.0 / 7.0, 1e-12);
	/* the file is the sample scaled */
	near_frac("displacement", cb->displacement_kg * lam * lam * lam, ca->displacement_kg, 1e-9);
	near_frac("draft", cb->draft_fwd_m * lam, ca->draft_fwd_m, 1e-9);
	near_frac("x_cg", cb->x_cg_m * lam, ca->x_cg_m, 1e-9);
	near_frac("k_zz", cb->k_zz_m * lam, ca->k_zz_m, 1e-9);
	near_frac("test speed", cb->test_speed_mps * s, ca->test_speed_mps, 1e-9);
	near_frac("rudder area", b->rudder.area_m2 * lam * lam, a->rudder.area_m2, 1e-9);
	near_frac("rudder span", b->rudder.span_m * lam, a->rudder.span_m, 1e-9);
	near_frac("rudder rate", b->rudder.rate_rad_s / s, a->rudder.rate_rad_s, 1e-9);
	near_frac("propeller", b->propellers.diameter_m * lam, a->propellers.diameter_m, 1e-9);
	near_frac("reverse rpm", b->engine.reverse_rpm / s, a->engine.reverse_rpm, 1e-9);
	near_frac("time to stop", b->engine.time_to_stop_s * s, a->engine.time_to_stop_s, 1e-9);
	near_frac("output interval", b->sim.output_interval_s * s, a->sim.output_interval_s, 1e-9);
	near_frac("approach", b->sim.approach_s * s, a->sim.approach_s, 1e-9);
	assert_int_equal(a->n_orders, b->n_orders);
	for (int i = 0; i < a->n_orders; i++)
		near_frac("order rpm", b->orders[i].rpm / s, a->orders[i].rpm, 1e-9);
	for (int j = 0; j < VSL_MMG_N; j++)
		assert_true(cb->mmg->val[j] == ca->mmg->val[j] ||
			    (isnan(cb->mmg->val[j]) && isnan(ca->mmg->val[j])));

	app_sim fa, fb;
	assert_int_equal(app_simulate_q(kv.v, 1, &fa), 0);
	assert_int_equal(app_simulate_q(sm.v, 1, &fb), 0);
	const meas_figures *A = &fa.figs[0], *B = &fb.figs[0];
	double L = a->lpp_m, U = ca->test_speed_mps;
	int compared = 0;
	assert_int_equal(A->n_runs, B->n_runs);
	for (int i = 0; i < A->n_runs; i++) {
		const meas_run_fig *ra = &A->runs[i], *rb = &B->runs[i];
		assert_string_equal(ra->run.name, rb->run.name);
		assert_int_equal(ra->measured, rb->measured);
		for (const meas_field *fd = ra->run.m->fields; fd->key; fd++) {
			if (fd->conv == MEAS_ERROR || fd->conv == MEAS_BOOL ||
			    fd->conv == MEAS_EXECUTES)
				continue;
			double va = meas_field_value(A, ra, fd);
			double vb = meas_field_value(B, rb, fd);
			if (!isfinite(va) && !isfinite(vb))
				continue;
			double unit, k = froude_factor(fd, fd->key, lam, L, U, &unit);
			double tol = fmax(0.005 * fabs(va), 0.0005 * unit);
			if (!(fabs(vb * k - va) <= tol)) {
				print_error("%s.%s: full scale %.6g, the 7 m model's %.6g "
					    "scaled %.6g (tolerance %.3g)\n", ra->run.name,
					    fd->key, va, vb, vb * k, tol);
				fail();
			}
			compared++;
		}
		for (int e = 0; e < ra->n_execute && e < rb->n_execute; e++)
			near_abs("execute time", rb->execute_s[e] * s, ra->execute_s[e],
				 fmax(0.005 * ra->execute_s[e], 0.0005 * L / U));
	}
	assert_int_equal(A->n_spiral, B->n_spiral);
	for (int i = 0; i < A->n_spiral; i++)
		near_abs("spiral: steady yaw rate", B->spiral[i].r_rad_s / s,
			 A->spiral[i].r_rad_s,
			 fmax(0.005 * fabs(A->spiral[i].r_rad_s), 0.0005 * U / L));
	print_message("Froude: %d figures of %d runs and %d spiral points agree\n",
		      compared, A->n_runs, A->n_spiral);
	assert_true(compared > 100);
	app_sim_free(&fa);
	app_sim_free(&fb);
	unload(&sm);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_forces_are_the_papers),
		cmocka_unit_test(test_self_propulsion_point),
		cmocka_unit_test(test_thrust_quadrants),
		cmocka_unit_test(test_added_mass_prime),
		cmocka_unit_test(test_full_scale_table6),
		cmocka_unit_test(test_l7_tables4_5),
		cmocka_unit_test(test_froude_similarity),
	};
	return cmocka_run_group_tests(tests, setup, teardown);
}
