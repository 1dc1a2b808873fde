/*
 * test_integ.c - the integrator's failures name the SUNDIALS call: a call
 * made to fail on purpose (an illegal maximum step) is reported with its
 * flag, the manoeuvre, the condition and the time, and the run fails.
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

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_failed_call_is_named),
		cmocka_unit_test(test_straight_run),
	};
	return cmocka_run_group_tests_name("sim", tests, setup, teardown);
}
