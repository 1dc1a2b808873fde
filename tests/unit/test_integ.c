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

#include <nvector/nvector_serial.h>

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

/* The program's vector operations (nvec.c) give the library's doubles, bit
 * for bit, in every special case of the coefficients and with aliased
 * vectors, as CVODE calls them: at the state's length, unrolled, and at
 * other lengths, which take the general loops. */
enum { NV_K = 5 };
static int nv_len = IY_N;

static void nv_fill(N_Vector *v, unsigned *seed)
{
	for (int k = 0; k < NV_K; k++) {
		double *d = NV_DATA_S(v[k]);
		for (int i = 0; i < nv_len; i++) {
			*seed = *seed * 1103515245u + 12345u;
			d[i] = ((double)(*seed >> 8) / 16777216.0 - 0.5) *
			       pow(10, (int)(*seed % 7) - 3);
		}
	}
}

static void nv_same(N_Vector *a, N_Vector *b)
{
	for (int k = 0; k < NV_K; k++)
		assert_memory_equal(NV_DATA_S(a[k]), NV_DATA_S(b[k]),
				    nv_len * sizeof(double));
}

static void fast_vectors_at(int len)
{
	nv_len = len;
	SUNContext sc = ctx.sunctx;
	N_Vector lib[NV_K], fast[NV_K];
	lib[0] = N_VNew_Serial(nv_len, sc);
	fast[0] = N_VNew_Serial(nv_len, sc);
	integ_nvec_fast(fast[0]);
	for (int k = 1; k < NV_K; k++) {
		lib[k] = N_VClone(lib[0]);
		fast[k] = N_VClone(fast[0]); /* a clone has the fast operations */
	}
	assert_ptr_not_equal(lib[0]->ops->nvlinearsum, fast[1]->ops->nvlinearsum);
	static const double coef[] = {1, -1, 0, 0.3, -0.3, 2.5, -7.25e-3};
	int nc = (int)(sizeof coef / sizeof coef[0]);
	unsigned s1 = 1, s2 = 1;
	/* linear sums of every pair of coefficients, every aliasing */
	static const int alias[][3] = {{0, 1, 2}, {0, 1, 1}, {0, 1, 0},
				       {0, 0, 0}, {0, 0, 1}};
	for (int i = 0; i < nc; i++)
		for (int j = 0; j < nc; j++)
			for (int w = 0; w < 5; w++) {
				const int *al = alias[w];
				nv_fill(lib, &s1);
				nv_fill(fast, &s2);
				N_VLinearSum(coef[i], lib[al[0]], coef[j], lib[al[1]],
					     lib[al[2]]);
				N_VLinearSum(coef[i], fast[al[0]], coef[j],
					     fast[al[1]], fast[al[2]]);
				nv_same(lib, fast);
			}
	for (int i = 0; i < nc; i++) {
		nv_fill(lib, &s1);
		nv_fill(fast, &s2);
		N_VScale(coef[i], lib[0], lib[1]);
		N_VScale(coef[i], fast[0], fast[1]);
		N_VScale(coef[i], lib[2], lib[2]);
		N_VScale(coef[i], fast[2], fast[2]);
		N_VAddConst(lib[3], coef[i], lib[4]);
		N_VAddConst(fast[3], coef[i], fast[4]);
		nv_same(lib, fast);
		N_VConst(coef[i], lib[0]);
		N_VConst(coef[i], fast[0]);
		N_VProd(lib[1], lib[2], lib[3]);
		N_VProd(fast[1], fast[2], fast[3]);
		N_VDiv(lib[2], lib[4], lib[1]);
		N_VDiv(fast[2], fast[4], fast[1]);
		N_VAbs(lib[2], lib[4]);
		N_VAbs(fast[2], fast[4]);
		N_VInv(lib[3], lib[2]);
		N_VInv(fast[3], fast[2]);
		nv_same(lib, fast);
		double a = N_VWrmsNorm(lib[1], lib[3]), b = N_VWrmsNorm(fast[1], fast[3]);
		assert_memory_equal(&a, &b, sizeof a);
		a = N_VMaxNorm(lib[1]), b = N_VMaxNorm(fast[1]);
		assert_memory_equal(&a, &b, sizeof a);
		a = N_VWSqrSumLocal(lib[2], lib[4]);
		b = N_VWSqrSumLocal(fast[2], fast[4]);
		assert_memory_equal(&a, &b, sizeof a);
	}
	/* the fused operations, as CVODE calls them (CVodeGetDky: z apart;
	 * the corrector: z among the inputs) */
	double c[4] = {0.125, -1, 1, 3.5};
	for (int w = 0; w < 2; w++) {
		nv_fill(lib, &s1);
		nv_fill(fast, &s2);
		N_VLinearCombination(4, c, lib + w, lib[w ? 1 : 4]);
		N_VLinearCombination(4, c, fast + w, fast[w ? 1 : 4]);
		nv_same(lib, fast);
		N_VScaleAddMulti(3, c, lib[0], lib + 1, w ? lib + 1 : lib + 2);
		N_VScaleAddMulti(3, c, fast[0], fast + 1, w ? fast + 1 : fast + 2);
		nv_same(lib, fast);
		N_VScaleVectorArray(2, c + 1, lib + 1, w ? lib + 1 : lib + 3);
		N_VScaleVectorArray(2, c + 1, fast + 1, w ? fast + 1 : fast + 3);
		nv_same(lib, fast);
	}
	for (int k = 0; k < NV_K; k++) {
		N_VDestroy(lib[k]);
		N_VDestroy(fast[k]);
	}
}

static void test_fast_vectors_are_the_library_s(void **state)
{
	static const int lengths[] = {IY_N, 1, 5, 8, 13};
	for (size_t i = 0; i < sizeof lengths / sizeof lengths[0]; i++)
		fast_vectors_at(lengths[i]);
	nv_len = IY_N;
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_failed_call_is_named),
		cmocka_unit_test(test_straight_run),
		cmocka_unit_test(test_a_stalled_run_fails),
		cmocka_unit_test(test_the_step_budget_follows_the_plan),
		cmocka_unit_test(test_a_jump_between_sets_is_named),
		cmocka_unit_test(test_fast_vectors_are_the_library_s),
	};
	return cmocka_run_group_tests_name("sim", tests, setup, teardown);
}
