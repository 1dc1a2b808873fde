/*
 * test_measure.c - each measured figure on a hand-made trajectory whose
 * answer is known exactly (a circle, a sine zig-zag, a uniform
 * deceleration), so the definitions, not our simulation, are tested.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "core/core.h"
#include "measure/measure.h"

#define PI WH_PI

/* Straight approach north at speed U for t_app, then a circle of radius R
 * to `side` at yaw rate U/R, for `turns` full turns, sampled every dt. */
static void circle(meas_traj *t, double U, double R, double side,
		   double t_app, double turns, double dt)
{
	meas_traj_init(t, "circle");
	double w = U / R;
	double t_end = t_app + turns * 2 * PI / w;
	for (double ts = 0; ts <= t_end + 1e-9; ts += dt) {
		meas_sample s = {.t_s = ts, .u_mps = U, .rpm = 80};
		if (ts <= t_app) {
			s.x_m = U * ts;
		} else {
			double th = w * (ts - t_app);
			s.x_m = U * t_app + R * sin(th);
			s.y_m = side * R * (1 - cos(th));
			s.psi_rad = side * th;
			s.r_rad_s = side * w;
			s.helm_rad = side * 0.6;
		}
		meas_traj_push(t, &s);
	}
	meas_traj_add_execute(t, t_app);
}

static void test_turning_circle_exact(void **state)
{
	for (int k = 0; k < 2; k++) {
		double side = k ? -1 : 1;
		meas_traj t;
		circle(&t, 4.0, 500.0, side, 60, 3, 0.5);
		meas_turning f;
		assert_int_equal(meas_turning_circle(&t, &f), 0);
		assert_true(f.side == side);
		assert_true(fabs(f.advance_m - 500) < 0.01); /* chord sagitta: R dpsi^2 / 8 */
		assert_true(fabs(f.transfer_m - 500) < 0.01);
		assert_true(fabs(f.tactical_diameter_m - 1000) < 0.01);
		assert_true(fabs(f.steady_diameter_m - 1000) < 0.01);
		/* chords of a 0.5 s polygon: speed low by (1 - sinc) ~ 1e-6 */
		assert_true(fabs(f.steady_speed_mps - 4.0) < 1e-4);
		for (int q = 0; q < 4; q++)
			assert_true(fabs(f.time_to_heading_s[q] -
					 (q + 1) * 0.5 * PI * 500 / 4) < 1e-6);
		assert_true(fabs(f.speed_at_heading_mps[1] - 4.0) < 1e-12);
		assert_true(fabs(f.final_yaw_rate_rad_s - side * 4.0 / 500) < 1e-12);
		meas_traj_free(&t);
	}
}

static void test_turning_without_steady_part(void **state)
{
	meas_traj t;
	circle(&t, 4.0, 500.0, 1, 60, 1.2, 1);
	meas_turning f;
	assert_int_equal(meas_turning_circle(&t, &f), 0);
	assert_true(isnan(f.steady_diameter_m)); /* < 720 deg: not steady */
	assert_true(fabs(f.tactical_diameter_m - 1000) < 0.01);
	meas_traj_free(&t);
	circle(&t, 4.0, 500.0, 1, 60, 0.4, 1); /* 144 deg only */
	assert_int_equal(meas_turning_circle(&t, &f), -1);
	meas_traj_free(&t);
}

static void test_path_length_a1_14(void **state)
{
	meas_traj t;
	meas_traj_init(&t, "square");
	double pts[5][2] = {{0, 0}, {3, 0}, {3, 4}, {0, 4}, {0, 0}};
	for (int i = 0; i < 5; i++) {
		meas_sample s = {.t_s = i, .x_m = pts[i][0], .y_m = pts[i][1]};
		meas_traj_push(&t, &s);
	}
	assert_true(fabs(meas_path_length(&t, 0, 4) - 14) < 1e-12);
	assert_true(fabs(meas_path_length(&t, 0.5, 1.5) - 3.5) < 1e-12);
	assert_true(meas_path_length(&t, 2, 2) == 0);
	meas_traj_free(&t);
}

/* Heading psi = A sin(w t') from the execute, rudder reversed whenever
 * the heading passes +-switch: overshoot = A - switch, both times. */
static void test_zigzag_sine(void **state)
{
	double A = wh_deg2rad(15), sw = wh_deg2rad(10), w = 0.02, U = 5;
	meas_traj t;
	meas_traj_init(&t, "zz");
	double t0 = 30;
	for (double ts = 0; ts <= 30 + 3 * PI / w; ts += 0.25) {
		double tp = ts - t0;
		meas_sample s = {.t_s = ts, .u_mps = U};
		if (tp > 0) {
			s.psi_rad = A * sin(w * tp);
			s.r_rad_s = A * w * cos(w * tp);
		} else {
			s.r_rad_s = 0;
		}
		s.x_m = U * ts; /* path length = U t */
		s.helm_rad = tp > 0 ? wh_deg2rad(10) : 0;
		meas_traj_push(&t, &s);
	}
	/* the executes: heading reaches +sw, then -sw, then +sw */
	double ta = asin(sw / A) / w;
	meas_traj_add_execute(&t, t0);
	meas_traj_add_execute(&t, t0 + ta);
	meas_traj_add_execute(&t, t0 + PI / w + ta);
	meas_traj_add_execute(&t, t0 + 2 * PI / w + ta);
	meas_zigzag_fig f;
	assert_int_equal(meas_zigzag(&t, sw, &f), 0);
	assert_true(fabs(f.initial_turning_time_s - ta) < 1e-9);
	assert_true(fabs(f.execute_s[2] - (PI / w + ta)) < 1e-9);
	assert_true(fabs(wh_rad2deg(f.first_overshoot_rad) - 5) < 1e-3);
	assert_true(fabs(wh_rad2deg(f.second_overshoot_rad) - 5) < 1e-3);
	assert_true(fabs(f.time_to_check_yaw_s - (PI / (2 * w) - ta)) < 0.01);
	assert_true(fabs(f.distance_to_execute_m - U * ta) < 1e-6);
	meas_traj_free(&t);
}

/* A counter-rudder that never checks the yaw: the heading keeps growing
 * after the reversal, so the overshoot is unbounded, not unknown. */
static void test_zigzag_yaw_never_checked(void **state)
{
	meas_traj t;
	meas_traj_init(&t, "zz");
	for (int i = 0; i <= 2000; i++) {
		double ts = i, w = 0.004;
		meas_sample s = {.t_s = ts, .u_mps = 5, .x_m = 5.0 * ts,
				 .psi_rad = w * ts, .r_rad_s = w, .helm_rad = 0.17};
		meas_traj_push(&t, &s);
	}
	meas_traj_add_execute(&t, 0);
	meas_traj_add_execute(&t, wh_deg2rad(10) / 0.004);
	meas_zigzag_fig f;
	assert_int_equal(meas_zigzag(&t, wh_deg2rad(10), &f), 0);
	assert_true(isinf(f.first_overshoot_rad) && f.first_overshoot_rad > 0);
	assert_true(isnan(f.time_to_check_yaw_s));
	meas_traj_free(&t);
}

/* Uniform deceleration from U to 0 in T with a constant sway drift V
 * (heading fixed): head reach U T / 2, lateral deviation V T. */
static void test_stop_uniform(void **state)
{
	double U = 7.7, T = 600, V = 0.3, t0 = 60;
	meas_traj t;
	meas_traj_init(&t, "stop");
	for (double ts = 0; ts <= t0 + T + 50; ts += 1) {
		double tp = ts - t0;
		meas_sample s = {.t_s = ts};
		if (tp <= 0) {
			s.u_mps = U;
			s.x_m = U * ts;
		} else {
			s.u_mps = U * (1 - tp / T);
			s.x_m = U * t0 + U * tp - 0.5 * U * tp * tp / T;
			s.y_m = V * tp;
			s.v_mps = V;
		}
		meas_traj_push(&t, &s);
	}
	meas_traj_add_execute(&t, t0);
	meas_stop_fig f;
	assert_int_equal(meas_stop(&t, &f), 0);
	assert_true(fabs(f.time_to_stop_s - T) < 1e-9);
	assert_true(fabs(f.head_reach_m - U * T / 2) < 1e-6);
	assert_true(fabs(f.lateral_deviation_m - V * T) < 1e-6);
	double exact = 0; /* path length, by fine quadrature */
	for (int i = 0; i < 600000; i++) {
		double tp = (i + 0.5) * T / 600000;
		exact += hypot(U * (1 - tp / T), V) * T / 600000;
	}
	assert_true(fabs(f.track_reach_m - exact) < 0.05);
	meas_traj_free(&t);
}

static void test_stop_never(void **state)
{
	meas_traj t;
	meas_traj_init(&t, "no stop");
	for (int i = 0; i < 10; i++) {
		meas_sample s = {.t_s = i, .u_mps = 3, .x_m = 3.0 * i};
		meas_traj_push(&t, &s);
	}
	meas_stop_fig f;
	assert_int_equal(meas_stop(&t, &f), -1);
	meas_traj_free(&t);
}

static void test_final_yaw_rate(void **state)
{
	meas_traj t;
	meas_traj_init(&t, "r");
	for (int i = 0; i <= 1000; i++) {
		meas_sample s = {.t_s = i, .r_rad_s = i < 700 ? 0.01 : 0.002};
		meas_traj_push(&t, &s);
	}
	assert_true(fabs(meas_final_yaw_rate(&t, 300) - 0.002) < 1e-12);
	assert_true(fabs(meas_residual_yaw_rate(&t) - 0.002) < 1e-12);
	meas_traj_free(&t);
}

static void test_spiral_loop_from_points(void **state)
{
	/* an unstable ship: the +r branch keeps its sign down to -2 deg and
	 * loses it at -3; the -r branch keeps it up to +4, loses it at +5 */
	meas_spiral_point p[] = {
		{wh_deg2rad(35), 0.006, 1},  {wh_deg2rad(0), 0.004, 1},
		{wh_deg2rad(-2), 0.003, 1},  {wh_deg2rad(-3), -0.005, 1},
		{wh_deg2rad(-35), -0.006, 1}, {wh_deg2rad(0), -0.004, 1},
		{wh_deg2rad(4), -0.0025, 1}, {wh_deg2rad(5), 0.005, 1},
	};
	meas_loop l;
	meas_spiral_loop(p, 8, &l);
	assert_false(l.stable);
	assert_true(fabs(wh_rad2deg(l.width_rad) - (4.5 - -2.5)) < 1e-9);
	/* height at the centre, 1 deg, on each branch by interpolation
	 * between its nearest holds: a hold after a jump belongs to the
	 * branch it jumped to, so +r lies between (0, 0.004) and (5, 0.005),
	 * -r between (0, -0.004) and (4, -0.0025) */
	double up = 0.004 + 0.001 * 1.0 / 5, dn = -0.004 + 0.0015 * 1.0 / 4;
	assert_true(fabs(l.height_rad_s - (up - dn)) < 1e-12);
	/* a stable ship: the sign follows the rudder through zero */
	meas_spiral_point q[] = {
		{wh_deg2rad(5), 0.003, 1}, {wh_deg2rad(0), 0.0, 1},
		{wh_deg2rad(-5), -0.003, 1},
	};
	meas_spiral_loop(q, 3, &l);
	assert_true(l.stable);
	assert_true(l.width_rad == 0);
	/* a stable ship with a propeller bias: both branches reverse between
	 * the same two steps, the port one after holding 0.5 deg */
	meas_spiral_point b[] = {
		{wh_deg2rad(1), 0.0002, 1},   {wh_deg2rad(0), -0.0006, 1},
		{wh_deg2rad(0), -0.0006, 1},  {wh_deg2rad(0.5), -0.0002, 1},
		{wh_deg2rad(1), 0.0002, 1},
	};
	meas_spiral_loop(b, 5, &l);
	assert_true(l.stable);
}

static void test_point_track(void **state)
{
	meas_traj t;
	circle(&t, 4.0, 500.0, 1, 0, 1, 1);
	double x[4096], y[4096];
	assert_true(t.n < 4096);
	meas_point_track(&t, 100, x, y);
	for (int i = 0; i < t.n; i++) {
		/* the bow 100 m ahead of a point on the circle, along its heading */
		double d = hypot(x[i] - t.s[i].x_m, y[i] - t.s[i].y_m);
		assert_true(fabs(d - 100) < 1e-9);
	}
	meas_traj_free(&t);
}

/* A half circle to starboard stands in for a Williamson turn: the
 * heading first reaches the reciprocal after pi R / U, 2 R across the
 * original track and level with the execute point. */
static void test_williamson_half_circle(void **state)
{
	meas_traj t;
	circle(&t, 4.0, 500.0, 1, 60, 0.75, 0.5);
	meas_williamson_fig f;
	assert_int_equal(meas_williamson(&t, &f), 0);
	double t_half = PI * 500 / 4.0, t_1deg = (PI - WH_DEG_RAD) * 500 / 4.0;
	/* first sample within 1 deg of the reciprocal: 0.5 s sampling */
	assert_true(f.time_to_reciprocal_s >= t_1deg - 1e-9);
	assert_true(f.time_to_reciprocal_s <= t_1deg + 0.5);
	assert_true(f.time_to_reciprocal_s < t_half);
	double th = f.time_to_reciprocal_s * 4.0 / 500;
	assert_true(fabs(f.lateral_offset_m - 500 * (1 - cos(th))) < 1e-6);
	assert_true(fabs(f.return_distance_m - 500 * sin(th)) < 1e-6);
	assert_true(fabs(f.max_excursion_m - f.lateral_offset_m) < 1e-9);
	meas_traj_free(&t);
	/* never on the reciprocal: no figures, all NAN */
	circle(&t, 4.0, 500.0, 1, 60, 0.3, 1);
	assert_int_equal(meas_williamson(&t, &f), -1);
	assert_true(isnan(f.lateral_offset_m) && isnan(f.time_to_reciprocal_s));
	meas_traj_free(&t);
}

/* The midship point of a ship whose centre of gravity runs a circle of
 * radius R: also a circle (same centre), of radius sqrt(R^2 + xb^2), and
 * its sway is v + xb r. */
static void test_traj_at_point(void **state)
{
	meas_traj t, mid;
	circle(&t, 4.0, 500.0, 1, 0, 1, 1);
	double xb = -10;
	meas_traj_at_point(&t, xb, &mid);
	assert_int_equal(mid.n, t.n);
	assert_int_equal(mid.n_execute, t.n_execute);
	for (int i = 0; i < t.n; i++) {
		double d = hypot(mid.s[i].x_m - 0, mid.s[i].y_m - 500);
		assert_true(fabs(d - hypot(500, xb)) < 1e-9);
		assert_true(fabs(mid.s[i].v_mps - (t.s[i].v_mps + xb * t.s[i].r_rad_s)) <
			    1e-15);
		assert_true(mid.s[i].psi_rad == t.s[i].psi_rad);
	}
	meas_turning f;
	assert_int_equal(meas_turning_circle(&mid, &f), 0);
	/* at 180 deg the midship point is 2 * 500 across, plus nothing: the
	 * offset is along the heading, which is then reversed */
	assert_true(fabs(f.tactical_diameter_m - 1000) < 0.05);
	meas_traj_free(&mid);
	meas_traj_free(&t);
}

static void test_interpolation(void **state)
{
	meas_traj t;
	meas_traj_init(&t, "lin");
	for (int i = 0; i < 3; i++) {
		meas_sample s = {.t_s = 10.0 * i, .psi_rad = 0.1 * i, .u_mps = 2.0 * i};
		meas_traj_push(&t, &s);
	}
	meas_sample s = meas_at(&t, 15);
	assert_true(fabs(s.psi_rad - 0.15) < 1e-12 && fabs(s.u_mps - 3) < 1e-12);
	assert_true(fabs(meas_time_heading_change(&t, 0, 1, 0.05) - 5) < 1e-9);
	assert_true(isnan(meas_time_heading_change(&t, 0, 1, 0.3)));
	assert_true(isnan(meas_time_heading_change(&t, 0, -1, 0.05)));
	meas_traj_free(&t);
}

/* meas_traj_ok: each of T1-T3 broken in turn, on a copy of a good one;
 * meas_traj_push keeps T1 by dropping a repeated time (a CSV's 1 ms). */
static void test_traj_invariants(void **state)
{
	meas_traj t;
	circle(&t, 4.0, 500.0, 1, 60, 1, 1);
	assert_true(meas_traj_ok(&t));
	int n = t.n;
	meas_sample again = t.s[n - 1];
	again.x_m += 1;
	meas_traj_push(&t, &again);
	assert_int_equal(t.n, n);
	assert_true(t.s[n - 1].x_m == again.x_m - 1);

	meas_traj b;
	meas_traj_at_point(&t, 0, &b);
	b.n = 1; /* T1: fewer than two samples */
	assert_false(meas_traj_ok(&b));
	b.n = n;
	b.s[10].t_s = b.s[9].t_s; /* T1: a repeated time */
	assert_false(meas_traj_ok(&b));
	meas_traj_free(&b);

	meas_traj_at_point(&t, 0, &b);
	b.s[200].psi_rad -= 2 * PI; /* T2: a wrapped heading */
	assert_false(meas_traj_ok(&b));
	meas_traj_free(&b);

	meas_traj_at_point(&t, 0, &b);
	b.execute_s[0] = b.s[n - 1].t_s + 1; /* T3: after the last sample */
	assert_false(meas_traj_ok(&b));
	b.execute_s[0] = 60;
	b.n_execute = 2;
	b.execute_s[1] = 50; /* T3: before the one before */
	assert_false(meas_traj_ok(&b));
	b.execute_s[1] = 60; /* the same time twice is allowed */
	assert_true(meas_traj_ok(&b));
	b.n_execute = 0; /* none at all: measured from the first sample */
	assert_true(meas_traj_ok(&b));
	meas_traj_free(&b);
	meas_traj_free(&t);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_turning_circle_exact),
		cmocka_unit_test(test_turning_without_steady_part),
		cmocka_unit_test(test_path_length_a1_14),
		cmocka_unit_test(test_zigzag_sine),
		cmocka_unit_test(test_zigzag_yaw_never_checked),
		cmocka_unit_test(test_stop_uniform),
		cmocka_unit_test(test_stop_never),
		cmocka_unit_test(test_final_yaw_rate),
		cmocka_unit_test(test_spiral_loop_from_points),
		cmocka_unit_test(test_point_track),
		cmocka_unit_test(test_williamson_half_circle),
		cmocka_unit_test(test_traj_at_point),
		cmocka_unit_test(test_interpolation),
		cmocka_unit_test(test_traj_invariants),
	};
	return cmocka_run_group_tests_name("measure", tests, NULL, NULL);
}
