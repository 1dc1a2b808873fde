/*
 * measure.h - the Trajectory, and the figures measured from it.
 *
 * A Trajectory is a time series of one manoeuvre, simulated or recorded:
 * the same kind of thing whatever its source (DESIGN.md "One flow, two
 * sources").  Nothing here asks where it came from.
 *
 * Frame: x north, y east (earth-fixed, metres), psi heading clockwise from
 * north (radians, continuous: not wrapped), u forward, v to starboard,
 * r clockwise.  helm_rad is the rudder angle as helm: + = starboard.
 *
 * Invariants of a Trajectory (meas_traj_ok checks them, and every
 * function here that reads one asserts them at its entry):
 *   T1. n >= 2 and samples are in strictly increasing time.
 *   T2. psi_rad is continuous (unwrapped): consecutive samples differ by
 *       less than pi.
 *   T3. execute_s[0] is the first command of the manoeuvre ("execute"),
 *       execute times are non-decreasing and within the samples' span; a
 *       trajectory with no execute at all is measured from its first
 *       sample.
 * A trajectory being built falls short of T1; meas_traj_push asserts T1's
 * order and T2 against the sample before, meas_traj_add_execute T3's
 * order against the execute before.  A zig-zag that was not run has an
 * empty trajectory (no samples, no executes): it is copied
 * (meas_traj_at_point) and written (meas_point_track), never measured.
 * A reader of recorded data checks these before it pushes: they are
 * asserted, not reported.
 */
#ifndef MEAS_MEASURE_H
#define MEAS_MEASURE_H

#include <stddef.h>

typedef struct meas_sample {
	double t_s;
	double x_m, y_m, psi_rad;
	double u_mps, v_mps, r_rad_s;
	double helm_rad;
	double rpm;
} meas_sample;

#define MEAS_MAX_EXECUTES 256

typedef struct meas_traj {
	char name[48];
	meas_sample *s;
	int n, cap;
	double execute_s[MEAS_MAX_EXECUTES];
	int n_execute;
} meas_traj;

void meas_traj_init(meas_traj *t, const char *name);
void meas_traj_free(meas_traj *t);
/* Append a sample.  One not after the last sample is dropped (T1): a time
 * history read back from its CSV, times rounded to 1 ms, may repeat one. */
void meas_traj_push(meas_traj *t, const meas_sample *s);
void meas_traj_add_execute(meas_traj *t, double t_s);
/* 1 when t holds T1-T3, else 0.  O(n): a predicate for assert only. */
int meas_traj_ok(const meas_traj *t);
/* Linear interpolation of every field at time t_s (clamped to the span). */
meas_sample meas_at(const meas_traj *t, double t_s);
/* Path length from t0 to t1 by (A1.14), ends interpolated. */
double meas_path_length(const meas_traj *t, double t0_s, double t1_s);
/* First time after t_from_s at which (psi - psi(t_from)) * sign reaches
 * dpsi_rad (> 0), interpolated; NAN if never. */
double meas_time_heading_change(const meas_traj *t, double t_from_s,
				double sign, double dpsi_rad);

/* The track of the point x_body_m forward of the centre of gravity in the
 * execute frame: along the approach heading from the execute point
 * (+ ahead) and across it (+ starboard); NULL arrays are skipped. */
void meas_execute_frame(const meas_traj *t, double x_body_m, double *along_m,
			double *across_m);
/* The trajectory of the body point x_body_m forward of the centre of
 * gravity (position, and v + x r for its sway): IMO measures advance,
 * transfer, tactical diameter and the reaches at the midship point.
 * `out` is initialised here; free it with meas_traj_free. */
void meas_traj_at_point(const meas_traj *t, double x_body_m, meas_traj *out);

/* Heading at sample i relative to the approach heading (+ starboard). */
double meas_heading_rel(const meas_traj *t, int i);

/* Track of a point at x_body_m forward of the centre of gravity. */
void meas_point_track(const meas_traj *t, double x_body_m, double *x_m,
		      double *y_m);

/* ---- turning circle --------------------------------------------------- */
typedef struct meas_turning {
	double side;                 /* +1 turned to starboard, -1 to port */
	double advance_m, transfer_m, tactical_diameter_m;
	double steady_diameter_m, steady_speed_mps;
	double time_to_heading_s[4]; /* 90, 180, 270, 360 deg, from execute */
	double speed_at_heading_mps[4];
	double final_yaw_rate_rad_s, peak_yaw_rate_rad_s;
} meas_turning;
/* Needs >= 360 deg of turn after the execute (720 for the steady figures,
 * else they are NAN).  Returns 0, -1 if the turn never reached 180 deg. */
int meas_turning_circle(const meas_traj *t, meas_turning *out);

/* ---- zig-zag ---------------------------------------------------------- */
typedef struct meas_zigzag_fig {
	double switch_rad;
	double side;                  /* +1 first rudder to starboard */
	double execute_s[MEAS_MAX_EXECUTES]; /* from the first execute */
	int n_execute;
	double initial_turning_time_s; /* execute to heading change = switch */
	double first_overshoot_rad, second_overshoot_rad;
	double time_to_check_yaw_s;    /* 2nd execute to first heading peak */
	double distance_to_execute_m;  /* path to heading change = switch */
} meas_zigzag_fig;
/* The trajectory's executes are the rudder reversals.  An overshoot whose
 * counter-rudder never checked the yaw is INFINITY.  0 ok, -1 if the
 * zig-zag has no second reversal to measure. */
int meas_zigzag(const meas_traj *t, double switch_rad, meas_zigzag_fig *out);

/* ---- pull-out, spiral ------------------------------------------------- */
/* Yaw rate averaged over the last `window_s` seconds. */
double meas_final_yaw_rate(const meas_traj *t, double window_s);
/* The residual yaw rate of a pull-out: the final yaw rate over the last
 * MEAS_RESIDUAL_WINDOW_S (the run ends once it is steady). */
#define MEAS_RESIDUAL_WINDOW_S 300.0
double meas_residual_yaw_rate(const meas_traj *t);

typedef struct meas_spiral_point {
	double helm_rad;
	double r_rad_s;   /* steady yaw rate at the end of the hold */
	int steady;       /* 1 when r had settled */
} meas_spiral_point;
/* One point per rudder hold (between executes).  Returns the count. */
int meas_spiral_points(const meas_traj *t, meas_spiral_point *pts, int max);

typedef struct meas_loop {
	int stable;
	double width_rad;     /* fold to fold */
	double height_rad_s;  /* between branches at the loop centre */
} meas_loop;
/* Loop from direct-spiral points (descending then ascending rudder, or
 * one side only): the rudder range where the sign of the steady yaw rate
 * was opposite to what the rudder alone asks for on one branch. */
void meas_spiral_loop(const meas_spiral_point *pts, int n, meas_loop *out);

/* ---- stopping --------------------------------------------------------- */
typedef struct meas_stop_fig {
	double head_reach_m;      /* along the initial heading */
	double lateral_deviation_m; /* across it (signed, + starboard) */
	double track_reach_m;     /* path length (A1.14) */
	double time_to_stop_s;    /* execute to u = 0 */
	double x_m, y_m;          /* dead in water in the execute frame: the
				     head reach and lateral deviation again */
} meas_stop_fig;
/* Dead in water = first sign change of u after the execute. 0, or -1 if
 * the ship never stopped. */
int meas_stop(const meas_traj *t, meas_stop_fig *out);

/* ---- man overboard ---------------------------------------------------- */
typedef struct meas_williamson_fig {
	double time_to_reciprocal_s; /* execute to heading first within 1 deg
					of the reciprocal */
	double lateral_offset_m;     /* from the original track, then */
	double max_excursion_m;      /* largest distance from the original
					track until then */
	double return_distance_m;    /* along-track position then, from the
					execute point (+ ahead) */
} meas_williamson_fig;
int meas_williamson(const meas_traj *t, meas_williamson_fig *out);

#endif
