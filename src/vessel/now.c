/*
 * now.c - the ship's condition today, as the master fills in the pilot
 * card before a pilot boards: drafts, displacement, air draft, gyro error,
 * the equipment checked, defects and remarks.  From a small YAML file
 * (`pilot-card --condition NOW.yaml`) and/or command-line options, each
 * value checked against the vessel it is for:
 *
 *     now.yaml:3:12: draft_fwd must be > 0 and <= 21.34 m (110 % of the
 *     design draft 19.4 m) (got 25 m)
 *
 * Ranges (vsl_now_check): drafts above 0 and at most 110 % of the design
 * draft, trim at most 5 % of Lpp, the amidships draft between the ends
 * (0.5 m of hog or sag allowed); displacement above 0 and at most 110 %
 * of the design displacement; air draft above 0 and at most the vessel's
 * air draft plus its design draft (the light ship), else 100 m; gyro error
 * within 10 deg.  A value refused is reported and the card not printed.
 */
#include "vessel/vessel.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

const char *const vsl_equipment_names[VSL_N_EQUIPMENT + 1] = {
	"anchors", "whistle", "radar", "arpa", "speed_log", "rate_of_turn",
	"gyro", "vhf", "position_fixing", "echo_sounder", "steering_gear", NULL};

static const char *const now_keys[] = {
	"date", "port", "agent", "draft_fwd", "draft_aft", "draft_mid",
	"displacement", "air_draft", "gyro_error", "anchors_ready",
	"equipment", "problems", "remarks", NULL};
static const char *const status_names[] = {"defective", "ready", NULL};

void vsl_now_init(vsl_now *n)
{
	memset(n, 0, sizeof *n);
	n->draft_fwd_m = n->draft_aft_m = n->draft_mid_m = NAN;
	n->displacement_kg = n->air_draft_m = n->gyro_error_rad = NAN;
	n->anchors_ready = -1;
	for (int i = 0; i < VSL_N_EQUIPMENT; i++)
		n->equipment[i] = -1;
}

int vsl_now_given(const vsl_now *n)
{
	int any = n->date[0] || n->port[0] || n->agent[0] || n->problems[0] ||
		  n->remarks[0] || n->anchors_ready >= 0;
	double x[] = {n->draft_fwd_m, n->draft_aft_m, n->draft_mid_m,
		      n->displacement_kg, n->air_draft_m, n->gyro_error_rad};
	for (size_t i = 0; i < sizeof x / sizeof x[0]; i++)
		any |= isfinite(x[i]);
	for (int i = 0; i < VSL_N_EQUIPMENT; i++)
		any |= n->equipment[i] >= 0;
	return any;
}

enum { M_FWD, M_AFT, M_MID, M_DISP, M_AIR, M_GYRO, M_N };

/* A value out of range, where it came from: the file's line, or the
 * option that gave it (options spell the keys with '-'). */
static void bad(wh_diag *d, const vsl_now *n, int which, const char *range,
		double got, const char *unit)
{
	static const char *const key[M_N] = {"draft_fwd", "draft_aft", "draft_mid",
					     "displacement", "air_draft",
					     "gyro_error"};
	static const char *const opt[M_N] = {"draft-fwd", "draft-aft", "draft-mid",
					     "displacement", "air-draft",
					     "gyro-error"};
	const vsl_mark *m = &n->mark[which];
	if (m->line)
		wh_diag_error(d, n->file, m->line, m->col, "%s must be %s (got %g %s)",
			      key[which], range, got, unit);
	else
		wh_diag_error(d, NULL, 0, 0, "--%s must be %s (got %g %s)", opt[which],
			      range, got, unit);
}

int vsl_now_check(const vsl_vessel *v, const vsl_now *n, wh_diag *d)
{
	int e0 = d->errors;
	char r[200];
	double tmax = 1.1 * v->design_draft_m;
	double t[3] = {n->draft_fwd_m, n->draft_aft_m, n->draft_mid_m};
	for (int i = 0; i < 3; i++)
		if (isfinite(t[i]) && !(t[i] > 0 && t[i] <= tmax + 1e-9)) {
			snprintf(r, sizeof r, "> 0 and <= %.2f m (110 %% of the design "
				 "draft %.2f m)", tmax, v->design_draft_m);
			bad(d, n, i, r, t[i], "m");
		}
	if (d->errors == e0 && isfinite(t[0]) && isfinite(t[1]) &&
	    fabs(t[0] - t[1]) > 0.05 * v->lpp_m) {
		snprintf(r, sizeof r, "within %.1f m of the forward draft %.2f m (a "
			 "trim of 5 %% of Lpp)", 0.05 * v->lpp_m, t[0]);
		bad(d, n, M_AFT, r, t[1], "m");
	}
	if (d->errors == e0 && isfinite(t[2]) && isfinite(t[0]) && isfinite(t[1])) {
		double lo = fmin(t[0], t[1]) - 0.5, hi = fmax(t[0], t[1]) + 0.5;
		if (!(t[2] >= lo && t[2] <= hi)) {
			snprintf(r, sizeof r, "between %.2f and %.2f m (the drafts at "
				 "the ends, 0.5 m of hog or sag either way)", lo, hi);
			bad(d, n, M_MID, r, t[2], "m");
		}
	}
	double dmax = 1.1 * v->displacement_kg;
	if (isfinite(n->displacement_kg) &&
	    !(n->displacement_kg > 0 && n->displacement_kg <= dmax)) {
		snprintf(r, sizeof r, "> 0 and <= %.0f t (110 %% of the design "
			 "displacement)", dmax / 1000);
		bad(d, n, M_DISP, r, n->displacement_kg / 1000, "t");
	}
	int known = isfinite(v->doc.air_draft_m);
	double amax = known ? v->doc.air_draft_m + v->design_draft_m : 100;
	if (isfinite(n->air_draft_m) && !(n->air_draft_m > 0 && n->air_draft_m <= amax)) {
		if (known)
			snprintf(r, sizeof r, "> 0 and <= %.1f m (the air draft at the "
				 "design draft plus that draft)", amax);
		else
			snprintf(r, sizeof r, "> 0 and <= %.0f m", amax);
		bad(d, n, M_AIR, r, n->air_draft_m, "m");
	}
	if (isfinite(n->gyro_error_rad) && !(fabs(n->gyro_error_rad) <= wh_deg2rad(10)))
		bad(d, n, M_GYRO, "within -10 and 10 deg (a larger error "
		    "is a defect: write it under problems)",
		    wh_rad2deg(n->gyro_error_rad), "deg");
	return d->errors == e0 ? 0 : -1;
}

static void load_root(wh_ydoc *doc, void *obj)
{
	vsl_now *n = obj;
	wh_ysect top;
	if (wh_yaml_open_root(&top, doc, now_keys, "a condition file needs "
			      "at least one of its keys (draft_fwd, ...)",
			      "a condition file must be a mapping (draft_fwd: "
			      "12.1 m, ...)") < 0)
		return;
	wh_yaml_str(&top, "date", 0, n->date, sizeof n->date);
	wh_yaml_str(&top, "port", 0, n->port, sizeof n->port);
	wh_yaml_str(&top, "agent", 0, n->agent, sizeof n->agent);
	wh_yaml_str(&top, "problems", 0, n->problems, sizeof n->problems);
	wh_yaml_str(&top, "remarks", 0, n->remarks, sizeof n->remarks);
	static const wh_ynum spec[M_N] = {
		{"draft_fwd", WH_DIM_LENGTH, "m", 0, 0, 0},
		{"draft_aft", WH_DIM_LENGTH, "m", 0, 0, 0},
		{"draft_mid", WH_DIM_LENGTH, "m", 0, 0, 0},
		{"displacement", WH_DIM_MASS, "t", 0, 0, 0},
		{"air_draft", WH_DIM_LENGTH, "m", 0, 0, 0},
		{"gyro_error", WH_DIM_ANGLE, "deg", 0, 0, 0}};
	double *out[M_N] = {&n->draft_fwd_m, &n->draft_aft_m, &n->draft_mid_m,
			    &n->displacement_kg, &n->air_draft_m, &n->gyro_error_rad};
	for (int i = 0; i < M_N; i++) {
		wh_ynode *at = wh_yaml_num(&top, &spec[i], out[i]);
		if (at)
			n->mark[i] = (vsl_mark){wh_yaml_line(at), wh_yaml_col(at)};
	}
	wh_yaml_bool(&top, "anchors_ready", 0, &n->anchors_ready);
	wh_ysect eq;
	if (wh_yaml_child(&top, "equipment", 0, vsl_equipment_names, &eq) == 0)
		for (int i = 0; i < VSL_N_EQUIPMENT; i++)
			wh_yaml_enum(&eq, vsl_equipment_names[i], status_names, 0,
				     &n->equipment[i]);
}

int vsl_now_read(const char *path, vsl_now *n, wh_diag *d)
{
	vsl_now_init(n);
	snprintf(n->file, sizeof n->file, "%s", path);
	return wh_yaml_load(path, NULL, 0, "a condition file", d, load_root, n);
}

int vsl_now_load(const char *path, const vsl_vessel *v, vsl_now *n,
		 wh_diag *d)
{
	if (vsl_now_read(path, n, d) < 0)
		return -1;
	return vsl_now_check(v, n, d);
}
