/*
 * test_abs_vlcc.c - acceptance: the Guide's Appendix 1 sample VLCC
 * reproduces Tables 5 to 10 (starboard side) within the tolerances of
 * docs/model.md section 4.  Every expected number below is the Guide's printed
 * value; where Table 11 and Tables 5-10 disagree, either passes.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <cjson/cJSON.h>

#include "app/app.h"
#include "guide.h"

static vsl_vessel *vessel;
static hyd_model model;
static sim_ctx ctx;
static wh_diag diag;
static double L;

static int setup(void **state)
{
	wh_diag_init(&diag);
	vessel = vsl_load("samples/abs-vlcc.yaml", &diag);
	if (!vessel) {
		wh_diag_print(&diag, stderr);
		return -1;
	}
	if (hyd_build(vessel, &vessel->conditions[0], &model, &diag) < 0)
		return -1;
	L = vessel->lpp_m;
	return sim_ctx_init(&ctx, vessel, &vessel->conditions[0], &model, &diag);
}

static int teardown(void **state)
{
	sim_ctx_free(&ctx);
	hyd_free(&model);
	vsl_free(vessel);
	wh_diag_free(&diag);
	return 0;
}

/* |got - want| <= tol_frac * want, with a readable failure */
static void near_frac(const char *what, double got, double want, double frac)
{
	double tol = fabs(want) * frac;
	if (!(fabs(got - want) <= tol)) {
		print_error("%s: got %.6g, Guide %.6g (tolerance %.3g)\n", what, got,
			    want, tol);
		fail();
	}
}

static void near_abs(const char *what, double got, double want, double tol)
{
	if (!(fabs(got - want) <= tol)) {
		print_error("%s: got %.6g, Guide %.6g (tolerance %.3g)\n", what, got,
			    want, tol);
		fail();
	}
}

/* Either of two printed values passes. */
static void near_either(const char *what, double got, double a, double b,
			double frac_of_a)
{
	double tol = fabs(a) * frac_of_a;
	if (fabs(got - a) <= tol || fabs(got - b) <= tol)
		return;
	print_error("%s: got %.4f, Guide %.4f or %.4f (tolerance %.4f)\n", what,
		    got, a, b, tol);
	fail();
}

static void test_neutral_rudder(void **state)
{
	sim_steady eq;
	assert_int_equal(sim_equilibrium(&ctx, hyd_rpm_for_speed(ctx.m, vessel->conditions[0].test_speed_mps),
					 0, NULL, &eq),
			 0);
	/* docs/model.md section 3: the propeller bias needs about 0.87 deg of rudder. */
	near_abs("neutral rudder, deg", wh_rad2deg(eq.helm_rad), 0.87, 0.05);
}

static void test_turning_table5(void **state)
{
	sim_run run;
	assert_int_equal(sim_turning(&ctx, 1, &run), 0);
	meas_turning f;
	assert_int_equal(meas_turning_circle(&run.traj, &f), 0);
	near_frac("time to 90 deg, s", f.time_to_heading_s[0], 173, 0.03);
	near_frac("time to 180 deg, s", f.time_to_heading_s[1], 409, 0.03);
	near_frac("tactical diameter / L", f.tactical_diameter_m / L, 2.79, 0.03);
	near_abs("advance / L", f.advance_m / L, 2.77, 0.05 * 2.77);
	near_frac("steady speed, kn", wh_mps2kn(f.steady_speed_mps), 5.33, 0.03);
	near_frac("steady diameter / L", f.steady_diameter_m / L, 2.73, 0.03);
	meas_traj_free(&run.traj);
}

static void zigzag_case(double angle_deg, double t1, double t2, double os1a,
			double os1b, double os2a, double os2b, double dist_a,
			double dist_b)
{
	sim_run run;
	assert_int_equal(sim_zigzag(&ctx, 1, wh_deg2rad(angle_deg), &run), 0);
	meas_zigzag_fig f;
	assert_int_equal(meas_zigzag(&run.traj, wh_deg2rad(angle_deg), &f), 0);
	near_frac("heading reaches the switch angle, s", f.execute_s[1], t1, 0.03);
	near_frac("heading reaches minus the switch angle, s", f.execute_s[2], t2,
		  0.03);
	double o1 = wh_rad2deg(f.first_overshoot_rad);
	double o2 = wh_rad2deg(f.second_overshoot_rad);
	if (!(fabs(o1 - os1a) <= 1.0 || fabs(o1 - os1b) <= 1.0)) {
		print_error("first overshoot %.2f deg, Guide %.2f / %.2f\n", o1, os1a,
			    os1b);
		fail();
	}
	if (!(fabs(o2 - os2a) <= 1.5 || fabs(o2 - os2b) <= 1.5)) {
		print_error("second overshoot %.2f deg, Guide %.2f / %.2f\n", o2,
			    os2a, os2b);
		fail();
	}
	near_either("distance to execute / L", f.distance_to_execute_m / L,
			    dist_a, dist_b, 0.03);
	meas_traj_free(&run.traj);
}

static void test_zigzag10_table6(void **state)
{
	zigzag_case(10, 74.1, 318.7, 11.1, 11.07, 32.2, 32.4, 1.62, 1.59);
}

static void test_zigzag20_table7(void **state)
{
	zigzag_case(20, 77.3, 325.1, 17.38, 17.32, 20.0, 20.0, 1.67, 1.67);
}

static void test_pullout_table8(void **state)
{
	sim_run run;
	assert_int_equal(sim_pullout(&ctx, 1, &run), 0);
	near_frac("residual yaw rate, rad/s", meas_residual_yaw_rate(&run.traj),
		  0.0038, 0.10);
	meas_traj_free(&run.traj);
}

/* Table 9: the Guide's own schedule; which holds keep the turn. */
static void spiral_side(double side, double last_keep, double first_lose)
{
	const double t[7] = {0, 1200, 2400, 3800, 5200, 7200, 10600};
	const double h[7] = {35, 20, 10, 5, 0, last_keep, first_lose};
	vsl_spiral_step steps[7];
	for (int i = 0; i < 7; i++)
		steps[i] = (vsl_spiral_step){t[i], wh_deg2rad(h[i])};
	sim_run run;
	assert_int_equal(sim_spiral(&ctx, side, steps, 7, &run), 0);
	meas_spiral_point p[16];
	int n = meas_spiral_points(&run.traj, p, 16);
	assert_int_equal(n, 7);
	for (int i = 0; i < 6; i++)
		if (!(p[i].r_rad_s * side > 0)) {
			print_error("hold %d (%.2f deg): the turn should persist, r = %g\n",
				    i + 1, h[i], p[i].r_rad_s);
			fail();
		}
	if (!(p[6].r_rad_s * side < 0)) {
		print_error("hold 7 (%.2f deg): the turn should reverse, r = %g\n",
			    h[6], p[6].r_rad_s);
		fail();
	}
	meas_traj_free(&run.traj);
}

static void test_spiral_table9_starboard(void **state)
{
	spiral_side(1, -2.25, -2.75);
}

static void test_spiral_table9_port(void **state)
{
	spiral_side(-1, -4.0, -4.5);
}

static void test_stopping_table10(void **state)
{
	sim_run run = {.name = "crash_stop"};
	double rpm = hyd_rpm_for_uc(&model, vessel->conditions[0].test_speed_mps);
	near_abs("rpm at test speed", rpm, 87, 1e-6); /* Table 1: NCR */
	assert_int_equal(sim_stop(&ctx, rpm, 0.0, &run), 0);
	meas_stop_fig f;
	assert_int_equal(meas_stop(&run.traj, &f), 0);
	near_frac("time to dead in water, s", f.time_to_stop_s, 678, 0.03);
	near_either("head reach / L", f.head_reach_m / L, 7.42, 7.64, 0.04);
	near_either("track reach / L", f.track_reach_m / L, 9.97, 9.92, 0.03);
	near_frac("lateral deviation / L", fabs(f.lateral_deviation_m) / L, 3.77,
		  0.10);
	meas_traj_free(&run.traj);
}

static void test_steady_curve_loop(void **state)
{
	sim_curve c;
	assert_int_equal(
		sim_steady_curve(&ctx, hyd_rpm_for_speed(ctx.m, vessel->conditions[0].test_speed_mps), &c), 0);
	/* docs/model.md section 4: folds near +4.3 and -2.5 deg of helm (model -4.3/+2.5)
	 * and stable zero-rudder yaw rates near -0.0043 and +0.0038 rad/s. */
	assert_false(c.stable);
	assert_int_equal(c.n_folds, 2);
	double a = wh_rad2deg(fmin(c.fold_helm_rad[0], c.fold_helm_rad[1]));
	double b = wh_rad2deg(fmax(c.fold_helm_rad[0], c.fold_helm_rad[1]));
	near_abs("fold, port side of the loop, deg", a, -2.5, 0.3);
	near_abs("fold, starboard side of the loop, deg", b, 4.3, 0.3);
	free(c.p);
}

/* (A3.46) written out with Table 4's linear derivatives (docs/model.md section 2):
 * the numerical linearisation of the model must give the same a, b, c. */
static void test_linear_stability_a3_46(void **state)
{
	sim_linear k;
	assert_int_equal(sim_linearise(&ctx, vessel->conditions[0].test_speed_mps, &k),
			 0);
	double L3 = pow(349.8, 3), m = 355600e3 / (0.5 * 1025 * L3);
	double iz = m * 0.25 * 0.25, xg = 0;
	double yvd = -0.0146, yrd = -0.00025, nvd = -0.00005, nrd = -0.000964;
	double yv = -0.011, yr = 0.00394, nv = -0.00798, nr = -0.00294;
	double a = (m - yvd) * (iz - nrd) - (yrd - m * xg) * (nvd - m * xg);
	double b = -(m - yvd) * (nr - m * xg) - (nvd - m * xg) * (yr - m) -
		   (yrd - m * xg) * nv - (iz - nrd) * yv;
	double c = yv * (nr - m * xg) - (yr - m) * nv;
	near_frac("a (A3.46)", k.a, a, 1e-4);
	near_frac("b (A3.46)", k.b, b, 1e-4);
	near_frac("c (A3.46)", k.c, c, 1e-4); /* central differences of |v| terms */
	/* (A3.47) and (A3.51): one positive root, unstable */
	double l1 = (-b + sqrt(b * b - 4 * a * c)) / (2 * a);
	near_frac("lambda1 (A3.47)", k.lambda_re[0], l1, 1e-4);
	assert_false(k.stable);
	assert_true(isnan(k.radius_L));
}

/* Table 11 is the evaluation of Tables 5-10: the starboard side; the
 * same from the Figures of the simulation and from results.json read
 * back (the file is output only, but what it says must rate the same). */
static void test_table11_from_simulation(void **state)
{
	vsl_vessel *v = NULL;
	assert_int_equal(app_load("samples/abs-vlcc.yaml", &v), 0);
	app_sim s;
	assert_int_equal(app_simulate(v, &s), 0);
	crit_ship ship;
	crit_result r;
	app_assess(&s, 0, CRIT_SIDE_STBD, &ship, &r);
	assert_table11(&r); /* Appendix 1 Table 11 */
	cJSON *tree = app_results_tree(&s);
	const cJSON *c0 = cJSON_GetArrayItem(
		cJSON_GetObjectItemCaseSensitive(tree, "conditions"), 0);
	meas_figures back;
	wh_diag d;
	wh_diag_init(&d);
	assert_int_equal(app_figures_from_json(c0, v->lpp_m, "results.json", &back, &d), 0);
	assert_int_equal(d.errors, 0);
	crit_figures fig;
	crit_figures_of(&back, CRIT_SIDE_STBD, &fig);
	crit_evaluate(&ship, &fig, &r);
	assert_table11(&r);
	meas_figures_free(&back);
	wh_diag_free(&d);
	/* both sides averaged (Section 2/1): the port 10/10 overshoot is
	 * larger (the propeller bias helps a turn to port), still MAN-A */
	const cJSON *a = cJSON_GetObjectItemCaseSensitive(c0, "assessment");
	assert_string_equal(
		cJSON_GetObjectItemCaseSensitive(a, "notation")->valuestring, "MAN-A");
	cJSON_Delete(tree);
	app_sim_free(&s);
	vsl_free(v);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_neutral_rudder),
		cmocka_unit_test(test_turning_table5),
		cmocka_unit_test(test_zigzag10_table6),
		cmocka_unit_test(test_zigzag20_table7),
		cmocka_unit_test(test_pullout_table8),
		cmocka_unit_test(test_spiral_table9_starboard),
		cmocka_unit_test(test_spiral_table9_port),
		cmocka_unit_test(test_stopping_table10),
		cmocka_unit_test(test_steady_curve_loop),
		cmocka_unit_test(test_linear_stability_a3_46),
		cmocka_unit_test(test_table11_from_simulation),
	};
	return cmocka_run_group_tests_name("abs_vlcc_appendix1", tests, setup,
					   teardown);
}
