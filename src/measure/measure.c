/*
 * measure.c - figures of a manoeuvre from its Trajectory, the same for a
 * simulation and a sea trial.
 *
 * Definitions (Guide Section 2 and Section 1/4; IMO MSC.137(76)):
 *   advance        distance along the approach heading from the execute
 *                  to where the heading has changed by 90 deg
 *   transfer       distance across it at the same point
 *   tactical diam. distance across it where the heading has changed 180 deg
 *   steady diam.   mean distance between positions 180 deg of heading apart
 *                  over the last full turn (needs >= 720 deg of turn)
 *   overshoot      heading excursion beyond the switch angle after a
 *                  rudder reversal, to the next heading peak (r = 0)
 *   head reach     distance along the approach heading from the execute to
 *                  dead in water (u = 0); track reach by (A1.14)
 */
#include "measure/measure.h"

#include "core/core.h"

#include <assert.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void meas_traj_init(meas_traj *t, const char *name)
{
	memset(t, 0, sizeof *t);
	snprintf(t->name, sizeof t->name, "%s", name ? name : "");
}

void meas_traj_free(meas_traj *t)
{
	free(t->s);
	t->s = NULL;
	t->n = t->cap = 0;
}

/* T1's order and T2 between sample i and the one before it: what
 * meas_traj_ok checks of every pair, for the newest one only (O(1)). */
static inline int sample_ok(const meas_traj *t, int i)
{
	const meas_sample *a = &t->s[i - 1], *b = &t->s[i];
	return b->t_s > a->t_s && fabs(b->psi_rad - a->psi_rad) < WH_PI;
}

int meas_traj_ok(const meas_traj *t)
{
	/* T1 */
	if (t->n < 2 || !t->s)
		return 0;
	for (int i = 1; i < t->n; i++)
		if (!(t->s[i].t_s > t->s[i - 1].t_s))
			return 0;
	/* T2 */
	for (int i = 1; i < t->n; i++)
		if (!(fabs(t->s[i].psi_rad - t->s[i - 1].psi_rad) < WH_PI))
			return 0;
	/* T3 */
	if (t->n_execute < 0 || t->n_execute > MEAS_MAX_EXECUTES)
		return 0;
	for (int k = 0; k < t->n_execute; k++)
		if (!(t->execute_s[k] >= t->s[0].t_s &&
		      t->execute_s[k] <= t->s[t->n - 1].t_s) ||
		    (k > 0 && !(t->execute_s[k] >= t->execute_s[k - 1])))
			return 0;
	return 1;
}

void meas_traj_push(meas_traj *t, const meas_sample *s)
{
	if (t->n && !(s->t_s > t->s[t->n - 1].t_s))
		return; /* keeps T1 */
	if (t->n == t->cap) {
		t->cap = t->cap ? 2 * t->cap : 1024;
		t->s = wh_xrealloc(t->s, (size_t)t->cap * sizeof *t->s);
	}
	t->s[t->n++] = *s;
	assert( t->n < 2 || sample_ok(t, t->n - 1) );
}

void meas_traj_add_execute(meas_traj *t, double t_s)
{
	if (t->n_execute < MEAS_MAX_EXECUTES)
		t->execute_s[t->n_execute++] = t_s;
	/* T3 so far: the samples may come after the executes (a CSV's
	 * header) or go on past them (a simulation), so only the order */
	assert( t->n_execute < 2 ||
		t->execute_s[t->n_execute - 1] >= t->execute_s[t->n_execute - 2] );
}

/* Index i with s[i].t <= t < s[i+1].t, clamped to [0, n-2]. */
static int seg(const meas_traj *t, double ts)
{
	int lo = 0, hi = t->n - 1;
	if (ts <= t->s[0].t_s)
		return 0;
	if (ts >= t->s[hi].t_s)
		return hi - 1;
	while (hi - lo > 1) {
		int mid = (lo + hi) / 2;
		if (t->s[mid].t_s <= ts)
			lo = mid;
		else
			hi = mid;
	}
	return lo;
}

meas_sample meas_at(const meas_traj *t, double ts)
{
	/* called per point by its users: the O(1) part of meas_traj_ok only
	 * (the functions that loop over a trajectory assert the whole) */
	assert( t->n >= 2 );
	int i = seg(t, ts);
	const meas_sample *a = &t->s[i], *b = &t->s[i + 1];
	double f = (ts - a->t_s) / (b->t_s - a->t_s);
	f = wh_clamp(f, 0, 1);
#define LERP(field) (a->field + f * (b->field - a->field))
	meas_sample s = {LERP(t_s),     LERP(x_m),     LERP(y_m),
			 LERP(psi_rad), LERP(u_mps),   LERP(v_mps),
			 LERP(r_rad_s), LERP(helm_rad), LERP(rpm)};
#undef LERP
	return s;
}

double meas_path_length(const meas_traj *t, double t0, double t1)
{
	assert( meas_traj_ok(t) );
	if (t1 <= t0)
		return 0;
	meas_sample p = meas_at(t, t0);
	double len = 0;
	for (int i = seg(t, t0) + 1; i < t->n && t->s[i].t_s < t1; i++) {
		len += hypot(t->s[i].x_m - p.x_m, t->s[i].y_m - p.y_m); /* (A1.14) */
		p = t->s[i];
	}
	meas_sample e = meas_at(t, t1);
	return len + hypot(e.x_m - p.x_m, e.y_m - p.y_m);
}

double meas_time_heading_change(const meas_traj *t, double t_from,
				double sign, double dpsi)
{
	assert( meas_traj_ok(t) );
	double psi0 = meas_at(t, t_from).psi_rad;
	double prev_t = t_from, prev = 0;
	for (int i = seg(t, t_from) + 1; i < t->n; i++) {
		double cur = sign * (t->s[i].psi_rad - psi0);
		if (cur >= dpsi) {
			double f = (dpsi - prev) / (cur - prev);
			return prev_t + f * (t->s[i].t_s - prev_t);
		}
		prev = cur;
		prev_t = t->s[i].t_s;
	}
	return NAN;
}

void meas_point_track(const meas_traj *t, double xb, double *x, double *y)
{
	assert( t->n == 0 || meas_traj_ok(t) ); /* a zig-zag not run is empty */
	for (int i = 0; i < t->n; i++) {
		x[i] = t->s[i].x_m + xb * cos(t->s[i].psi_rad);
		y[i] = t->s[i].y_m + xb * sin(t->s[i].psi_rad);
	}
}

/* Position of sample s relative to the execute point e, in the frame of
 * the approach heading: along (ahead) and across (to starboard). */
static void rel(const meas_sample *e, const meas_sample *s, double *along,
		double *across)
{
	double dx = s->x_m - e->x_m, dy = s->y_m - e->y_m;
	double c = cos(e->psi_rad), sn = sin(e->psi_rad);
	*along = dx * c + dy * sn;
	*across = -dx * sn + dy * c;
}

/* Time-mean of the speed through the water, hypot(u, v), from t0 to t1. */
static double mean_speed(const meas_traj *t, double t0, double t1)
{
	if (!(t1 > t0))
		return NAN;
	double sum = 0;
	meas_sample p = meas_at(t, t0);
	for (int i = seg(t, t0) + 1; i <= t->n; i++) {
		meas_sample c = i < t->n && t->s[i].t_s < t1 ? t->s[i] : meas_at(t, t1);
		sum += 0.5 * (hypot(p.u_mps, p.v_mps) + hypot(c.u_mps, c.v_mps)) *
		       (c.t_s - p.t_s);
		p = c;
		if (c.t_s >= t1)
			break;
	}
	return sum / (t1 - t0);
}

static double execute_time(const meas_traj *t)
{
	return t->n_execute ? t->execute_s[0] : t->s[0].t_s;
}

void meas_execute_frame(const meas_traj *t, double xb, double *along,
			double *across)
{
	assert( meas_traj_ok(t) );
	meas_sample e = meas_at(t, execute_time(t));
	for (int i = 0; i < t->n; i++) {
		meas_sample p = t->s[i];
		p.x_m += xb * cos(p.psi_rad);
		p.y_m += xb * sin(p.psi_rad);
		double a, c;
		rel(&e, &p, &a, &c);
		if (along)
			along[i] = a;
		if (across)
			across[i] = c;
	}
}

void meas_traj_at_point(const meas_traj *t, double xb, meas_traj *out)
{
	assert( t->n == 0 || meas_traj_ok(t) ); /* a zig-zag not run is empty */
	meas_traj_init(out, t->name);
	memcpy(out->execute_s, t->execute_s, sizeof t->execute_s);
	out->n_execute = t->n_execute;
	out->cap = out->n = t->n;
	out->s = wh_xcalloc((size_t)(t->n ? t->n : 1), sizeof *out->s);
	for (int i = 0; i < t->n; i++) {
		meas_sample p = t->s[i];
		p.x_m += xb * cos(p.psi_rad);
		p.y_m += xb * sin(p.psi_rad);
		p.v_mps += xb * p.r_rad_s;
		out->s[i] = p;
	}
	assert( out->n == 0 || meas_traj_ok(out) );
}

double meas_heading_rel(const meas_traj *t, int i)
{
	/* called per sample: meas_at's O(1) part of meas_traj_ok */
	assert( 0 <= i && i < t->n );
	return t->s[i].psi_rad - meas_at(t, execute_time(t)).psi_rad;
}

/* Turning side from the heading change at the end (+1 starboard). */
static double turn_side(const meas_traj *t, double t0)
{
	double d = t->s[t->n - 1].psi_rad - meas_at(t, t0).psi_rad;
	return d >= 0 ? 1 : -1;
}

int meas_turning_circle(const meas_traj *t, meas_turning *o)
{
	assert( meas_traj_ok(t) );
	memset(o, 0, sizeof *o);
	double t0 = execute_time(t);
	meas_sample e = meas_at(t, t0);
	o->side = turn_side(t, t0);
	for (int k = 0; k < 4; k++) {
		double th = meas_time_heading_change(t, t0, o->side,
						     (k + 1) * 0.5 * WH_PI);
		o->time_to_heading_s[k] = th - t0;
		if (isfinite(th)) {
			meas_sample s = meas_at(t, th);
			o->speed_at_heading_mps[k] = hypot(s.u_mps, s.v_mps);
		} else {
			o->speed_at_heading_mps[k] = NAN;
		}
	}
	double t90 = t0 + o->time_to_heading_s[0];
	double t180 = t0 + o->time_to_heading_s[1];
	if (!isfinite(t180))
		return -1;
	double along, across;
	meas_sample s90 = meas_at(t, t90), s180 = meas_at(t, t180);
	rel(&e, &s90, &along, &across);
	o->advance_m = along;
	o->transfer_m = across * o->side;
	rel(&e, &s180, &along, &across);
	o->tactical_diameter_m = across * o->side;

	/* peak and final yaw rate */
	for (int i = 0; i < t->n; i++)
		if (t->s[i].t_s >= t0 &&
		    fabs(t->s[i].r_rad_s) > fabs(o->peak_yaw_rate_rad_s))
			o->peak_yaw_rate_rad_s = t->s[i].r_rad_s;
	o->final_yaw_rate_rad_s = t->s[t->n - 1].r_rad_s;

	/* steady figures over the last full turn, at whole multiples of
	 * 90 deg of heading change (a simulation samples them exactly) */
	double total = o->side * (t->s[t->n - 1].psi_rad - e.psi_rad);
	o->steady_diameter_m = o->steady_speed_mps = NAN;
	if (total < 4 * WH_PI - 1e-6)
		return 0;
	double q = 0.5 * WH_PI;
	double start = ceil((total - 2 * WH_PI) / q - 1e-9) * q, sum = 0;
	int n = 0;
	for (int k = 0; k < 4 && start + k * q + WH_PI <= total + 1e-9; k++) {
		double a = start + k * q;
		double ta = meas_time_heading_change(t, t0, o->side, a);
		double tb = meas_time_heading_change(t, t0, o->side, a + WH_PI);
		if (!isfinite(ta) || !isfinite(tb))
			continue;
		meas_sample sa = meas_at(t, ta), sb = meas_at(t, tb);
		sum += hypot(sa.x_m - sb.x_m, sa.y_m - sb.y_m);
		n++;
	}
	if (n)
		o->steady_diameter_m = sum / n;
	double ts = meas_time_heading_change(t, t0, o->side, total - 2 * WH_PI);
	if (isfinite(ts))
		o->steady_speed_mps = mean_speed(t, ts, t->s[t->n - 1].t_s);
	return 0;
}

/* Heading relative to psi0 at the first heading peak (r changes sign)
 * after time ta; *tp gets its time.  NAN when none. */
static double next_peak(const meas_traj *t, double ta, double psi0,
			double *tp)
{
	int i = seg(t, ta) + 1;
	for (; i + 1 < t->n; i++) {
		double r0 = t->s[i].r_rad_s, r1 = t->s[i + 1].r_rad_s;
		if (r0 == 0 || (r0 > 0) != (r1 > 0)) {
			double f = r0 == 0 ? 0 : r0 / (r0 - r1);
			double tt = t->s[i].t_s + f * (t->s[i + 1].t_s - t->s[i].t_s);
			*tp = tt;
			return meas_at(t, tt).psi_rad - psi0;
		}
	}
	*tp = NAN;
	return NAN;
}

int meas_zigzag(const meas_traj *t, double sw, meas_zigzag_fig *o)
{
	assert( meas_traj_ok(t) );
	memset(o, 0, sizeof *o);
	o->switch_rad = sw;
	double t0 = execute_time(t);
	meas_sample e = meas_at(t, t0);
	o->n_execute = t->n_execute;
	for (int i = 0; i < t->n_execute; i++)
		o->execute_s[i] = t->execute_s[i] - t0;
	/* the side of the first rudder: where the heading went by the
	 * second execute (robust for recorded trials too) */
	double t_sw = t->n_execute > 1 ? t->execute_s[1] : t->s[t->n - 1].t_s;
	o->side = meas_at(t, t_sw).psi_rad >= e.psi_rad ? 1 : -1;
	o->first_overshoot_rad = o->second_overshoot_rad = NAN;
	o->initial_turning_time_s = o->time_to_check_yaw_s = NAN;
	o->distance_to_execute_m = NAN;
	if (t->n_execute < 2)
		return -1;
	double t1 = t->execute_s[1];
	o->initial_turning_time_s = t1 - t0;
	o->distance_to_execute_m = meas_path_length(t, t0, t1);
	double tp;
	double p1 = next_peak(t, t1, e.psi_rad, &tp);
	/* a counter-rudder that never checks the yaw: the overshoot is
	 * unbounded (INFINITY), which fails any limit; unknown stays NAN */
	o->first_overshoot_rad = isnan(p1) ? INFINITY : o->side * p1 - sw;
	o->time_to_check_yaw_s = tp - t1;
	if (t->n_execute < 3)
		return isnan(p1) ? 0 : -1;
	double p2 = next_peak(t, t->execute_s[2], e.psi_rad, &tp);
	o->second_overshoot_rad = isnan(p2) ? INFINITY : -o->side * p2 - sw;
	return 0;
}

double meas_residual_yaw_rate(const meas_traj *t)
{
	return meas_final_yaw_rate(t, MEAS_RESIDUAL_WINDOW_S);
}

double meas_final_yaw_rate(const meas_traj *t, double window)
{
	assert( meas_traj_ok(t) );
	double te = t->s[t->n - 1].t_s, sum = 0, w = 0;
	for (int i = t->n - 1; i > 0 && t->s[i].t_s > te - window; i--) {
		double dt = t->s[i].t_s - t->s[i - 1].t_s;
		sum += 0.5 * (t->s[i].r_rad_s + t->s[i - 1].r_rad_s) * dt;
		w += dt;
	}
	return w > 0 ? sum / w : t->s[t->n - 1].r_rad_s;
}

int meas_spiral_points(const meas_traj *t, meas_spiral_point *pts, int max)
{
	assert( meas_traj_ok(t) );
	int n = 0;
	for (int k = 0; k < t->n_execute && n < max; k++) {
		double ta = t->execute_s[k];
		double tb = k + 1 < t->n_execute ? t->execute_s[k + 1]
						  : t->s[t->n - 1].t_s;
		if (tb <= ta)
			continue;
		double hold = tb - ta;
		/* steady yaw rate: the mean over the last tenth of the hold,
		 * steady when the first and second halves of it agree */
		double w = fmax(0.1 * hold, 1.0);
		meas_sample end = meas_at(t, tb);
		double r_a = meas_at(t, tb - w).r_rad_s, r_m = meas_at(t, tb - w / 2).r_rad_s;
		pts[n].helm_rad = end.helm_rad;
		pts[n].r_rad_s = (r_a + 2 * r_m + end.r_rad_s) / 4;
		pts[n].steady = fabs(end.r_rad_s - r_a) <
				0.02 * fabs(pts[n].r_rad_s) + 2e-6;
		n++;
	}
	return n;
}

/* The steady yaw rate of branch `sign` (+1 the starboard turn) at helm h,
 * interpolated between the holds of that branch that bracket h. */
static double branch_at(const meas_spiral_point *p, int n, double sign,
			double h)
{
	double best = NAN, gap = INFINITY;
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++) {
			if (p[i].r_rad_s * sign <= 0 || p[j].r_rad_s * sign <= 0 ||
			    !(p[i].helm_rad <= h && h <= p[j].helm_rad))
				continue;
			double w = p[j].helm_rad - p[i].helm_rad;
			if (w >= gap)
				continue;
			gap = w;
			best = w > 0 ? p[i].r_rad_s + (p[j].r_rad_s - p[i].r_rad_s) *
							  (h - p[i].helm_rad) / w
				     : p[i].r_rad_s;
		}
	return best;
}

void meas_spiral_loop(const meas_spiral_point *p, int n, meas_loop *o)
{
	/* On each branch, the reversal lies between the last hold that kept
	 * the branch's sign of turn and the first that lost it.  There is a
	 * loop when the starboard branch kept turning to starboard at a
	 * rudder angle below one at which the port branch still turned to
	 * port: then both turns were steady at the same rudder angle (r is
	 * monotonic in the rudder angle on each branch).  A loop narrower than
	 * the rudder steps cannot be seen and reads as stable.  The height is
	 * between the branches at the loop centre, as for the steady-turn
	 * curve. */
	memset(o, 0, sizeof *o);
	o->stable = 1;
	double keep[2] = {NAN, NAN}, lose[2] = {NAN, NAN};
	for (int i = 0; i + 1 < n; i++) {
		double s = wh_sign(p[i].r_rad_s);
		if (s == 0 || wh_sign(p[i + 1].r_rad_s) == s)
			continue;
		/* the rudder must have moved against the turn to reverse it */
		if ((p[i + 1].helm_rad - p[i].helm_rad) * s >= 0)
			continue;
		int b = s > 0 ? 0 : 1;
		keep[b] = p[i].helm_rad;
		lose[b] = p[i + 1].helm_rad;
	}
	if (isfinite(keep[0]) && isfinite(keep[1]) && keep[0] < keep[1]) {
		o->stable = 0;
		double a = 0.5 * (keep[0] + lose[0]), b = 0.5 * (keep[1] + lose[1]);
		o->width_rad = b - a;
		double c = 0.5 * (a + b);
		o->height_rad_s = branch_at(p, n, 1, c) - branch_at(p, n, -1, c);
	}
}

int meas_stop(const meas_traj *t, meas_stop_fig *o)
{
	assert( meas_traj_ok(t) );
	memset(o, 0, sizeof *o);
	double t0 = execute_time(t);
	meas_sample e = meas_at(t, t0);
	int i = seg(t, t0) + 1;
	for (; i < t->n; i++)
		if (t->s[i].u_mps <= 0)
			break;
	if (i >= t->n)
		return -1;
	const meas_sample *a = &t->s[i - 1], *b = &t->s[i];
	double f = a->u_mps / (a->u_mps - b->u_mps);
	double ts = a->t_s + f * (b->t_s - a->t_s);
	meas_sample s = meas_at(t, ts);
	o->time_to_stop_s = ts - t0;
	rel(&e, &s, &o->head_reach_m, &o->lateral_deviation_m);
	o->track_reach_m = meas_path_length(t, t0, ts);
	o->x_m = o->head_reach_m;
	o->y_m = o->lateral_deviation_m;
	return 0;
}

int meas_williamson(const meas_traj *t, meas_williamson_fig *o)
{
	assert( meas_traj_ok(t) );
	memset(o, 0, sizeof *o);
	o->time_to_reciprocal_s = o->lateral_offset_m = NAN;
	o->max_excursion_m = o->return_distance_m = NAN;
	double t0 = execute_time(t);
	meas_sample e = meas_at(t, t0);
	/* the first time the heading is within 1 deg of the reciprocal */
	int k = -1;
	for (int i = seg(t, t0) + 1; i < t->n && k < 0; i++)
		if (fabs(fabs(t->s[i].psi_rad - e.psi_rad) - WH_PI) <= WH_DEG_RAD)
			k = i;
	if (k < 0)
		return -1;
	o->time_to_reciprocal_s = t->s[k].t_s - t0;
	double along, across;
	o->max_excursion_m = 0;
	for (int i = seg(t, t0); i <= k; i++) {
		rel(&e, &t->s[i], &along, &across);
		if (fabs(across) > fabs(o->max_excursion_m))
			o->max_excursion_m = across;
	}
	rel(&e, &t->s[k], &along, &across);
	o->lateral_offset_m = across;
	o->return_distance_m = along;
	return 0;
}
