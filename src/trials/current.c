/*
 * current.c - the Guide's Appendix 6: the current from a turning circle.
 *
 * After the first 180 deg of a turn of at least 720 deg, each recorded
 * position Q(t1i) is paired with the position Q(t2i) at which the heading
 * has turned 360 deg further (interpolated): over one full turn the ship's
 * own motion returns it to the same place, so what is left is drift,
 *     Vi = (Q(t2i) - Q(t1i)) / (t2i - t1i)                     (A6.1)
 *     Vc = (1/n) sum Vi                                         (A6.2)
 *     |Vc|                                                      (A6.4)
 *     Vc(RMS) = [(1/n) sum |Vi - Vc|^2]^(1/2)                   (A6.5)
 * (A6.3) is (A6.2) for a constant interval; pairs here are one per sample,
 * each with its own interval, so (A6.2) is used as it stands.  The pairs of
 * every turn of 720 deg or more are pooled.  Each trajectory is then
 * corrected by (A6.6) in build.c.
 */
#include "trials/trials.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

int trl_current_add(trl_current *c, const meas_traj *t, double *sx,
		    double *sy, const double *vc, double *sd2, char *why, size_t n)
{
	double t0 = t->n_execute ? t->execute_s[0] : t->s[0].t_s;
	meas_sample e = meas_at(t, t0);
	/* the side and the heading turned, from the execute */
	double side = 0, turned = 0;
	for (int i = 0; i < t->n; i++)
		if (t->s[i].t_s >= t0 && fabs(t->s[i].psi_rad - e.psi_rad) > turned) {
			turned = fabs(t->s[i].psi_rad - e.psi_rad);
			side = wh_sign(t->s[i].psi_rad - e.psi_rad);
		}
	/* 720 deg, with a rounding's margin: a turn of exactly 720 deg
	 * holds pairs from 180 to 360 deg */
	if (turned < 4 * WH_PI - 1e-9) {
		snprintf(why, n, "%s turned %.1f deg: the current needs a turning "
			 "circle of at least 720 deg (Appendix 6)", t->name,
			 wh_rad2deg(turned));
		return -1;
	}
	double t180 = meas_time_heading_change(t, t0, side, WH_PI);
	int k = 0;
	for (int i = 0; i < t->n; i++) {
		const meas_sample *a = &t->s[i];
		if (a->t_s < t180)
			continue;
		double t2 = meas_time_heading_change(t, a->t_s, side, 2 * WH_PI);
		if (!isfinite(t2))
			break;
		meas_sample b = meas_at(t, t2);
		double vx = (b.x_m - a->x_m) / (t2 - a->t_s); /* (A6.1) */
		double vy = (b.y_m - a->y_m) / (t2 - a->t_s);
		if (vc) { /* (A6.5), as written: the second pass */
			*sd2 += (vx - vc[0]) * (vx - vc[0]) + (vy - vc[1]) * (vy - vc[1]);
		} else {
			*sx += vx;
			*sy += vy;
		}
		k++;
	}
	if (!k) {
		snprintf(why, n, "%s: no pair of positions 360 deg apart after the "
			 "first 180 deg", t->name);
		return -1;
	}
	if (vc)
		return 0;
	c->n += k;
	size_t len = strlen(c->from);
	snprintf(c->from + len, sizeof c->from - len, "%s%s", len ? ", " : "", t->name);
	return 0;
}

int trl_current_of(const meas_traj *const *t, int n, trl_current *c,
		   char *why, size_t why_n)
{
	memset(c, 0, sizeof *c);
	double sx = 0, sy = 0, sd2 = 0;
	int ok = 0;
	why[0] = 0;
	for (int i = 0; i < n; i++) {
		char w[200];
		if (trl_current_add(c, t[i], &sx, &sy, NULL, NULL, w, sizeof w) == 0)
			ok++;
		else if (!why[0])
			snprintf(why, why_n, "%s", w);
	}
	if (!ok)
		return -1;
	c->found = 1;
	c->vx_mps = sx / c->n; /* (A6.2) */
	c->vy_mps = sy / c->n;
	c->speed_mps = hypot(c->vx_mps, c->vy_mps); /* (A6.4) */
	c->dir_rad = atan2(c->vy_mps, c->vx_mps);
	if (c->dir_rad < 0)
		c->dir_rad += 2 * WH_PI;
	/* (A6.5): [(1/n) sum |Vi - Vc|^2]^(1/2), a second pass over the same
	 * pairs (the turns that gave none fail again, and are skipped) */
	double vc[2] = {c->vx_mps, c->vy_mps};
	for (int i = 0; i < n; i++) {
		char w[200];
		(void)trl_current_add(c, t[i], NULL, NULL, vc, &sd2, w, sizeof w);
	}
	c->rms_mps = sqrt(sd2 / c->n);
	return 0;
}
