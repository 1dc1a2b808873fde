/*
 * form_figures.c - an Appendix 5 form as Figures: what the surveyor or the
 * shipyard reported, as the runs a trial would have measured, so a form
 * is assessed exactly as a simulation is.  The values are taken as
 * written (exact), lengths from ship lengths by the form's Lpp.
 */
#include "trials/trials.h"

#include <math.h>

void trl_form_figures(const trl_form *f, meas_figures *out)
{
	double L = f->lpp_m;
	meas_figures_init(out, 0, "midships", L);
	out->exact = 1;
	char name[64];
	for (int i = 0; i < meas_n_manoeuvres; i++) {
		const meas_manoeuvre *m = &meas_manoeuvres[i];
		if (m->over != MEAS_EACH_SIDE && m->kind != MEAS_CRASH_STOP)
			continue;
		for (int k = 0; k < 2; k++) {
			double side = k == TRL_STBD ? 1 : -1;
			if (m->over != MEAS_EACH_SIDE)
				side = 0;
			meas_run_name(m, side, 0, NULL, name, sizeof name);
			meas_run_fig *r = NULL;
			switch (m->kind) {
			case MEAS_TURNING:
				r = meas_figures_add(out, m, name, side, 0);
				r->turn.tactical_diameter_m = f->td_L[k] * L;
				r->turn.advance_m = f->ad_L[k] * L;
				break;
			case MEAS_ZIGZAG:
				r = meas_figures_add(out, m, name, side,
						     wh_deg2rad(m->param_deg));
				r->yaw_checked = 1;
				if (m->param_deg == 10) {
					r->zigzag.first_overshoot_rad = wh_deg2rad(f->os10_1_deg[k]);
					r->zigzag.second_overshoot_rad = wh_deg2rad(f->os10_2_deg[k]);
					r->zigzag.distance_to_execute_m = f->l10_L[k] * L;
				} else {
					r->zigzag.first_overshoot_rad = wh_deg2rad(f->os20_1_deg[k]);
				}
				break;
			case MEAS_PULLOUT:
				r = meas_figures_add(out, m, name, side, 0);
				r->residual_yaw_rate_rad_s = f->residual_rad_s[k];
				break;
			case MEAS_CRASH_STOP:
				if (k == 0) {
					r = meas_figures_add(out, m, name, 0, 0);
					r->stop.head_reach_m = f->hr_L * L;
					r->stop.track_reach_m = f->tr_L * L;
				}
				break;
			default:
				break;
			}
			if (r)
				r->measured = 1;
		}
	}
	out->curve_given = 1;
	out->stable = f->pullout_stable;
	out->loop_width_rad = wh_deg2rad(f->loop_width_deg);
}
