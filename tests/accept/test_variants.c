/*
 * test_variants.c - the sample VLCC changed where the Guide says what must
 * follow: with a stronger yaw damping N'r the ship becomes straight-line
 * stable (Appendix 3 section 3: the criterion C > 0 of (A3.51) grows with
 * -N'r), and then the steady-turn curve has no folds, the direct spiral no
 * loop, and both pull-outs end at the same yaw rate.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sim/sim.h"

static void with_nr(double nr, int want_stable)
{
	wh_diag d;
	wh_diag_init(&d);
	vsl_vessel *v = vsl_load("samples/abs-vlcc.yaml", &d);
	assert_non_null(v);
	vsl_condition *c = &v->conditions[0];
	int found = 0;
	for (int i = 0; i < c->n_coefs; i++)
		if (!strcmp(c->coefs[i].name, "Nr")) {
			c->coefs[i].value = nr;
			found = 1;
		}
	assert_true(found);
	hyd_model m;
	assert_int_equal(hyd_build(v, c, &m, &d), 0);
	sim_ctx x;
	assert_int_equal(sim_ctx_init(&x, v, c, &m, &d), 0);

	sim_curve curve;
	assert_int_equal(sim_steady_curve(&x, hyd_rpm_for_speed(&m, c->test_speed_mps), &curve), 0);
	assert_int_equal(curve.stable, want_stable);

	meas_spiral_point pts[128];
	int n = 0;
	double residual[2];
	for (int s = 0; s < 2; s++) {
		double side = s ? -1 : 1;
		sim_run run;
		assert_int_equal(sim_spiral(&x, side, NULL, 0, &run), 0);
		n += meas_spiral_points(&run.traj, pts + n, 64);
		meas_traj_free(&run.traj);
		assert_int_equal(sim_pullout(&x, side, &run), 0);
		residual[s] = meas_residual_yaw_rate(&run.traj);
		meas_traj_free(&run.traj);
	}
	meas_loop loop;
	meas_spiral_loop(pts, n, &loop);
	assert_int_equal(loop.stable, want_stable);
	if (want_stable)
		assert_true(fabs(residual[0] - residual[1]) < 1e-5);
	else
		assert_true(residual[0] > 0 && residual[1] < 0);
	free(curve.p);
	sim_ctx_free(&x);
	hyd_free(&m);
	vsl_free(v);
	wh_diag_free(&d);
}

static void test_sample_is_unstable(void **state) { with_nr(-0.00294, 0); }
static void test_strong_yaw_damping_is_stable(void **state) { with_nr(-0.0100, 1); }

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_sample_is_unstable),
		cmocka_unit_test(test_strong_yaw_damping_is_stable),
	};
	return cmocka_run_group_tests_name("variants", tests, NULL, NULL);
}
