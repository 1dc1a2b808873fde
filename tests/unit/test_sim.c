/*
 * test_sim.c - the simulation (sim/) against what the physics and the
 * manoeuvres' definitions require, not against numbers it printed before:
 * equilibria are states where the model's accelerations vanish, the linear
 * derivatives are the model's own slopes, a turn goes to the side asked
 * for and a zig-zag reverses its rudder at the switch heading, a crash stop
 * ends where u changes sign, and a hull without its propeller's asymmetry
 * turns to port as the mirror image of its turn to starboard.  The vessel
 * is samples/abs-vlcc.yaml.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sim/sim.h"

/* The sample as it is, and the sample without the terms that make port and
 * starboard differ (the propeller's side force Y'*, N'* and their eta
 * terms, even in v, r and delta). */
typedef struct fixture {
	vsl_vessel *v;
	hyd_model m;
	sim_ctx x;
	double uc;  /* the test speed */
	double rpm; /* of straight running at uc */
} fixture;

static fixture sample, sym;
static wh_diag diag;

static int load(fixture *f, int symmetric)
{
	f->v = vsl_load("samples/abs-vlcc.yaml", &diag);
	if (!f->v) {
		wh_diag_print(&diag, stderr);
		return -1;
	}
	vsl_condition *c = &f->v->conditions[0];
	if (symmetric)
		for (int i = 0; i < c->n_coefs; i++)
			if (strstr(c->coefs[i].name, "star"))
				c->coefs[i].value = 0;
	if (hyd_build(f->v, c, &f->m, &diag) < 0)
		return -1;
	f->uc = c->test_speed_mps;
	f->rpm = hyd_rpm_for_speed(&f->m, f->uc);
	return sim_ctx_init(&f->x, f->v, c, &f->m, &diag);
}

static void unload(fixture *f)
{
	sim_ctx_free(&f->x);
	hyd_free(&f->m);
	vsl_free(f->v);
}

static int setup(void **state)
{
	wh_diag_init(&diag);
	if (load(&sample, 0) < 0 || load(&sym, 1) < 0) {
		wh_diag_print(&diag, stderr);
		return -1;
	}
	return 0;
}

static int teardown(void **state)
{
	unload(&sample);
	unload(&sym);
	wh_diag_free(&diag);
	return 0;
}

static void near(const char *what, double got, double want, double tol)
{
	if (!(fabs(got - want) <= tol)) {
		print_error("%s: got %.9g, want %.9g (tolerance %.3g)\n", what, got,
			    want, tol);
		fail();
	}
}

/* The sizes the model's forces are measured against: rho/2 L^2 U^2 for
 * X and Y, one more L for N. */
static double force_scale(const fixture *f)
{
	return 0.5 * f->m.rho * f->m.L_m * f->m.L_m * f->uc * f->uc;
}

/* At an equilibrium udot = vdot = rdot = 0: the model's forces, with the
 * rigid-body terms of a steady turn, balance. */
static void assert_balanced(const fixture *f, const sim_steady *s, double rpm)
{
	double acc[3];
	hyd_state st = {s->u_mps, s->v_mps, s->r_rad_s};
	hyd_accel(&f->m, st, s->helm_rad, rpm, acc);
	/* 1e-9 g forward and sideways; rdot as the sway at the bow */
	near("udot", acc[0], 0, 1e-8);
	near("vdot", acc[1], 0, 1e-8);
	near("rdot L/2", acc[2] * f->m.L_m / 2, 0, 1e-8);
}

static void test_straight_line_equilibrium(void **state)
{
	sim_steady eq;
	assert_int_equal(sim_equilibrium(&sample.x, sample.rpm, 0, NULL, &eq), 0);
	near("r", eq.r_rad_s, 0, 1e-12);
	assert_balanced(&sample, &eq, sample.rpm);
	/* straight ahead: the forces themselves vanish (no turn to balance) */
	double f[3];
	hyd_forces(&sample.m, (hyd_state){eq.u_mps, eq.v_mps, 0}, eq.helm_rad,
		   sample.rpm, f);
	double F = force_scale(&sample);
	near("X / (rho/2 L^2 U^2)", f[HYD_X] / F, 0, 1e-9);
	near("Y / (rho/2 L^2 U^2)", f[HYD_Y] / F, 0, 1e-9);
	near("N / (rho/2 L^3 U^2)", f[HYD_N] / (F * sample.m.L_m), 0, 1e-9);
	/* thrust equals resistance at eta = 1 (a + b + c = 0 in set 2), so
	 * u is the commanded speed but for the small rudder's drag; a small
	 * helm and drift hold the propeller's side force */
	near("u / u_c", eq.u_mps / sample.uc, 1, 1e-3);
	assert_true(fabs(eq.helm_rad) < wh_deg2rad(2));
	assert_true(fabs(eq.v_mps) < 0.01 * sample.uc);
}

static void test_equilibrium_faster_for_higher_speed(void **state)
{
	double kn[] = {5, 8, 12, 15};
	double u_prev = 0;
	for (size_t i = 0; i < sizeof kn / sizeof kn[0]; i++) {
		double uc = kn[i] * WH_KN_MPS;
		double rpm = hyd_rpm_for_speed(&sample.m, uc);
		sim_steady eq;
		assert_int_equal(sim_equilibrium(&sample.x, rpm, 0, NULL, &eq), 0);
		assert_balanced(&sample, &eq, rpm);
		assert_true(eq.u_mps > u_prev);
		u_prev = eq.u_mps;
	}
}

static void test_steady_turn_equilibrium(void **state)
{
	/* turning steadily at r: the forces balance -m u r (and x_G terms).
	 * r = 0.005 rad/s is outside the sample's hysteresis loop (a hard-over
	 * turn settles near 0.0057), where the helm has the turn's side */
	for (int side = -1; side <= 1; side += 2) {
		sim_steady eq;
		double r = side * 0.005;
		assert_int_equal(sim_equilibrium(&sample.x, sample.rpm, r, NULL, &eq), 0);
		near("r", eq.r_rad_s, r, 1e-12);
		assert_balanced(&sample, &eq, sample.rpm);
		/* a turn to starboard needs starboard helm, and slows the ship */
		assert_true(eq.helm_rad * side > 0);
		assert_true(eq.u_mps < sample.uc);
	}
}

static void test_stability_of_steady_states(void **state)
{
	/* the sample is straight-line unstable (Table 11: loop width > 0):
	 * the straight-line state is unstable, as the linear theory says */
	sim_steady eq;
	assert_int_equal(sim_equilibrium(&sample.x, sample.rpm, 0, NULL, &eq), 0);
	sim_linear lin;
	assert_int_equal(sim_linearise(&sample.x, sample.uc, &lin), 0);
	assert_int_equal(lin.stable, 0);
	assert_int_equal(sim_steady_stable(&sample.m, &eq, sample.rpm), 0);
	/* a hard-over turn settles: its steady state is stable */
	sim_steady turn;
	assert_int_equal(sim_equilibrium(&sample.x, sample.rpm, 0.005, NULL, &turn), 0);
	assert_int_equal(sim_steady_stable(&sample.m, &turn, sample.rpm), 1);
}

/* dF[eq]/d(var) by central differences at straight motion at U (v, r, or
 * delta in the model's sign = -helm), with steps of our own. */
static double slope(const hyd_model *m, double U, int eq, int var)
{
	double h = var == 0 ? 1e-7 * U : var == 1 ? 1e-7 * U / m->L_m : 1e-7;
	double fp[3], fm[3];
	hyd_state sp = {U, var == 0 ? h : 0, var == 1 ? h : 0};
	hyd_state sm = {U, var == 0 ? -h : 0, var == 1 ? -h : 0};
	hyd_guide_forces(m, sp, var == 2 ? -h : 0, U, fp);
	hyd_guide_forces(m, sm, var == 2 ? h : 0, U, fm);
	return (fp[eq] - fm[eq]) / (2 * h);
}

static void test_linearise_is_the_model_slope(void **state)
{
	const hyd_model *m = &sample.m;
	double U = sample.uc, L = m->L_m, q = 0.5 * m->rho;
	sim_linear o;
	assert_int_equal(sim_linearise(&sample.x, U, &o), 0);
	/* the prime system: Y'v = (dY/dv) / (rho/2 L^2 U) and so on */
	double yv = slope(m, U, HYD_Y, 0) / (q * L * L * U);
	double yr = slope(m, U, HYD_Y, 1) / (q * pow(L, 3) * U);
	double nv = slope(m, U, HYD_N, 0) / (q * pow(L, 3) * U);
	double nr = slope(m, U, HYD_N, 1) / (q * pow(L, 4) * U);
	double yd = slope(m, U, HYD_Y, 2) / (q * L * L * U * U);
	double nd = slope(m, U, HYD_N, 2) / (q * pow(L, 3) * U * U);
	near("Y'v", o.yv, yv, 1e-4 * fabs(yv));
	near("Y'r", o.yr, yr, 1e-4 * fabs(yr));
	near("N'v", o.nv, nv, 1e-4 * fabs(nv));
	near("N'r", o.nr, nr, 1e-4 * fabs(nr));
	near("Y'delta", o.yd, yd, 1e-4 * fabs(yd));
	near("N'delta", o.nd, nd, 1e-4 * fabs(nd));
	/* at u = u_c (eta = 1) every (eta - 1) and |.| term drops out of the
	 * slope: what is left is the table's linear coefficient (Table 4) */
	near("Y'v = Yv", o.yv, -0.011, 1e-3 * 0.011);
	near("Y'r = Yr", o.yr, 0.00394, 1e-3 * 0.00394);
	near("N'v = Nv", o.nv, -0.00798, 1e-3 * 0.00798);
	near("N'r = Nr", o.nr, -0.00294, 1e-3 * 0.00294);
	near("Y'delta = Yd", o.yd, 0.00416, 1e-3 * 0.00416);
	near("N'delta = Nd", o.nd, -0.00216, 1e-3 * 0.00216);
	/* m' = m / (rho/2 L^3); (A3.46) c from these, and (A3.51) */
	near("m'", o.m, m->mass_kg / (q * L * L * L), 1e-12);
	double c = o.yv * (o.nr - o.m * o.xg) - (o.yr - o.m) * o.nv;
	near("c", o.c, c, 1e-6 * fabs(c));
	assert_true(o.c < 0);
	/* eigenvalues solve a l^2 + b l + c = 0 */
	for (int i = 0; i < 2; i++) {
		double re = o.lambda_re[i], im = o.lambda_im[i];
		double pr = o.a * (re * re - im * im) + o.b * re + o.c;
		double pi = o.a * 2 * re * im + o.b * im;
		near("characteristic polynomial (real)", pr, 0, 1e-9 * fabs(o.c));
		near("characteristic polynomial (imaginary)", pi, 0, 1e-9 * fabs(o.c));
		near("lambda in 1/s", o.lambda_s[i], re * U / L, 1e-12);
	}
}

static double heading_change(const meas_traj *t, double t_s)
{
	return meas_at(t, t_s).psi_rad - meas_at(t, t->execute_s[0]).psi_rad;
}

/* Across the approach course from the execute point, + starboard. */
static double across(const meas_traj *t, double t_s)
{
	meas_sample e = meas_at(t, t->execute_s[0]), s = meas_at(t, t_s);
	return -(s.x_m - e.x_m) * sin(e.psi_rad) + (s.y_m - e.y_m) * cos(e.psi_rad);
}

static void test_turning_to_the_side_asked(void **state)
{
	for (int side = -1; side <= 1; side += 2) {
		sim_run run;
		assert_int_equal(sim_turning(&sample.x, side, &run), 0);
		const meas_traj *t = &run.traj;
		assert_true(t->n >= 2 && t->n_execute >= 1);
		double end = t->s[t->n - 1].t_s;
		/* the rudder goes hard over to that side */
		meas_sample last = t->s[t->n - 1];
		near("helm", last.helm_rad, side * sample.m.max_helm_rad, 1e-9);
		/* and the ship turns that way, through at least two full turns */
		assert_true(side * heading_change(t, end) >= wh_deg2rad(720) - 1e-6);
		assert_true(side * last.r_rad_s > 0);
		/* the transfer is to that side */
		double t90 = meas_time_heading_change(t, t->execute_s[0], side,
						      wh_deg2rad(90));
		assert_true(isfinite(t90));
		assert_true(side * across(t, t90) > 0);
		meas_traj_free(&run.traj);
	}
}

static void test_symmetric_hull_mirrors(void **state)
{
	sim_steady eq;
	assert_int_equal(sim_equilibrium(&sym.x, sym.rpm, 0, NULL, &eq), 0);
	near("neutral helm of a symmetric hull", eq.helm_rad, 0, 1e-9);
	near("drift of a symmetric hull", eq.v_mps, 0, 1e-9);
	sim_run s, p;
	assert_int_equal(sim_turning(&sym.x, 1, &s), 0);
	assert_int_equal(sim_turning(&sym.x, -1, &p), 0);
	const meas_traj *ts = &s.traj, *tp = &p.traj;
	near("execute", tp->execute_s[0], ts->execute_s[0], 1e-9);
	double end = fmin(ts->s[ts->n - 1].t_s, tp->s[tp->n - 1].t_s);
	double L = sym.m.L_m;
	for (double t = ts->execute_s[0]; t <= end; t += 30) {
		meas_sample a = meas_at(ts, t), b = meas_at(tp, t);
		near("heading change, port = -starboard", heading_change(tp, t),
		     -heading_change(ts, t), 1e-4);
		near("across, port = -starboard", across(tp, t), -across(ts, t),
		     1e-4 * L);
		near("u, port = starboard", b.u_mps, a.u_mps, 1e-5 * sym.uc);
		near("v, port = -starboard", b.v_mps, -a.v_mps, 1e-5 * sym.uc);
		near("r, port = -starboard", b.r_rad_s, -a.r_rad_s, 1e-5 * sym.uc / L);
		near("helm, port = -starboard", b.helm_rad, -a.helm_rad, 1e-9);
	}
	meas_traj_free(&s.traj);
	meas_traj_free(&p.traj);
}

static void check_zigzag(double side, double angle_deg)
{
	double angle = wh_deg2rad(angle_deg);
	sim_run run;
	assert_int_equal(sim_zigzag(&sample.x, side, angle, &run), 0);
	const meas_traj *t = &run.traj;
	/* the first execute, then the four reversals that end the run */
	assert_true(t->n_execute >= 5);
	double rate = sample.v->rudder.rate_rad_s;
	/* the first order: the rudder at angle to that side once it got there */
	meas_sample e0 = meas_at(t, t->execute_s[0] + 2 * angle / rate);
	near("first rudder order", e0.helm_rad, side * angle, 1e-6);
	for (int k = 1; k < t->n_execute; k++) {
		double te = t->execute_s[k];
		/* each reversal is at the switch heading, alternately to the
		 * side of the first order and to the other */
		double want = (k % 2 ? side : -side) * angle;
		near("heading change at a reversal", heading_change(t, te), want,
		     wh_deg2rad(0.01));
		/* the rudder, at the order before, crosses to the other side
		 * at its rate */
		double before = meas_at(t, te - 1e-3).helm_rad;
		near("helm at the reversal", before, want, 1e-6);
		double te_after = te + 2 * angle / rate + 1;
		if (te_after < t->s[t->n - 1].t_s) {
			double after = meas_at(t, te_after).helm_rad;
			near("helm after the reversal", after, -want, 1e-6);
		}
	}
	meas_traj_free(&run.traj);
}

static void test_zigzag_reverses_at_the_switch_heading(void **state)
{
	check_zigzag(1, 10);
	check_zigzag(-1, 10);
	check_zigzag(1, 20);
	check_zigzag(-1, 20);
}

static void test_crash_stop_ends_dead_in_water(void **state)
{
	double rpm0 = hyd_rpm_for_uc(&sample.m, sample.uc);
	sim_run run;
	memset(&run, 0, sizeof run);
	assert_int_equal(sim_stop(&sample.x, rpm0, 0, &run), 0);
	const meas_traj *t = &run.traj;
	double te = t->execute_s[0];
	assert_true(meas_at(t, te).u_mps > 0.9 * sample.uc);
	/* the run ends where u changes sign, after the engine went astern */
	meas_sample last = t->s[t->n - 1];
	near("u at the end", last.u_mps, 0, 1e-3);
	double min_rpm = 0;
	for (int i = 0; i < t->n; i++) {
		if (t->s[i].t_s < last.t_s)
			assert_true(t->s[i].u_mps > 0);
		min_rpm = fmin(min_rpm, t->s[i].rpm);
	}
	assert_true(min_rpm < 0);
	meas_stop_fig fig;
	assert_int_equal(meas_stop(t, &fig), 0);
	near("time to stop", fig.time_to_stop_s, last.t_s - te, 1e-6 * last.t_s);
	assert_true(fig.head_reach_m > 0);
	meas_traj_free(&run.traj);
}

/* The stopping figures of a stop from each ahead order of f, fastest
 * first (the table is sorted by drive rpm); checks the rpm history on the
 * way: 0 rpm once the engine has answered and the propeller has
 * windmilled for the engine's run-down scaled by the approach speed. */
static int stops_from_orders(fixture *f, meas_stop_fig *fig, double *uc0,
			     int cap)
{
	const vsl_vessel *v = f->v;
	const vsl_condition *c = &v->conditions[0];
	double react = v->engine.reaction_delay_s;
	double run_down = v->engine.time_to_stop_s - react;
	int n = 0;
	for (int i = 0; i < v->n_orders && n < cap; i++) {
		const vsl_engine_order *o = &v->orders[i];
		double rpm0 = vsl_order_drive_rpm(v, o);
		if (!(rpm0 > 0) || !(vsl_order_speed_mps(o, c) > 0))
			continue;
		sim_run run;
		memset(&run, 0, sizeof run);
		assert_int_equal(sim_stop_order(&f->x, o, 0, &run), 0);
		const meas_traj *t = &run.traj;
		double te = t->execute_s[0];
		uc0[n] = hyd_uc_from_rpm(&f->m, rpm0);
		double t0 = react + run_down * uc0[n] / f->uc;
		near("rpm before the engine answers", meas_at(t, te + react / 2).rpm,
		     rpm0, 1e-9);
		near("rpm when the shaft stops", meas_at(t, te + t0).rpm, 0, 1e-6);
		assert_true(meas_at(t, te + t0 - 1).rpm > 0);
		assert_int_equal(meas_stop(t, &fig[n]), 0);
		meas_traj_free(&run.traj);
		n++;
	}
	return n;
}

static void test_stopping_from_each_order(void **state)
{
	meas_stop_fig fig[16];
	double uc0[16];
	/* The sample's five ahead orders: from full sea to dead slow ahead,
	 * each slower, each stopping in a shorter head reach. */
	int n = stops_from_orders(&sample, fig, uc0, 16);
	assert_int_equal(n, 5);
	for (int k = 1; k < n; k++) {
		assert_true(uc0[k] < uc0[k - 1]);
		if (!(fig[k].head_reach_m < fig[k - 1].head_reach_m)) {
			print_error("head reach from order %d: %.1f m, not below "
				    "%.1f m from the faster order %d\n",
				    k, fig[k].head_reach_m,
				    fig[k - 1].head_reach_m, k - 1);
			fail();
		}
	}
	/* The order at the test speed is the crash stop: the same schedule,
	 * the same figures, to the bit. */
	sim_run run;
	memset(&run, 0, sizeof run);
	double test_rpm = hyd_rpm_for_uc(&sample.m, sample.uc);
	assert_true(uc0[0] == hyd_uc_from_rpm(&sample.m, test_rpm));
	assert_int_equal(sim_stop(&sample.x, test_rpm, 0, &run), 0);
	meas_stop_fig crash;
	assert_int_equal(meas_stop(&run.traj, &crash), 0);
	assert_true(crash.time_to_stop_s == fig[0].time_to_stop_s);
	assert_true(crash.head_reach_m == fig[0].head_reach_m);
	meas_traj_free(&run.traj);

	/* Time to stop.  On a straight track - the hull without the
	 * propeller's side force, which keeps its heading - a slower
	 * approach stops sooner, as well as shorter.  The sample itself
	 * swings (to port, up to 190 deg from full sea, 20 deg the other way
	 * from dead slow), and u changes sign when the swing has turned the
	 * way off the bow, not when the ship has no way on; its times to
	 * stop from the five orders (10.6 to 11.5 min) follow the swing, not
	 * the approach speed, and are not checked for an order here. */
	n = stops_from_orders(&sym, fig, uc0, 16);
	assert_int_equal(n, 5);
	for (int k = 1; k < n; k++) {
		if (!(fig[k].time_to_stop_s < fig[k - 1].time_to_stop_s) ||
		    !(fig[k].head_reach_m < fig[k - 1].head_reach_m)) {
			print_error("straight stop from order %d: %.1f s, %.1f m; "
				    "from the faster order before: %.1f s, %.1f m\n",
				    k, fig[k].time_to_stop_s, fig[k].head_reach_m,
				    fig[k - 1].time_to_stop_s,
				    fig[k - 1].head_reach_m);
			fail();
		}
		near("lateral deviation of a straight stop",
		     fig[k].lateral_deviation_m, 0, 1e-3);
	}
}

/* An order's own time to stop and time to full reverse (the yard's table)
 * replace the derived ones in its stop. */
static void test_stopping_with_the_orders_own_times(void **state)
{
	vsl_engine_order o = sample.v->orders[3]; /* slow ahead, 40 rpm */
	assert_true(vsl_order_drive_rpm(sample.v, &o) == 40);
	o.time_to_stop_s = 90;
	o.time_to_full_reverse_s = 45;
	sim_run run;
	memset(&run, 0, sizeof run);
	assert_int_equal(sim_stop_order(&sample.x, &o, 0, &run), 0);
	const meas_traj *t = &run.traj;
	double te = t->execute_s[0], cam = sample.v->engine.camshaft_reversal_s;
	double full = -sample.v->engine.reverse_rpm;
	assert_true(meas_at(t, te + 89).rpm > 0);
	near("0 rpm at the order's time to stop", meas_at(t, te + 90).rpm, 0,
	     1e-6);
	near("still 0 rpm at the end of the camshaft's reversal",
	     meas_at(t, te + 90 + cam).rpm, 0, 1e-6);
	assert_true(meas_at(t, te + 90 + cam + 44).rpm > full);
	near("full astern after the order's time to full reverse",
	     meas_at(t, te + 90 + cam + 45).rpm, full, 1e-6);
	meas_traj_free(&run.traj);
}

static void test_pullout_of_an_unstable_ship(void **state)
{
	/* rudder to midships after a steady turn: a straight-line unstable
	 * ship keeps turning to the same side (Appendix 3: residual yaw) */
	for (int side = -1; side <= 1; side += 2) {
		sim_run run;
		assert_int_equal(sim_pullout(&sample.x, side, &run), 0);
		const meas_traj *t = &run.traj;
		meas_sample last = t->s[t->n - 1];
		near("helm at the end", last.helm_rad, 0, 1e-9);
		assert_true(side * meas_residual_yaw_rate(t) > 0);
		meas_traj_free(&run.traj);
	}
}

static void test_condition_runs_every_manoeuvre(void **state)
{
	sim_result r;
	assert_int_equal(sim_condition(&sample.x, &r), 0);
	sim_steady eq;
	assert_int_equal(sim_equilibrium(&sample.x, sample.rpm, 0, NULL, &eq), 0);
	near("neutral helm", r.neutral_helm_rad, eq.helm_rad, 1e-9);
	near("approach u", r.approach.u_mps, eq.u_mps, 1e-9);
	const char *names[] = {"turning_starboard", "turning_port",
			       "zigzag_10_starboard", "zigzag_10_port",
			       "zigzag_20_starboard", "zigzag_20_port",
			       "pullout_starboard", "pullout_port", "crash_stop"};
	for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
		const sim_run *run = sim_find(&r, names[i]);
		if (!run) {
			print_error("no run %s\n", names[i]);
			fail();
		}
		assert_true(run->traj.n >= 2);
		/* every run starts on the approach course at the equilibrium */
		near("u at the start", run->traj.s[0].u_mps, eq.u_mps, 1e-6 * eq.u_mps);
		near("helm at the start", run->traj.s[0].helm_rad, eq.helm_rad, 1e-9);
	}
	/* I4 held in every run: the rows interpolated from each step's
	 * polynomial were CVodeGetDky's, never switched off */
	for (int i = 0; i < r.n_runs; i++)
		if (r.runs[i].stats.interp_off) {
			print_error("%s: I4 failed, rows from CVodeGetDky\n",
				    r.runs[i].name);
			fail();
		}
	/* the loop of an unstable ship: two folds, a width > 0 */
	assert_int_equal(r.curve.stable, 0);
	assert_true(r.curve.loop_width_rad > 0);
	sim_result_free(&r);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_straight_line_equilibrium),
		cmocka_unit_test(test_equilibrium_faster_for_higher_speed),
		cmocka_unit_test(test_steady_turn_equilibrium),
		cmocka_unit_test(test_stability_of_steady_states),
		cmocka_unit_test(test_linearise_is_the_model_slope),
		cmocka_unit_test(test_turning_to_the_side_asked),
		cmocka_unit_test(test_symmetric_hull_mirrors),
		cmocka_unit_test(test_zigzag_reverses_at_the_switch_heading),
		cmocka_unit_test(test_crash_stop_ends_dead_in_water),
		cmocka_unit_test(test_stopping_from_each_order),
		cmocka_unit_test(test_stopping_with_the_orders_own_times),
		cmocka_unit_test(test_pullout_of_an_unstable_ship),
		cmocka_unit_test(test_condition_runs_every_manoeuvre),
	};
	return cmocka_run_group_tests(tests, setup, teardown);
}
