/*
 * test_integ.c - the integrator's failures name the SUNDIALS call: a call
 * made to fail on purpose (an illegal maximum step) is reported with its
 * flag, the manoeuvre, the condition and the time, and the run fails; and
 * its bounds (I3): a stalled run, the step budget of a plan, and the
 * likely cause a stalled run names.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sim/integ.h"

static vsl_vessel *vessel;
static hyd_model model;
static sim_ctx ctx;
static wh_diag diag;

static int setup(void **state)
{
	wh_diag_init(&diag);
	vessel = vsl_load("samples/abs-vlcc.yaml", &diag);
	if (!vessel || hyd_build(vessel, &vessel->conditions[0], &model, &diag) < 0)
		return -1;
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

static void test_failed_call_is_named(void **state)
{
	sim_run run;
	memset(&run, 0, sizeof run);
	snprintf(run.name, sizeof run.name, "turning_starboard");
	meas_traj_init(&run.traj, run.name);
	integ g;
	integ_init(&g, &ctx, &run);
	g.t_end_s = 10;
	g.max_step_s = -1; /* CVodeSetMaxStep refuses hmax < 0 */
	double y0[IY_N] = {vessel->conditions[0].test_speed_mps};
	int errors0 = diag.errors;
	assert_int_equal(integ_run(&g, y0), -1);
	assert_int_equal(diag.errors, errors0 + 1);
	char want[256];
	snprintf(want, sizeof want,
		 "turning_starboard: condition \"%s\": CVodeSetMaxStep failed "
		 "(CV_ILL_INPUT) at t = 0.0 s: CVodeSetMaxStep: ",
		 vessel->conditions[0].name);
	if (!strstr(diag.text, want)) {
		print_error("wanted '%s' in:\n%s", want, diag.text);
		fail();
	}
	meas_traj_free(&run.traj);
}

/* The same set-up with a legal step runs, and ends where it was told. */
static void test_straight_run(void **state)
{
	sim_run run;
	memset(&run, 0, sizeof run);
	snprintf(run.name, sizeof run.name, "straight");
	meas_traj_init(&run.traj, run.name);
	integ g;
	integ_init(&g, &ctx, &run);
	g.t_end_s = 10;
	double y0[IY_N] = {vessel->conditions[0].test_speed_mps};
	int errors0 = diag.errors;
	assert_int_equal(integ_run(&g, y0), 0);
	assert_int_equal(diag.errors, errors0);
	assert_true(meas_traj_ok(&run.traj));
	assert_true(fabs(run.traj.s[run.traj.n - 1].t_s - 10) < 1e-9);
	meas_traj_free(&run.traj);
}

/* The ship's time unit L / U of a run at the test speed (integ.h). */
static double ship_time(void)
{
	return model.L_m / vessel->conditions[0].test_speed_mps;
}

/* A straight run to t_end with steps of at most h: its status, and the
 * message it added (or "") into msg. */
static int straight(double t_end, double h, long *steps, char *msg, size_t n)
{
	sim_run run;
	memset(&run, 0, sizeof run);
	snprintf(run.name, sizeof run.name, "straight");
	meas_traj_init(&run.traj, run.name);
	integ g;
	integ_init(&g, &ctx, &run);
	g.t_end_s = t_end;
	g.max_step_s = h;
	g.dt_out_s = 1e9; /* no output samples to speak of */
	double y0[IY_N] = {vessel->conditions[0].test_speed_mps};
	size_t at = diag.text ? strlen(diag.text) : 0;
	int rc = integ_run(&g, y0);
	snprintf(msg, n, "%s", diag.text ? diag.text + at : "");
	*steps = g.n_steps;
	meas_traj_free(&run.traj);
	return rc;
}

/* I3: steps of 1e-5 L / U advance 1000 steps by 0.01 L / U, under the
 * 0.1 L / U a run must make: the run stops at the first window, says it
 * stalled, where, and gives the generic likely cause. */
static void test_a_stalled_run_fails(void **state)
{
	long steps;
	char msg[1024];
	assert_int_equal(straight(100, 1e-5 * ship_time(), &steps, msg,
				  sizeof msg), -1);
	assert_int_equal(steps, INTEG_STALL_STEPS);
	if (!strstr(msg, "straight: condition \"full load\": the integration "
		    "stalled at t = ") ||
	    !strstr(msg, "likely a discontinuous force or a value out of the "
		    "model's range")) {
		print_error("got '%s'\n", msg);
		fail();
	}
}

/* I3: steps of 1e-3 L / U never stall (1000 of them make 1 L / U), but
 * at 1000 per L / U they pass the budget of 200 per L / U of the plan plus
 * 10 000: the run fails at the step after the budget, and a plan short
 * enough stays within it. */
static void test_the_step_budget_follows_the_plan(void **state)
{
	long steps;
	char msg[1024];
	double T = ship_time(), h = 1e-3 * T;
	double plan = 40 * T; /* budget 10 000 + 8000 steps, t reaches 18 T */
	assert_int_equal(straight(plan, h, &steps, msg, sizeof msg), -1);
	long budget = INTEG_STEPS_BASE + (long)(INTEG_STEPS_PER_LU * plan / T);
	assert_int_equal(steps, budget + 1);
	assert_non_null(strstr(msg, "the integration took too many steps"));
	/* 10 L / U at 1000 steps each is 10 000 steps, within 12 000 */
	assert_int_equal(straight(10 * T, h, &steps, msg, sizeof msg), 0);
	assert_string_equal(msg, "");
	assert_true(steps >= 10000 && steps < 10100);
}

/* The sample without its second thrust-resistance set: set 1 then meets
 * set 3 at eta = 2.032 with a jump, and the 20/20 zig-zag, which slows the
 * ship to that eta, chattered on it for 2 million steps.  It now fails
 * within a stall window, naming the run, and the boundary as the cause. */
static void test_a_jump_between_sets_is_named(void **state)
{
	wh_diag d;
	wh_diag_init(&d);
	vsl_vessel *v = vsl_load("samples/abs-vlcc.yaml", &d);
	assert_non_null(v);
	vsl_condition *c = &v->conditions[0];
	assert_int_equal(c->n_tr_sets, 4);
	memmove(&c->tr_sets[1], &c->tr_sets[2], 2 * sizeof c->tr_sets[0]);
	c->n_tr_sets = 3;
	hyd_model m;
	assert_int_equal(hyd_build(v, c, &m, &d), 0);
	sim_ctx x;
	assert_int_equal(sim_ctx_init(&x, v, c, &m, &d), 0);
	sim_run run;
	int errors0 = d.errors;
	assert_int_equal(sim_zigzag(&x, 1, 20 * WH_DEG_RAD, &run), -1);
	assert_int_equal(d.errors, errors0 + 1);
	assert_true(run.stats.steps < 2 * INTEG_STALL_STEPS + 1000);
	const char *want[] = {"zigzag_20_starboard: condition \"full load\": the "
			      "integration stalled at t = ",
			      "likely a discontinuous force: eta = u_c / u = 2.032 "
			      "is where thrust-resistance sets 1 and 2 jump by"};
	for (int i = 0; i < 2; i++)
		if (!strstr(d.text, want[i])) {
			print_error("wanted '%s' in:\n%s", want[i], d.text);
			fail();
		}
	meas_traj_free(&run.traj);
	sim_ctx_free(&x);
	hyd_free(&m);
	vsl_free(v);
	wh_diag_free(&d);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_failed_call_is_named),
		cmocka_unit_test(test_straight_run),
		cmocka_unit_test(test_a_stalled_run_fails),
		cmocka_unit_test(test_the_step_budget_follows_the_plan),
		cmocka_unit_test(test_a_jump_between_sets_is_named),
	};
	return cmocka_run_group_tests_name("sim", tests, setup, teardown);
}
