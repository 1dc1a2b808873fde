/*
 * figures.c - the criteria's view of a condition's Figures: which run
 * gives which figure of Section 2, both sides, at the precision printed.
 */
#include "assess/assess.h"

#include <math.h>

/* x at the printed precision when the figures were measured. */
static double as_printed(const meas_figures *f, double x, int decimals)
{
	return f->exact ? x : meas_printed(x, decimals);
}

/* An overshoot of run r in degrees (NAN without one, INFINITY unbounded:
 * the Figures say so, measured or read back). */
static double overshoot_deg(const meas_figures *f, const meas_run_fig *r,
			    double os_rad)
{
	return r ? as_printed(f, wh_rad2deg(os_rad), MEAS_DEC_DEG) : NAN;
}

void crit_figures_of(const meas_figures *f, int sides, crit_figures *g)
{
	for (int s = 0; s < 2; s++) {
		double side = s == CRIT_STBD ? 1 : -1;
		const meas_run_fig *po = meas_figures_side(f, MEAS_PULLOUT, side, 0);
		g->residual_rad_s[s] =
			po ? as_printed(f, po->residual_yaw_rate_rad_s, MEAS_DEC_RATE) : NAN;
		g->td_m[s] = g->ad_m[s] = g->os10_1_deg[s] = NAN;
		g->os10_2_deg[s] = g->l10_m[s] = g->os20_1_deg[s] = NAN;
		if (!(sides & (1 << s))) /* that side left out */
			continue;
		const meas_run_fig *t = meas_figures_side(f, MEAS_TURNING, side, 0);
		if (t) {
			g->td_m[s] = as_printed(f, t->turn.tactical_diameter_m, MEAS_DEC_M);
			g->ad_m[s] = as_printed(f, t->turn.advance_m, MEAS_DEC_M);
		}
		const meas_run_fig *z10 =
			meas_figures_side(f, MEAS_ZIGZAG, side, wh_deg2rad(10));
		if (z10) {
			g->os10_1_deg[s] = overshoot_deg(f, z10, z10->zigzag.first_overshoot_rad);
			g->os10_2_deg[s] = overshoot_deg(f, z10, z10->zigzag.second_overshoot_rad);
			g->l10_m[s] = as_printed(f, z10->zigzag.distance_to_execute_m, MEAS_DEC_M);
		}
		const meas_run_fig *z20 =
			meas_figures_side(f, MEAS_ZIGZAG, side, wh_deg2rad(20));
		if (z20)
			g->os20_1_deg[s] = overshoot_deg(f, z20, z20->zigzag.first_overshoot_rad);
	}
	const meas_run_fig *cs = meas_figures_nth(f, MEAS_CRASH_STOP, 0);
	g->hr_m = cs ? as_printed(f, cs->stop.head_reach_m, MEAS_DEC_M) : NAN;
	g->tr_m = cs ? as_printed(f, cs->stop.track_reach_m, MEAS_DEC_M) : NAN;
	g->stable = f->curve_given ? f->stable : -1;
	g->loop_width_deg = f->curve_given
				    ? as_printed(f, wh_rad2deg(f->loop_width_rad), MEAS_DEC_DEG)
				    : NAN;
}
