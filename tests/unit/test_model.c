/*
 * test_model.c - the model against the Guide's formulas: term names and
 * their prime-system scaling (docs/model.md section 1, A3.59/A3.68/A3.76), the
 * thrust-resistance regions (A3.55) at their boundaries and near u = 0,
 * the crash-stop rpm schedule (Appendix 1 3.8 with Table 1's engine, and
 * its run-down scaled by the approach speed) and u_c from rpm.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "model/model.h"

#define L_M 349.8
#define RHO 1025.0

static vsl_tr_set sample_sets[4] = {
	{1, 2.032, -0.001331, -0.001011, 0.001827, {1, 1}},
	{1, 0, -0.000894, -0.000649, 0.001543, {2, 1}},
	{1, -1, -0.000894, 0.001016, 0.0000004, {3, 1}},
	{0, 0, -0.001722, -0.000619, -0.000813, {4, 1}},
};

static vsl_engine_order orders[2] = {
	{.name = "full sea", .rpm = 87, .speed_loaded_mps = 15 * WH_KN_MPS,
	 .time_to_stop_s = NAN, .time_to_full_reverse_s = NAN},
	{.name = "half ahead", .rpm = 43.5, .speed_loaded_mps = 7.5 * WH_KN_MPS,
	 .time_to_stop_s = NAN, .time_to_full_reverse_s = NAN},
};

/* A vessel with one condition holding the given coefficients. */
static void make(vsl_vessel *v, vsl_condition *c, vsl_coef *k, int nk)
{
	memset(v, 0, sizeof *v);
	memset(c, 0, sizeof *c);
	v->path = "test.yaml";
	v->lpp_m = L_M;
	v->rudder.max_angle_rad = wh_deg2rad(35);
	v->rudder.rate_rad_s = 0.04;
	v->engine.ncr_rpm = 87;
	v->engine.mcr_rpm = 93;
	v->engine.reverse_rpm = 65;
	v->engine.time_to_stop_s = 420;
	v->engine.time_to_full_reverse_s = 120;
	v->engine.camshaft_reversal_s = 10;
	v->engine.reaction_delay_s = 10;
	v->orders = orders;
	v->n_orders = 2;
	snprintf(c->name, sizeof c->name, "full load");
	c->displacement_kg = 355600e3;
	c->k_zz_m = 0.25 * L_M;
	c->test_speed_mps = 15 * WH_KN_MPS;
	c->coefs = k;
	c->n_coefs = nk;
	c->tr_sets = sample_sets;
	c->n_tr_sets = 4;
	v->conditions = c;
	v->n_conditions = 1;
}

static void parse_ok(const char *name, hyd_eq eq, int nv, int nr, int lp,
		     int up)
{
	hyd_term t;
	char why[200];
	assert_int_equal(hyd_term_parse(name, &t, why, sizeof why), 0);
	assert_int_equal(t.eq, eq);
	assert_int_equal(t.nv, nv);
	assert_int_equal(t.nr, nr);
	assert_int_equal(t.l_power, lp);
	assert_int_equal(t.u_power, up);
}

static void test_term_names_scaling(void **state)
{
	/* (A3.68): L^2 u Y'v v, L^3 u Y'r r, L^2 Y'v|v| v|v|, L^3 Y'v|r| v|r|,
	 * L^2 u^2 Y'delta delta, L^3 u Y'delta|r| delta|r| */
	parse_ok("Yv", HYD_Y, 1, 0, 2, 1);
	parse_ok("Yr", HYD_Y, 0, 1, 3, 1);
	parse_ok("Yvav", HYD_Y, 2, 0, 2, 0);
	parse_ok("Yvar", HYD_Y, 1, 1, 3, 0);
	parse_ok("Yd", HYD_Y, 0, 0, 2, 2);
	parse_ok("Ydar", HYD_Y, 0, 1, 3, 1);
	parse_ok("Ystar", HYD_Y, 0, 0, 2, 2);
	/* (A3.76): L^4 u N'r r, L^3 u N'v v, L^5 N'r|r| r|r|, L^4 N'|v|r */
	parse_ok("Nr", HYD_N, 0, 1, 4, 1);
	parse_ok("Nv", HYD_N, 1, 0, 3, 1);
	parse_ok("Nrar", HYD_N, 0, 2, 5, 0);
	parse_ok("Navr", HYD_N, 1, 1, 4, 0);
	parse_ok("Nd", HYD_N, 0, 0, 3, 2);
	/* (A3.59): L^4 X'rr r^2, L^2 X'vv v^2, L^3 X'vr v r */
	parse_ok("Xrr", HYD_X, 0, 2, 4, 0);
	parse_ok("Xvv", HYD_X, 2, 0, 2, 0);
	parse_ok("Xvr", HYD_X, 1, 1, 3, 0);
	/* a cubic Abkowitz term: L^3 v^2 r / u */
	parse_ok("Yvvr", HYD_Y, 2, 1, 3, -1);
	parse_ok("Nrrr", HYD_N, 0, 3, 6, -1);
	hyd_term t;
	char why[200];
	assert_int_equal(hyd_term_parse("Xddee", &t, why, sizeof why), 0);
	assert_int_equal(t.eta_power, 2);
	assert_int_equal(t.eta_minus_one, 0);
	assert_int_equal(hyd_term_parse("Ydeta", &t, why, sizeof why), 0);
	assert_int_equal(t.eta_minus_one, 1);
	/* added masses: L^3 X'udot, L^3 Y'vdot, L^4 Y'rdot, L^4 N'vdot, L^5 */
	assert_int_equal(hyd_term_parse("Xudot", &t, why, sizeof why), 0);
	assert_int_equal(t.accel, HYD_ACC_U);
	assert_int_equal(t.l_power, 3);
	assert_int_equal(hyd_term_parse("Yrdot", &t, why, sizeof why), 0);
	assert_int_equal(t.l_power, 4);
	assert_int_equal(hyd_term_parse("Nvdot", &t, why, sizeof why), 0);
	assert_int_equal(t.l_power, 4);
	assert_int_equal(hyd_term_parse("Nrdot", &t, why, sizeof why), 0);
	assert_int_equal(t.l_power, 5);
}

static void test_term_names_refused(void **state)
{
	const char *bad[] = {"Zv", "Y", "Yvx", "Yaa", "Yveta eta", "Yvetaeta",
			     "Yastar", "Yae", "Yvvvvvvv", "Yu"};
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
		hyd_term t;
		char why[200] = "";
		assert_int_equal(hyd_term_parse(bad[i], &t, why, sizeof why), -1);
		assert_true(strlen(why) > 10);
	}
}

/* One term's force at a state, against the formula written out. */
static double force_of(const char *name, double coef, hyd_state s,
		       double helm, double uc, int eq)
{
	vsl_vessel v;
	vsl_condition c;
	vsl_coef k = {.value = coef};
	snprintf(k.name, sizeof k.name, "%s", name);
	make(&v, &c, &k, 1);
	hyd_model m;
	wh_diag d;
	wh_diag_init(&d);
	assert_int_equal(hyd_build(&v, &c, &m, &d), 0);
	double f[3];
	hyd_guide_forces(&m, s, helm, uc, f);
	double tr = eq == HYD_X ? hyd_thrust_resistance(&m, s.u_mps, uc) : 0;
	hyd_free(&m);
	wh_diag_free(&d);
	return f[eq] - tr;
}

static void test_term_values(void **state)
{
	double u = 6.0, v = -0.8, r = 0.004, uc = 7.7, helm = wh_deg2rad(20);
	double delta = -helm; /* the model's sign (ITTC) */
	double eta = uc / u, k = 0.5 * RHO;
	hyd_state s = {u, v, r};
	struct {
		const char *name;
		int eq;
		double want;
	} cases[] = {
		{"Yv", HYD_Y, k * pow(L_M, 2) * u * v},
		{"Yvar", HYD_Y, k * pow(L_M, 3) * v * fabs(r)},
		{"Navr", HYD_N, k * pow(L_M, 4) * fabs(v) * r},
		{"Ydar", HYD_Y, k * pow(L_M, 3) * u * delta * fabs(r)},
		{"Yveta", HYD_Y, k * pow(L_M, 2) * u * v * (eta - 1)},
		{"Yvaveta", HYD_Y, k * pow(L_M, 2) * v * fabs(v) * (eta - 1)},
		{"Ndeta", HYD_N, k * pow(L_M, 3) * u * u * delta * (eta - 1)},
		{"Xddee", HYD_X, k * pow(L_M, 2) * u * u * delta * delta * eta * eta},
		{"Xvveta", HYD_X, k * pow(L_M, 2) * v * v * (eta - 1)},
		{"Nstar", HYD_N, k * pow(L_M, 3) * u * u},
		{"Nstareta", HYD_N, k * pow(L_M, 3) * u * u * (eta - 1)},
		{"Yvvr", HYD_Y, k * pow(L_M, 3) * v * v * r / u},
		{"Nrrr", HYD_N, k * pow(L_M, 6) * r * r * r / u},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		double got = force_of(cases[i].name, 1e-3, s, helm, uc, cases[i].eq);
		double want = 1e-3 * cases[i].want;
		if (fabs(got - want) > 1e-9 * fabs(want)) {
			print_error("%s: %g, formula %g\n", cases[i].name, got, want);
			fail();
		}
	}
}

static void test_negative_u_powers_guarded(void **state)
{
	/* v|v|(eta-1) = v|v|(uc-u)/u: finite and continuous through u = 0 */
	double a = force_of("Yvaveta", 1e-3, (hyd_state){0, 0.5, 0}, 0, 5, HYD_Y);
	double b = force_of("Yvaveta", 1e-3, (hyd_state){1e-9, 0.5, 0}, 0, 5, HYD_Y);
	double c = force_of("Yvaveta", 1e-3, (hyd_state){-1e-9, 0.5, 0}, 0, 5, HYD_Y);
	assert_true(isfinite(a) && isfinite(b) && isfinite(c));
	assert_true(fabs(a - b) <= 1e-6 * fabs(a));
	assert_true(fabs(a - c) <= 1e-6 * fabs(a));
	/* the floor: below HYD_U_FLOOR_MPS it divides by the floor */
	double k = 0.5 * RHO * L_M * L_M * 1e-3;
	assert_true(fabs(a - k * 0.25 * 5 / HYD_U_FLOOR_MPS) < 1e-9 * fabs(a));
}

static hyd_model sample_model(vsl_vessel *v, vsl_condition *c)
{
	make(v, c, NULL, 0);
	hyd_model m;
	wh_diag d;
	wh_diag_init(&d);
	assert_int_equal(hyd_build(v, c, &m, &d), 0);
	assert_int_equal(d.warnings, 0); /* the sample's sets meet */
	wh_diag_free(&d);
	return m;
}

/* (A3.55) coefficient function a + b eta + c eta^2 of set i */
static double poly(int i, double eta)
{
	const vsl_tr_set *s = &sample_sets[i];
	return s->a + s->b * eta + s->c * eta * eta;
}

static void test_eta_regions(void **state)
{
	vsl_vessel v;
	vsl_condition c;
	hyd_model m = sample_model(&v, &c);
	double u = 5.0, k = 0.5 * RHO * L_M * L_M * u * u;
	/* each region uses its own set, on both sides of each boundary */
	struct {
		double eta;
		int set;
	} pts[] = {{3.0, 0}, {2.032, 0}, {2.0319, 1}, {1.0, 1}, {0.0, 1},
		   {-0.0001, 2}, {-1.0, 2}, {-1.0001, 3}, {-3.0, 3}};
	for (size_t i = 0; i < sizeof pts / sizeof pts[0]; i++) {
		double got = hyd_thrust_resistance(&m, u, pts[i].eta * u);
		double want = k * poly(pts[i].set, pts[i].eta);
		if (fabs(got - want) > 1e-9 * fabs(k)) {
			print_error("eta %g: %g, set %d gives %g\n", pts[i].eta, got,
				    pts[i].set + 1, want);
			fail();
		}
	}
	/* self-propulsion point: no force at eta = 1 */
	assert_true(fabs(hyd_thrust_resistance(&m, u, u)) < 1e-9 * k);
	/* continuity at the boundaries (docs/model.md section 2: to 6e-6 at eta = -1) */
	assert_true(fabs(poly(0, 2.032) - poly(1, 2.032)) < 2e-6);
	assert_true(fabs(poly(1, 0) - poly(2, 0)) < 1e-12);
	assert_true(fabs(poly(2, -1) - poly(3, -1)) < 7e-6);
	hyd_free(&m);
}

static void test_thrust_near_zero_speed(void **state)
{
	vsl_vessel v;
	vsl_condition c;
	hyd_model m = sample_model(&v, &c);
	double k = 0.5 * RHO * L_M * L_M;
	double uc_a = -5.6; /* astern thrust */
	/* u -> 0+: set 4 (eta -> -inf) tends to c4 uc^2 with no 1/u */
	double at0 = hyd_thrust_resistance(&m, 0, uc_a);
	assert_true(fabs(at0 - k * sample_sets[3].c * uc_a * uc_a) < 1e-9 * fabs(at0));
	double up = hyd_thrust_resistance(&m, 1e-7, uc_a);
	double dn = hyd_thrust_resistance(&m, -1e-7, uc_a);
	assert_true(fabs(up - at0) < 1e-5 * fabs(at0));
	assert_true(fabs(dn - at0) < 1e-5 * fabs(at0));
	/* ahead thrust: set 1 (eta -> +inf) */
	double uc_f = 7.7;
	double f0 = hyd_thrust_resistance(&m, 0, uc_f);
	assert_true(fabs(f0 - k * sample_sets[0].c * uc_f * uc_f) < 1e-9 * f0);
	assert_true(fabs(hyd_thrust_resistance(&m, 1e-7, uc_f) - f0) < 1e-5 * f0);
	/* no thrust: resistance opposes motion either way */
	assert_true(hyd_thrust_resistance(&m, 2, 0) < 0);
	assert_true(hyd_thrust_resistance(&m, -2, 0) > 0);
	assert_true(hyd_thrust_resistance(&m, 0, 0) == 0);
	/* finite everywhere on a grid through u = 0 */
	for (double u = -3; u <= 3; u += 0.25)
		for (double uc = -8; uc <= 8; uc += 0.5)
			assert_true(isfinite(hyd_thrust_resistance(&m, u, uc)));
	hyd_free(&m);
}

/* The breakpoints of s must be exactly (t[i], rpm[i]). */
static void schedule_is(const hyd_schedule *s, const double *t,
			const double *rpm, int n)
{
	assert_int_equal(s->n, n);
	for (int i = 0; i < n; i++) {
		if (s->t_s[i] != t[i] || s->rpm[i] != rpm[i])
			print_error("breakpoint %d: (%.17g s, %.17g rpm), want "
				    "(%g s, %g rpm)\n",
				    i, s->t_s[i], s->rpm[i], t[i], rpm[i]);
		assert_true(s->t_s[i] == t[i]);
		assert_true(s->rpm[i] == rpm[i]);
	}
}

static void test_crash_schedule(void **state)
{
	vsl_vessel v;
	vsl_condition c;
	make(&v, &c, NULL, 0);
	/* The Guide's engine: Table 1 (NCR 87 rpm, time to stop engine
	 * 7 min, time to achieve full reverse power from 0 rpm 2 min,
	 * camshaft 10 s, reverse rating 65 rpm) and Appendix 1 3.8 (10 s to
	 * comprehend the order). */
	v.engine.ncr_rpm = 87;
	v.engine.time_to_stop_s = 7 * 60;
	v.engine.time_to_full_reverse_s = 2 * 60;
	v.engine.camshaft_reversal_s = 10;
	v.engine.reaction_delay_s = 10;
	v.engine.reverse_rpm = 65;
	hyd_schedule s;
	/* From the test speed (the 15 kn of NCR): 87 rpm held to 10 s, 0 rpm
	 * at 7 min, the camshaft to 7 min 10 s, -65 rpm 2 min later (550 s),
	 * then held: exactly these numbers, so that Table 10 stands. */
	hyd_stop_from full = {87, 1.0, NAN, NAN};
	hyd_crash_schedule(&v, &full, &s);
	schedule_is(&s, (double[]){0, 10, 420, 430, 550},
		    (double[]){87, 87, 0, 0, -65}, 5);
	struct {
		double t, rpm;
	} p[] = {{0, 87},     {10, 87},  {215, 43.5}, {420, 0}, {425, 0},
		 {430, 0},    {490, -32.5}, {550, -65}, {2000, -65}};
	for (size_t i = 0; i < sizeof p / sizeof p[0]; i++)
		assert_true(fabs(hyd_schedule_rpm(&s, p[i].t) - p[i].rpm) < 1e-9);

	/* From half the test speed the propeller windmills half as long:
	 * the 410 s between the engine's answer and 0 rpm become 205 s; the
	 * reaction, the camshaft and the build-up to full astern are the
	 * engine's and stay. */
	hyd_stop_from half = {43.5, 0.5, NAN, NAN};
	hyd_crash_schedule(&v, &half, &s);
	schedule_is(&s, (double[]){0, 10, 215, 225, 345},
		    (double[]){43.5, 43.5, 0, 0, -65}, 5);
	/* from (nearly) dead in the water the shaft stops when the engine
	 * answers */
	hyd_stop_from none = {5, 0.0, NAN, NAN};
	hyd_crash_schedule(&v, &none, &s);
	schedule_is(&s, (double[]){0, 10, 10, 20, 140},
		    (double[]){5, 5, 0, 0, -65}, 5);

	/* The later the shaft stops, the faster the approach; full astern
	 * follows the stop of the shaft by the same 130 s from any speed. */
	double t0_before = 0;
	for (int k = 0; k <= 20; k++) {
		hyd_stop_from f = {87 * k / 20.0, k / 20.0, NAN, NAN};
		hyd_crash_schedule(&v, &f, &s);
		assert_true(s.t_s[2] > t0_before || k == 0);
		assert_true(fabs(s.t_s[2] - (10 + 410 * k / 20.0)) < 1e-9);
		assert_true(fabs(s.t_s[4] - s.t_s[2] - 130) < 1e-9);
		t0_before = s.t_s[2];
	}

	/* The yard's own figures for an order replace the derived ones:
	 * 0 rpm 150 s after the order, full astern 60 s after the camshaft. */
	hyd_stop_from own = {40, 0.46, 150, 60};
	hyd_crash_schedule(&v, &own, &s);
	schedule_is(&s, (double[]){0, 10, 150, 160, 220},
		    (double[]){40, 40, 0, 0, -65}, 5);
	/* each on its own */
	hyd_stop_from own_stop = {40, 0.46, 150, NAN};
	hyd_crash_schedule(&v, &own_stop, &s);
	schedule_is(&s, (double[]){0, 10, 150, 160, 280},
		    (double[]){40, 40, 0, 0, -65}, 5);
	hyd_stop_from own_rev = {43.5, 0.5, NAN, 60};
	hyd_crash_schedule(&v, &own_rev, &s);
	schedule_is(&s, (double[]){0, 10, 215, 225, 285},
		    (double[]){43.5, 43.5, 0, 0, -65}, 5);
	/* a time to stop shorter than the reaction (the loader refuses it)
	 * cannot stop the shaft before the engine answers */
	hyd_stop_from early = {40, 0.46, 4, NAN};
	hyd_crash_schedule(&v, &early, &s);
	assert_true(s.t_s[2] == 10);
}

static void test_uc_from_rpm(void **state)
{
	vsl_vessel v;
	vsl_condition c;
	hyd_model m = sample_model(&v, &c);
	double kn = WH_KN_MPS;
	assert_true(fabs(hyd_uc_from_rpm(&m, 87) - 15 * kn) < 1e-12);
	assert_true(fabs(hyd_uc_from_rpm(&m, 0)) < 1e-12);
	assert_true(fabs(hyd_uc_from_rpm(&m, 43.5) - 7.5 * kn) < 1e-12);
	/* astern: u_c = 15 kn * rpm / 87 (Appendix 1 3.8) */
	assert_true(fabs(hyd_uc_from_rpm(&m, -65) - 15 * kn * -65 / 87) < 1e-12);
	assert_true(fabs(hyd_rpm_for_uc(&m, 15 * kn) - 87) < 1e-9);
	hyd_free(&m);
}

static void test_unknown_coefficient_is_an_error(void **state)
{
	vsl_vessel v;
	vsl_condition c;
	vsl_coef k = {.name = "Yvx", .value = 1, .mark = {12, 7}};
	make(&v, &c, &k, 1);
	hyd_model m;
	wh_diag d;
	wh_diag_init(&d);
	assert_int_equal(hyd_build(&v, &c, &m, &d), -1);
	assert_non_null(strstr(d.text, "test.yaml:12:7:"));
	assert_non_null(strstr(d.text, "conditions[0].coefficients.Yvx:"));
	assert_non_null(strstr(d.text, "unknown factor 'x'"));
	wh_diag_free(&d);
}

/* docs/model.md section 10: the model's hard over is the file's within
 * the 35 deg the Guide's model holds for, and that angle beyond it. */
static void test_rudder_within_the_model_range(void **state)
{
	const double file_deg[] = {20, 35, 45, 90}, want_deg[] = {20, 35, 35, 35};
	for (int i = 0; i < 4; i++) {
		vsl_vessel v;
		vsl_condition c;
		make(&v, &c, NULL, 0);
		v.rudder.max_angle_rad = wh_deg2rad(file_deg[i]);
		hyd_model m;
		wh_diag d;
		wh_diag_init(&d);
		assert_int_equal(hyd_build(&v, &c, &m, &d), 0);
		assert_true(fabs(m.max_helm_rad - wh_deg2rad(want_deg[i])) < 1e-12);
		hyd_free(&m);
		wh_diag_free(&d);
	}
}

/* hyd_tr_jump_near: the sample's sets meet at every boundary (none is
 * named); without set 2, sets 1 and 3 jump at 2.032 by the difference of
 * their polynomials there, and only eta within 1e-3 of it is near. */
static void test_jump_between_sets(void **state)
{
	vsl_vessel v;
	vsl_condition c;
	make(&v, &c, NULL, 0);
	hyd_model m;
	wh_diag d;
	wh_diag_init(&d);
	assert_int_equal(hyd_build(&v, &c, &m, &d), 0);
	double jump = 0;
	const double at[] = {2.032, 0, -1, 1.0};
	for (int i = 0; i < 4; i++)
		assert_int_equal(hyd_tr_jump_near(&m, at[i], &jump), -1);
	hyd_free(&m);
	vsl_tr_set three[3] = {sample_sets[0], sample_sets[2], sample_sets[3]};
	c.tr_sets = three;
	c.n_tr_sets = 3;
	assert_int_equal(hyd_build(&v, &c, &m, &d), 0);
	const vsl_tr_set *p = &three[0], *q = &three[1];
	double e = 2.032;
	double want = (p->a + p->b * e + p->c * e * e) - (q->a + q->b * e + q->c * e * e);
	assert_int_equal(hyd_tr_jump_near(&m, 2.032, &jump), 0);
	assert_true(fabs(jump - want) < 1e-15);
	assert_int_equal(hyd_tr_jump_near(&m, 2.032 * (1 + 0.9e-3), &jump), 0);
	assert_int_equal(hyd_tr_jump_near(&m, 2.032 + 3e-3, &jump), -1);
	assert_int_equal(hyd_tr_jump_near(&m, -1, &jump), -1);
	hyd_free(&m);
	wh_diag_free(&d);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_term_names_scaling),
		cmocka_unit_test(test_term_names_refused),
		cmocka_unit_test(test_term_values),
		cmocka_unit_test(test_negative_u_powers_guarded),
		cmocka_unit_test(test_eta_regions),
		cmocka_unit_test(test_thrust_near_zero_speed),
		cmocka_unit_test(test_crash_schedule),
		cmocka_unit_test(test_uc_from_rpm),
		cmocka_unit_test(test_unknown_coefficient_is_an_error),
		cmocka_unit_test(test_rudder_within_the_model_range),
		cmocka_unit_test(test_jump_between_sets),
	};
	return cmocka_run_group_tests_name("model", tests, NULL, NULL);
}
