/*
 * build.c - a segment of a located log as a Trajectory, corrected for the
 * current, and its approach checked.
 *
 * Positions are those of the centre of gravity, corrected by (A6.6):
 * Q1(t) = Q(t) - Vc (t - t0), t0 the segment's first epoch, so that
 * Q1 = Q there; then taken from Q(t0), so that a trajectory starts at the
 * origin as a simulated one does (the CSV's frame).  Velocities are through the water: u and v from the log's
 * STW (VBW's two components, or VHW's along the heading) where recorded,
 * otherwise from the velocity over ground (SOG and COG, or the positions'
 * central differences) less the current, turned into the ship's axes.
 * The yaw rate is ROT's where recorded, otherwise the heading's central
 * difference.  The reader checks T1 and T2 of measure.h before it pushes.
 */
#include "trials/trials.h"

#include <math.h>
#include <string.h>

int trl_beaufort(double v)
{
	/* upper limits of each force in m/s (WMO code table 1100) */
	static const double lim[] = {0.2, 1.5, 3.3, 5.4, 7.9, 10.7, 13.8,
				     17.1, 20.7, 24.4, 28.4, 32.6};
	int b = 0;
	while (b < 12 && v > lim[b] + 0.05)
		b++;
	return b;
}

/* The rudder's reversals about its approach angle after the execute: the
 * zig-zag's later executes, timed where the rudder began to move. */
static void reversals(const trl_log *l, int ex, int hi, double h0, double thr,
		      meas_traj *t, double t0)
{
	double side = 0;
	for (int k = ex; k <= hi; k++) {
		double dh = l->e[k].helm_rad - h0;
		if (fabs(dh) <= thr)
			continue;
		if (side == 0) {
			side = wh_sign(dh);
			continue;
		}
		if (wh_sign(dh) == side)
			continue;
		side = wh_sign(dh);
		int m = k;
		while (m > ex && (l->e[m].helm_rad - l->e[m - 1].helm_rad) * side > 1e-4)
			m--;
		double te = l->e[m].t_s - t0;
		if (t->n_execute < MEAS_MAX_EXECUTES &&
		    te > t->execute_s[t->n_execute - 1])
			meas_traj_add_execute(t, te);
	}
}

int trl_trajectory(const trl_log *l, const trl_segment *s,
		   const trl_current *c, meas_traj *t, wh_diag *d)
{
	meas_traj_init(t, s->name);
	int lo = trl_log_index(l, s->start_s), hi = trl_log_index(l, s->end_s);
	if (hi >= l->n)
		hi = l->n - 1;
	double t0 = l->e[lo].t_s;
	double turns = 2 * WH_PI * floor(l->e[lo].psi_rad / (2 * WH_PI));
	double cx = c && c->found ? c->vx_mps : 0, cy = c && c->found ? c->vy_mps : 0;
	for (int i = lo; i <= hi; i++) {
		const trl_epoch *e = &l->e[i];
		double wx = e->gx_mps - cx, wy = e->gy_mps - cy; /* through the water */
		double cp = cos(e->psi_rad), sp = sin(e->psi_rad);
		meas_sample m = {0};
		m.t_s = e->t_s - t0;
		/* (A6.6), from the start of the approach as a simulation is */
		m.x_m = e->x_m - l->e[lo].x_m - cx * m.t_s;
		m.y_m = e->y_m - l->e[lo].y_m - cy * m.t_s;
		m.psi_rad = e->psi_rad - turns; /* starting within 0 to 360 deg */
		double along = wx * cp + wy * sp;
		/* VHW's magnitude takes its sign from the track through the
		 * water (moving astern after a crash stop) */
		m.u_mps = !isfinite(e->stw_mps) ? along
			  : e->stw_unsigned && along < 0 ? -e->stw_mps
							 : e->stw_mps;
		m.v_mps = isfinite(e->stw_trans_mps) ? e->stw_trans_mps : -wx * sp + wy * cp;
		if (isfinite(e->r_rad_s)) {
			m.r_rad_s = e->r_rad_s;
		} else {
			int a = i > lo ? i - 1 : i, b = i < hi ? i + 1 : i;
			double dt = l->e[b].t_s - l->e[a].t_s;
			m.r_rad_s = dt > 0 ? (l->e[b].psi_rad - l->e[a].psi_rad) / dt : 0;
		}
		m.helm_rad = isfinite(e->helm_rad) ? e->helm_rad : 0;
		m.rpm = isfinite(e->rpm) ? e->rpm : 0;
		meas_traj_push(t, &m); /* T1, T2: L1, L2 of the log */
	}
	int ex = trl_log_index(l, s->execute_s);
	if (t->n < 2 || ex >= hi) {
		wh_diag_error(d, l->path, l->e[ex < l->n ? ex : l->n - 1].line, 1,
			      "%s: the recording ends at its execute", s->name);
		return -1;
	}
	meas_traj_add_execute(t, s->execute_s - t0);
	if (s->m->kind == MEAS_ZIGZAG) {
		double h0 = meas_at(t, fmax(0, s->execute_s - t0 - 1)).helm_rad;
		reversals(l, ex, hi, h0, wh_deg2rad(TRL_HELM_THRESHOLD_DEG), t, t0);
	}
	/* cut short: what the figures of its kind need */
	const trl_epoch *last = &l->e[hi];
	double turned = fabs(last->psi_rad - l->e[ex].psi_rad);
	const char *need = NULL;
	char why[160] = "";
	switch (s->m->kind) {
	case MEAS_TURNING:
		if (turned < 2 * WH_PI) {
			need = "a turn of 360 deg";
			snprintf(why, sizeof why, "it turned %.0f deg", wh_rad2deg(turned));
		}
		break;
	case MEAS_ZIGZAG:
		if (t->n_execute < 3) {
			need = "the second counter-rudder";
			snprintf(why, sizeof why, "it has %d execute%s", t->n_execute,
				 t->n_execute == 1 ? "" : "s");
		}
		break;
	case MEAS_CRASH_STOP:
		{
			double least = INFINITY;
			for (int i = 0; i < t->n; i++)
				least = fmin(least, t->s[i].u_mps);
			if (least > 0) {
				need = "the ship dead in the water";
				snprintf(why, sizeof why, "its speed through the water fell "
					 "to %.2f kn only", wh_mps2kn(least));
			}
		}
		break;
	case MEAS_PULLOUT:
		if (t->s[t->n - 1].t_s - t->execute_s[0] < MEAS_RESIDUAL_WINDOW_S + 60) {
			need = "the steady rate of turn after the rudder is centred";
			snprintf(why, sizeof why, "it lasts %.0f s",
				 t->s[t->n - 1].t_s - t->execute_s[0]);
		}
		break;
	default:
		break;
	}
	if (need) {
		wh_diag_error(d, l->path, last->line, 1, "%s is cut short here "
			      "(executed at line %d): its figures need %s, %s",
			      s->name, l->e[ex].line, need, why);
		return -1;
	}
	return 0;
}

void trl_check_approach(const trl_log *l, const trl_plan *p,
			const trl_segment *s, const meas_traj *t,
			double test_speed_mps, double *speed_mps, double *rpm,
			double *helm_rad, wh_diag *d)
{
	double te = t->execute_s[0], ta = te - p->approach_s;
	double hmin = INFINITY, hmax = -INFINITY, vmin = INFINITY, vmax = -INFINITY;
	double sv = 0, sr = 0, sh = 0;
	int n = 0;
	for (int i = 0; i < t->n && t->s[i].t_s <= te; i++) {
		const meas_sample *m = &t->s[i];
		if (m->t_s < ta)
			continue;
		double v = hypot(m->u_mps, m->v_mps);
		hmin = fmin(hmin, m->psi_rad);
		hmax = fmax(hmax, m->psi_rad);
		vmin = fmin(vmin, v);
		vmax = fmax(vmax, v);
		sv += v;
		sr += m->rpm;
		sh += m->helm_rad;
		n++;
	}
	int line = l->e[trl_log_index(l, s->execute_s)].line;
	const char *file = l->path;
	if (n < 2) {
		*speed_mps = hypot(t->s[0].u_mps, t->s[0].v_mps);
		*rpm = t->s[0].rpm;
		*helm_rad = t->s[0].helm_rad;
		wh_diag_warn(d, file, line, 1, "%s: no approach recorded before its "
			     "execute", s->name);
		return;
	}
	*speed_mps = sv / n;
	*rpm = sr / n;
	*helm_rad = sh / n;
	double span = t->s[0].t_s > ta ? te - t->s[0].t_s : p->approach_s;
	double step = t->n > 1 ? t->s[1].t_s - t->s[0].t_s : 0;
	if (span < p->approach_s - fmax(1, 2 * step)) /* a fix or two lost */
		wh_diag_warn(d, file, line, 1, "%s: the approach recorded is %.0f s, "
			     "not the %.0f s of steady running asked for", s->name, span,
			     p->approach_s);
	if (s->m->kind == MEAS_PULLOUT)
		return; /* it follows a turn: no straight approach */
	if (wh_rad2deg(hmax - hmin) > 2)
		wh_diag_warn(d, file, line, 1, "%s: the heading was not steady in the "
			     "approach (it varied %.1f deg in %.0f s; at most 2 deg)",
			     s->name, wh_rad2deg(hmax - hmin), p->approach_s);
	if (wh_mps2kn(vmax - vmin) > 0.5)
		wh_diag_warn(d, file, line, 1, "%s: the speed was not steady in the "
			     "approach (it varied %.2f kn; at most 0.5 kn)", s->name,
			     wh_mps2kn(vmax - vmin));
	double f = *speed_mps / test_speed_mps;
	if (f < 0.9 || f > 1.0 + 0.005)
		wh_diag_warn(d, file, line, 1, "%s: the approach speed %.2f kn is %.0f %% "
			     "of the test speed %.2f kn (Section 4/2: 90 to 100 %%)",
			     s->name, wh_mps2kn(*speed_mps), 100 * f,
			     wh_mps2kn(test_speed_mps));
}
