/*
 * results.c - results.json and the per-manoeuvre CSV time histories.
 *
 * results.json holds, per loading condition, the figures measure/ takes
 * from each simulated trajectory, under the names README.md documents.
 * Units are in the key names; angles in degrees (helm: + = starboard).
 * A figure that could not be measured is null, never NaN.  Numbers are
 * rounded to the precision a document can use, so the file is stable
 * across machines.
 */
#include "cli/cli.h"

#include <cjson/cJSON.h>
#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* A number rounded to `decimals`, or null when not finite (never NaN). */
static cJSON *arr_item(double x, int decimals)
{
	if (!isfinite(x))
		return cJSON_CreateNull();
	double k = pow(10, decimals);
	double v = round(x * k) / k;
	return cJSON_CreateNumber(v == 0 ? 0 : v);
}

void cli_json_num(cJSON *o, const char *key, double x, int decimals)
{
	cJSON_AddItemToObject(o, key, arr_item(x, decimals));
}

static const char *heading_keys[4] = {"90", "180", "270", "360"};

static cJSON *turning_json(const sim_run *run, double L)
{
	meas_turning f;
	cJSON *o = cJSON_CreateObject();
	if (meas_turning_circle(&run->traj, &f) < 0) {
		/* every key, null: a reader finds what is missing, not nothing */
		cJSON_AddStringToObject(o, "error", "the turn did not reach 180 deg");
		f.advance_m = f.transfer_m = f.tactical_diameter_m = NAN;
		f.steady_diameter_m = f.steady_speed_mps = NAN;
		f.final_yaw_rate_rad_s = f.peak_yaw_rate_rad_s = NAN;
		for (int k = 0; k < 4; k++)
			f.time_to_heading_s[k] = f.speed_at_heading_mps[k] = NAN;
	}
	cli_json_num(o, "advance_m", f.advance_m, 2);
	cli_json_num(o, "transfer_m", f.transfer_m, 2);
	cli_json_num(o, "tactical_diameter_m", f.tactical_diameter_m, 2);
	cli_json_num(o, "steady_diameter_m", f.steady_diameter_m, 2);
	cli_json_num(o, "steady_speed_kn", wh_mps2kn(f.steady_speed_mps), 3);
	cJSON *t = cJSON_AddObjectToObject(o, "time_to_heading_s");
	cJSON *s = cJSON_AddObjectToObject(o, "speed_at_heading_kn");
	for (int k = 0; k < 4; k++) {
		cli_json_num(t, heading_keys[k], f.time_to_heading_s[k], 2);
		cli_json_num(s, heading_keys[k], wh_mps2kn(f.speed_at_heading_mps[k]), 3);
	}
	cli_json_num(o, "final_yaw_rate_rad_s", f.final_yaw_rate_rad_s, 7);
	cli_json_num(o, "peak_yaw_rate_rad_s", f.peak_yaw_rate_rad_s, 7);
	cJSON *l = cJSON_AddObjectToObject(o, "in_ship_lengths");
	cli_json_num(l, "advance", f.advance_m / L, 3);
	cli_json_num(l, "transfer", f.transfer_m / L, 3);
	cli_json_num(l, "tactical_diameter", f.tactical_diameter_m / L, 3);
	cli_json_num(l, "steady_diameter", f.steady_diameter_m / L, 3);
	return o;
}

static void executes_json(cJSON *o, const meas_traj *t)
{
	if (t->n < 2)
		return;
	cJSON *a = cJSON_AddArrayToObject(o, "execute_times_s");
	double t0 = t->n_execute ? t->execute_s[0] : 0;
	for (int i = 0; i < t->n_execute; i++)
		cJSON_AddItemToArray(a, arr_item(t->execute_s[i] - t0, 2));
}

static cJSON *zigzag_json(const sim_run *run, double L)
{
	meas_zigzag_fig f;
	cJSON *o = cJSON_CreateObject();
	if (run->traj.n < 2) {
		cJSON_AddStringToObject(o, "error", "not run: the rudder cannot "
						    "reach the zig-zag angle");
		memset(&f, 0, sizeof f);
		f.first_overshoot_rad = f.second_overshoot_rad = NAN;
		f.distance_to_execute_m = f.initial_turning_time_s = NAN;
		f.time_to_check_yaw_s = NAN;
	} else {
		meas_zigzag(&run->traj, run->param_rad, &f);
		int checked = !isinf(f.first_overshoot_rad) &&
			      !isinf(f.second_overshoot_rad);
		cJSON_AddBoolToObject(o, "yaw_checked", checked);
		if (!checked)
			cJSON_AddStringToObject(o, "error",
						"a counter-rudder never checked the yaw: "
						"the overshoot is unbounded");
	}
	executes_json(o, &run->traj);
	cli_json_num(o, "first_overshoot_deg", wh_rad2deg(f.first_overshoot_rad), 3);
	cli_json_num(o, "second_overshoot_deg", wh_rad2deg(f.second_overshoot_rad), 3);
	cli_json_num(o, "distance_to_execute_m", f.distance_to_execute_m, 2);
	cli_json_num(o, "initial_turning_time_s", f.initial_turning_time_s, 2);
	cli_json_num(o, "time_to_check_yaw_s", f.time_to_check_yaw_s, 2);
	cJSON *l = cJSON_AddObjectToObject(o, "in_ship_lengths");
	cli_json_num(l, "distance_to_execute", f.distance_to_execute_m / L, 3);
	return o;
}

static cJSON *pullout_json(const sim_run *run)
{
	cJSON *o = cJSON_CreateObject();
	executes_json(o, &run->traj);
	cli_json_num(o, "residual_yaw_rate_rad_s", meas_residual_yaw_rate(&run->traj), 7);
	return o;
}

static cJSON *stop_json(const sim_run *run, double L)
{
	meas_stop_fig f;
	cJSON *o = cJSON_CreateObject();
	if (meas_stop(&run->traj, &f) < 0) {
		f.head_reach_m = f.track_reach_m = f.lateral_deviation_m = NAN;
		f.time_to_stop_s = NAN;
	}
	cli_json_num(o, "head_reach_m", f.head_reach_m, 2);
	cli_json_num(o, "track_reach_m", f.track_reach_m, 2);
	cli_json_num(o, "lateral_deviation_m", f.lateral_deviation_m, 2);
	cli_json_num(o, "time_to_stop_s", f.time_to_stop_s, 2);
	cli_json_num(o, "approach_speed_kn",
	    wh_mps2kn(hypot(run->traj.s[0].u_mps, run->traj.s[0].v_mps)), 3);
	cli_json_num(o, "approach_rpm", run->traj.s[0].rpm, 2);
	cJSON *l = cJSON_AddObjectToObject(o, "in_ship_lengths");
	cli_json_num(l, "head_reach", f.head_reach_m / L, 3);
	cli_json_num(l, "track_reach", f.track_reach_m / L, 3);
	cli_json_num(l, "lateral_deviation", f.lateral_deviation_m / L, 3);
	return o;
}

static cJSON *williamson_json(const sim_run *run)
{
	meas_williamson_fig f;
	cJSON *o = cJSON_CreateObject();
	if (meas_williamson(&run->traj, &f) < 0)
		cJSON_AddStringToObject(o, "error",
					"the ship did not settle on the reciprocal course");
	executes_json(o, &run->traj);
	cli_json_num(o, "time_to_reciprocal_s", f.time_to_reciprocal_s, 2);
	cli_json_num(o, "lateral_offset_m", f.lateral_offset_m, 2);
	cli_json_num(o, "max_excursion_m", f.max_excursion_m, 2);
	cli_json_num(o, "return_distance_m", f.return_distance_m, 2);
	return o;
}

static cJSON *spiral_points_json(const sim_run *run, meas_spiral_point *pts,
				 int *n)
{
	*n = meas_spiral_points(&run->traj, pts, MEAS_MAX_EXECUTES);
	cJSON *a = cJSON_CreateArray();
	for (int i = 0; i < *n; i++) {
		cJSON *p = cJSON_CreateObject();
		cli_json_num(p, "rudder_deg", wh_rad2deg(pts[i].helm_rad), 3);
		cli_json_num(p, "yaw_rate_rad_s", pts[i].r_rad_s, 7);
		cJSON_AddBoolToObject(p, "steady", pts[i].steady);
		cJSON_AddItemToArray(a, p);
	}
	return a;
}

static cJSON *spiral_json(const sim_result *r)
{
	const sim_curve *c = &r->curve;
	cJSON *o = cJSON_CreateObject();
	if (c->n) {
		cJSON_AddBoolToObject(o, "stable", c->stable);
		cli_json_num(o, "loop_width_deg", wh_rad2deg(c->loop_width_rad), 3);
		cli_json_num(o, "loop_height_rad_s", c->loop_height_rad_s, 7);
	} else { /* the curve did not converge (warned) */
		cJSON_AddNullToObject(o, "stable");
		cJSON_AddNullToObject(o, "loop_width_deg");
		cJSON_AddNullToObject(o, "loop_height_rad_s");
	}
	cJSON_AddStringToObject(o, "definition",
				"steady-turn curve by KINSOL: width between the "
				"folds of r(rudder); height between the stable "
				"branches at the rudder angle midway between them");
	cJSON *folds = cJSON_AddArrayToObject(o, "folds");
	for (int i = 0; i < c->n_folds; i++) {
		cJSON *f = cJSON_CreateObject();
		cli_json_num(f, "rudder_deg", wh_rad2deg(c->fold_helm_rad[i]), 3);
		cli_json_num(f, "yaw_rate_rad_s", c->fold_r_rad_s[i], 7);
		cJSON_AddItemToArray(folds, f);
	}
	cJSON *curve = cJSON_AddArrayToObject(o, "steady_curve");
	for (int i = 0; i < c->n; i++) {
		cJSON *p = cJSON_CreateObject();
		cli_json_num(p, "rudder_deg", wh_rad2deg(c->p[i].helm_rad), 4);
		cli_json_num(p, "yaw_rate_rad_s", c->p[i].r_rad_s, 7);
		cli_json_num(p, "speed_kn", wh_mps2kn(hypot(c->p[i].u_mps, c->p[i].v_mps)),
		    3);
		cJSON_AddBoolToObject(p, "stable", c->p[i].stable);
		cJSON_AddItemToArray(curve, p);
	}
	/* the direct spiral, simulated as a trial would run it */
	cJSON *direct = cJSON_AddObjectToObject(o, "direct");
	meas_spiral_point all[2 * MEAS_MAX_EXECUTES];
	int n_all = 0;
	for (int s = 0; s < 2; s++) {
		const sim_run *run = sim_find(r, s ? "spiral_port" : "spiral_starboard");
		if (!run)
			continue;
		int n;
		cJSON_AddItemToObject(direct, s ? "port" : "starboard",
				      spiral_points_json(run, all + n_all, &n));
		n_all += n;
	}
	meas_loop loop;
	meas_spiral_loop(all, n_all, &loop);
	cJSON_AddBoolToObject(direct, "stable", loop.stable);
	cli_json_num(direct, "loop_width_deg", wh_rad2deg(loop.width_rad), 3);
	cli_json_num(direct, "loop_height_rad_s", loop.height_rad_s, 7);
	return o;
}

static cJSON *condition_json(const cli_sim *s, int i)
{
	const sim_result *r = &s->results[i];
	const vsl_condition *c = r->cond;
	double L = s->v->lpp_m;
	cJSON *o = cJSON_CreateObject();
	cJSON_AddStringToObject(o, "name", c->name);
	cJSON_AddStringToObject(o, "data", c->trial ? "trial" : "estimated");
	cli_json_num(o, "test_speed_kn", wh_mps2kn(c->test_speed_mps), 3);
	cli_json_num(o, "test_rpm", r->test_rpm, 2);
	cli_json_num(o, "neutral_rudder_deg", wh_rad2deg(r->neutral_helm_rad), 3);
	cli_json_num(o, "approach_drift_deg",
	    wh_rad2deg(atan2(-r->approach.v_mps, r->approach.u_mps)), 4);
	cJSON *m = cJSON_AddObjectToObject(o, "manoeuvres");
	cJSON *stopping = NULL, *env = NULL;
	for (int k = 0; k < r->n_runs; k++) {
		/* figures of the midship point (IMO), not of the centre of
		 * gravity: they differ when x_cg is not 0 */
		sim_run mid = r->runs[k];
		meas_traj_at_point(&r->runs[k].traj, -c->x_cg_m, &mid.traj);
		const sim_run *run = &mid;
		switch (run->kind) {
		case SIM_TURNING:
			cJSON_AddItemToObject(m, run->name, turning_json(run, L));
			break;
		case SIM_ZIGZAG:
			cJSON_AddItemToObject(m, run->name, zigzag_json(run, L));
			break;
		case SIM_PULLOUT:
			cJSON_AddItemToObject(m, run->name, pullout_json(run));
			break;
		case SIM_SPIRAL:
			break; /* with the steady-turn curve below */
		case SIM_CRASH_STOP:
			cJSON_AddItemToObject(m, run->name, stop_json(run, L));
			break;
		case SIM_STOPPING:
			if (!stopping)
				stopping = cJSON_AddObjectToObject(m, "stopping");
			cJSON_AddItemToObject(stopping, strchr(run->name, '/') + 1,
					      stop_json(run, L));
			break;
		case SIM_ENVELOPE: {
			if (!env)
				env = cJSON_AddArrayToObject(
					cJSON_AddObjectToObject(m, "stopping_envelope"),
					"points");
			meas_stop_fig f;
			cJSON *p = cJSON_CreateObject();
			cli_json_num(p, "rudder_deg", wh_rad2deg(run->param_rad), 3);
			if (meas_stop(&run->traj, &f) < 0)
				f.x_m = f.y_m = f.time_to_stop_s = NAN;
			cli_json_num(p, "x_m", f.x_m, 2);
			cli_json_num(p, "y_m", f.y_m, 2);
			cli_json_num(p, "time_to_stop_s", f.time_to_stop_s, 2);
			cJSON_AddItemToArray(env, p);
			break;
		}
		case SIM_WILLIAMSON:
			cJSON_AddItemToObject(m, run->name, williamson_json(run));
			break;
		}
		meas_traj_free(&mid.traj);
	}
	cJSON_AddItemToObject(m, "spiral", spiral_json(r));
	crit_ship ship;
	crit_figures fig;
	crit_result res;
	cli_crit_ship(s->v, c, &ship);
	cli_figures_from_json(m, CLI_SIDES_BOTH, &fig);
	crit_evaluate(&ship, &fig, &res);
	cJSON_AddItemToObject(o, "assessment", cli_assessment_json(&res));
	return o;
}

cJSON *cli_results_tree(const cli_sim *s)
{
	cJSON *root = cJSON_CreateObject();
	cJSON_AddStringToObject(root, "generator", "wheelhouse " WH_VERSION);
	cJSON *v = cJSON_AddObjectToObject(root, "vessel");
	cJSON_AddStringToObject(v, "name", s->v->name);
	cJSON_AddStringToObject(v, "file", s->v->path);
	cli_json_num(v, "lpp_m", s->v->lpp_m, 3);
	cJSON *mo = cJSON_AddObjectToObject(root, "model");
	cJSON_AddStringToObject(mo, "equations",
				"ABS Guide (A1.1)-(A1.3), Cauchy form (A1.10)");
	cJSON_AddStringToObject(mo, "integrator",
				"SUNDIALS CVODE, Adams-Moulton, fixed-point "
				"iteration, rtol 1e-7, max step 0.25 L/U");
	cJSON_AddStringToObject(mo, "frame",
				"x north, y east, heading clockwise; x_m/y_m of "
				"stopping points: ahead / to starboard of the "
				"execute point");
	cJSON *conds = cJSON_AddArrayToObject(root, "conditions");
	for (int i = 0; i < s->n; i++)
		cJSON_AddItemToArray(conds, condition_json(s, i));
	return root;
}

char *cli_results_json(const cli_sim *s)
{
	cJSON *root = cli_results_tree(s);
	char *text = cJSON_Print(root);
	cJSON_Delete(root);
	size_t n = strlen(text);
	char *out = wh_xmalloc(n + 2);
	memcpy(out, text, n);
	out[n] = '\n';
	out[n + 1] = 0;
	cJSON_free(text);
	return out;
}

void cli_slug(const char *in, char *out, size_t n)
{
	size_t k = 0;
	for (; *in && k + 1 < n; in++) {
		unsigned char ch = (unsigned char)*in;
		if (isalnum(ch) || ch == '.' || ch == '_')
			out[k++] = (char)tolower(ch);
		else if (k && out[k - 1] != '-')
			out[k++] = '-';
	}
	while (k && out[k - 1] == '-')
		k--;
	out[k] = 0;
}

/* One number with `dec` decimals and its separator; "-0.000" is "0.000". */
static void csv_field(wh_buf *b, double x, int dec, char sep)
{
	char tmp[64];
	wh_fmt_fixed(tmp, sizeof tmp, x, dec); /* C locale, no "-0.000" */
	wh_buf_add(b, tmp, strlen(tmp));
	wh_buf_add(b, &sep, 1);
}

char *cli_run_csv(const vsl_vessel *v, const vsl_condition *c,
		  const sim_run *run)
{
	wh_buf b = {0};
	const meas_traj *t = &run->traj;
	wh_buf_printf(&b, "# wheelhouse %s time history\n", WH_VERSION);
	wh_buf_printf(&b, "# vessel: \"%s\"; condition: \"%s\"; manoeuvre: %s\n",
		      v->name, c->name, run->name);
	wh_buf_printf(&b, "# frame: x north, y east (m, origin at the start of "
			  "the approach); heading clockwise from north\n");
	wh_buf_printf(&b, "# columns: t_s time (s); x_m, y_m position of the "
			  "centre of gravity (m); heading_deg (deg, continuous); "
			  "u_mps surge, v_mps sway (+ starboard) (m/s); r_rad_s "
			  "yaw rate (+ starboard) (rad/s); rudder_deg helm angle "
			  "(deg, + starboard); rpm shaft speed (1/min); "
			  "speed_kn speed through the water (kn); x_bow_m, "
			  "y_bow_m, x_stern_m, y_stern_m the ends of the hull "
			  "(m)\n");
	wh_buf_printf(&b, "# execute times (s):");
	for (int i = 0; i < t->n_execute; i++)
		wh_buf_printf(&b, " %.3f", t->execute_s[i]);
	wh_buf_printf(&b, "\n");
	wh_buf_printf(&b, "t_s,x_m,y_m,heading_deg,u_mps,v_mps,r_rad_s,"
			  "rudder_deg,rpm,speed_kn,x_bow_m,y_bow_m,x_stern_m,"
			  "y_stern_m\n");
	double *xb = wh_xcalloc((size_t)t->n * 4, sizeof *xb);
	double *yb = xb + t->n, *xs = yb + t->n, *ys = xs + t->n;
	meas_point_track(t, vsl_end_from_cg_m(v, c, 1), xb, yb);
	meas_point_track(t, vsl_end_from_cg_m(v, c, -1), xs, ys);
	for (int i = 0; i < t->n; i++) {
		const meas_sample *s = &t->s[i];
		double row[14] = {s->t_s, s->x_m, s->y_m, wh_rad2deg(s->psi_rad),
				  s->u_mps, s->v_mps, s->r_rad_s,
				  wh_rad2deg(s->helm_rad), s->rpm,
				  wh_mps2kn(hypot(s->u_mps, s->v_mps)), xb[i], yb[i],
				  xs[i], ys[i]};
		static const int dec[14] = {3, 3, 3, 4, 5, 5, 7, 4, 3, 4, 3, 3, 3, 3};
		for (int k = 0; k < 14; k++)
			csv_field(&b, row[k], dec[k], k == 13 ? '\n' : ',');
	}
	free(xb);
	return b.data;
}

void cli_assess_result(const cli_sim *s, int i, crit_ship *ship,
		       crit_result *res)
{
	cJSON *o = condition_json(s, i);
	crit_figures fig;
	cli_crit_ship(s->v, s->results[i].cond, ship);
	cli_figures_from_json(cJSON_GetObjectItemCaseSensitive(o, "manoeuvres"),
			      CLI_SIDES_BOTH, &fig);
	crit_evaluate(ship, &fig, res);
	cJSON_Delete(o);
}
