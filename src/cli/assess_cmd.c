/*
 * assess_cmd.c - `assess` (Section 2 evaluation of a simulation, a results
 * file or an Appendix 5 form) and `check` (the early-design picture:
 * Appendix 4 predictions and the linear stability analysis of Appendix 3).
 *
 * The figures a criterion needs are always read from a results.json
 * condition object, whether it was just simulated or read back with -r: one
 * mapping, so a simulation and a reused file cannot be assessed
 * differently.
 */
#include "cli/cli.h"

#include <cjson/cJSON.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

void cli_crit_ship(const vsl_vessel *v, const vsl_condition *c, crit_ship *s)
{
	s->lpp_m = v->lpp_m;
	s->displacement_t = c->displacement_kg / 1000;
	s->cb = v->cb;
	s->test_speed_mps = c->test_speed_mps;
	s->low_powered_large = v->low_powered_large;
	s->from_trials = c->trial;
}

static double get(const cJSON *o, const char *a, const char *b)
{
	const cJSON *x = cJSON_GetObjectItemCaseSensitive(o, a);
	if (b)
		x = cJSON_GetObjectItemCaseSensitive(x, b);
	return cJSON_IsNumber(x) ? x->valuedouble : NAN;
}

/* An overshoot: null with "yaw_checked": false is an unbounded one. */
static double overshoot(const cJSON *m, const char *run, const char *key)
{
	double x = get(m, run, key);
	const cJSON *ok = cJSON_GetObjectItemCaseSensitive(
		cJSON_GetObjectItemCaseSensitive(m, run), "yaw_checked");
	return isnan(x) && cJSON_IsFalse(ok) ? INFINITY : x;
}

void cli_figures_from_json(const cJSON *m, int sides, crit_figures *f)
{
	static const char *const side[2] = {"starboard", "port"};
	char k[64];
	for (int s = 0; s < 2; s++) {
		if (!(sides & (1 << s))) { /* that side left out */
			f->td_m[s] = f->ad_m[s] = f->os10_1_deg[s] = NAN;
			f->os10_2_deg[s] = f->l10_m[s] = f->os20_1_deg[s] = NAN;
			snprintf(k, sizeof k, "pullout_%s", side[s]);
			f->residual_rad_s[s] = get(m, k, "residual_yaw_rate_rad_s");
			continue;
		}
		snprintf(k, sizeof k, "turning_%s", side[s]);
		f->td_m[s] = get(m, k, "tactical_diameter_m");
		f->ad_m[s] = get(m, k, "advance_m");
		snprintf(k, sizeof k, "zigzag_10_%s", side[s]);
		f->os10_1_deg[s] = overshoot(m, k, "first_overshoot_deg");
		f->os10_2_deg[s] = overshoot(m, k, "second_overshoot_deg");
		f->l10_m[s] = get(m, k, "distance_to_execute_m");
		snprintf(k, sizeof k, "zigzag_20_%s", side[s]);
		f->os20_1_deg[s] = overshoot(m, k, "first_overshoot_deg");
		snprintf(k, sizeof k, "pullout_%s", side[s]);
		f->residual_rad_s[s] = get(m, k, "residual_yaw_rate_rad_s");
	}
	f->hr_m = get(m, "crash_stop", "head_reach_m");
	f->tr_m = get(m, "crash_stop", "track_reach_m");
	const cJSON *sp = cJSON_GetObjectItemCaseSensitive(m, "spiral");
	const cJSON *st = cJSON_GetObjectItemCaseSensitive(sp, "stable");
	f->stable = cJSON_IsBool(st) ? cJSON_IsTrue(st) : -1;
	f->loop_width_deg = get(m, "spiral", "loop_width_deg");
}

static const char *kind_name(crit_kind k)
{
	return k == CRIT_RATED ? "rated" : k == CRIT_PASSFAIL ? "pass/fail" : "info";
}

cJSON *cli_assessment_json(const crit_result *r)
{
	cJSON *o = cJSON_CreateObject();
	cJSON *g = cJSON_AddObjectToObject(o, "ratings");
	cJSON_AddNumberToObject(g, "Rtd", r->rtd);
	cJSON_AddNumberToObject(g, "Rta10", r->rta10);
	cJSON_AddNumberToObject(g, "Rta20", r->rta20);
	cJSON_AddNumberToObject(g, "Rta", r->rta);
	cJSON_AddNumberToObject(g, "Rti", r->rti);
	cJSON_AddNumberToObject(g, "Rts", r->rts);
	cJSON_AddNumberToObject(g, "overall", r->overall);
	cJSON_AddStringToObject(o, "notation", r->notation);
	cJSON_AddBoolToObject(o, "mandatory_failed", r->mandatory_failed);
	cJSON_AddBoolToObject(o, "sister_vessel_waiver_open", r->waiver_open);
	cJSON_AddStringToObject(o, "sister_vessel_waiver", r->waiver);
	cJSON *res = cJSON_AddObjectToObject(o, "residual_yaw_rate_rad_s");
	cli_json_num(res, "starboard", r->residual_rad_s[0], 7);
	cli_json_num(res, "port", r->residual_rad_s[1], 7);
	cli_json_num(o, "l_over_v_s", r->l_over_v_s, 3);
	cli_json_num(o, "froude_number", r->froude, 5);
	cli_json_num(o, "f101_deg", r->f101_deg, 3);
	cli_json_num(o, "f102_deg", r->f102_deg, 3);
	cli_json_num(o, "fU_deg", r->fu_deg, 3);
	cJSON *a = cJSON_AddArrayToObject(o, "criteria");
	for (int i = 0; i < r->n_rows; i++) {
		const crit_row *w = &r->rows[i];
		cJSON *c = cJSON_CreateObject();
		cJSON_AddStringToObject(c, "id", w->id);
		cJSON_AddStringToObject(c, "criterion", w->label);
		cJSON_AddStringToObject(c, "equation", w->equation);
		cJSON_AddStringToObject(c, "kind", kind_name(w->kind));
		cJSON_AddBoolToObject(c, "mandatory", w->mandatory);
		cli_json_num(c, "value", w->value, 4);
		cJSON_AddStringToObject(c, "unit", w->unit);
		cli_json_num(c, "value_ship_lengths", w->value_L, 3);
		cJSON_AddStringToObject(c, "required", w->required);
		if (w->kind == CRIT_RATED)
			cJSON_AddNumberToObject(c, "rating", w->rating);
		if (w->kind == CRIT_PASSFAIL) {
			if (w->passed < 0)
				cJSON_AddNullToObject(c, "passed");
			else
				cJSON_AddBoolToObject(c, "passed", w->passed);
		}
		if (w->note[0])
			cJSON_AddStringToObject(c, "note", w->note);
		cJSON_AddItemToArray(a, c);
	}
	return o;
}

static void result_text(const crit_row *w, char *out, size_t n)
{
	if (w->kind == CRIT_RATED && !isnan(w->value))
		snprintf(out, n, "rating %d", w->rating);
	else if (w->kind == CRIT_PASSFAIL)
		snprintf(out, n, "%s", w->passed < 0 ? "not measured"
				       : w->passed ? "passed" : "FAILED");
	else if (w->kind == CRIT_RATED && isnan(w->value))
		snprintf(out, n, "rating 0 (not measured)");
	else if (!strcmp(w->id, "overshoot_rating"))
		snprintf(out, n, "Rta = %g", w->value);
	else
		snprintf(out, n, "%s", w->note);
}

void cli_assessment_text(FILE *f, const char *title, const crit_ship *s,
			 const crit_result *r)
{
	fprintf(f, "%s\n", title);
	fprintf(f, "L = %.1f m, V = %.2f kn (%.3f m/s), L/V = %.2f s, Fn = %.4f, "
		   "Cb = %.3f, displacement %.0f t\n\n",
		s->lpp_m, wh_mps2kn(s->test_speed_mps), s->test_speed_mps,
		r->l_over_v_s, r->froude, s->cb, s->displacement_t);
	fprintf(f, "%-44s %12s %9s  %-34s %s\n", "criterion", "value", "ships L",
		"required", "result");
	for (int i = 0; i < r->n_rows; i++) {
		const crit_row *w = &r->rows[i];
		char val[32], inl[16], res[160];
		if (!strcmp(w->id, "overshoot_rating"))
			snprintf(val, sizeof val, "-");
		else if (isinf(w->value))
			snprintf(val, sizeof val, "unbounded");
		else if (isfinite(w->value))
			snprintf(val, sizeof val, "%.*f %s",
				 !strcmp(w->unit, "rad/s") ? 5 : 2, w->value, w->unit);
		else
			snprintf(val, sizeof val, "n/a");
		if (isfinite(w->value_L))
			snprintf(inl, sizeof inl, "%.3f", w->value_L);
		else
			snprintf(inl, sizeof inl, "-");
		result_text(w, res, sizeof res);
		fprintf(f, "%-44s %12s %9s  %-34s %s\n", w->label, val, inl,
			w->required, res);
	}
	fprintf(f, "\nratings: Rtd %d  Rta10 %d  Rta20 %d  Rta %g  Rti %d  Rts %d  "
		   "overall %g (1.1)\n",
		r->rtd, r->rta10, r->rta20, r->rta, r->rti, r->rts, r->overall);
	fprintf(f, "notation: %s\n", r->notation);
	if (strcmp(r->waiver, "closed"))
		fprintf(f, "sister-vessel waiver (Section 1/5): %s (overall >= 3.0); "
			   "sister vessels of identical hull, draft, speed, steering, "
			   "propulsion and engine still need an initial turning test\n",
			r->waiver);
	if (r->mandatory_failed)
		fprintf(f, "a mandatory criterion failed\n");
}

/* ---- assess ------------------------------------------------------------ */

typedef struct assess_args {
	const char *ship, *results, *form;
	int json;
	int sides; /* CLI_SIDES_* */
} assess_args;

static int parse_assess(int argc, char **argv, assess_args *a)
{
	memset(a, 0, sizeof *a);
	a->sides = CLI_SIDES_BOTH;
	for (int i = 1; i < argc; i++) {
		const char *o = argv[i];
		if ((!strcmp(o, "-r") || !strcmp(o, "--results") ||
		     !strcmp(o, "--form")) && i + 1 < argc) {
			*(o[2] == 'f' ? &a->form : &a->results) = argv[++i];
		} else if (!strcmp(o, "--json")) {
			a->json = 1;
		} else if (!strcmp(o, "--side") && i + 1 < argc) {
			const char *w = argv[++i];
			a->sides = !strcmp(w, "starboard") ? CLI_SIDE_STBD
				   : !strcmp(w, "port")    ? CLI_SIDE_PORT
				   : !strcmp(w, "both")    ? CLI_SIDES_BOTH
							   : 0;
			if (!a->sides) {
				wh_error("%s: --side takes starboard, port or both (got "
					 "'%s')",
					 argv[0], w);
				return WH_EXIT_USAGE;
			}
		} else if (o[0] == '-' && o[1]) {
			wh_error("%s: unknown option or missing value '%s'", argv[0], o);
			return WH_EXIT_USAGE;
		} else if (!a->ship) {
			a->ship = o;
		} else {
			wh_error("%s: one vessel file only (got '%s' too)", argv[0], o);
			return WH_EXIT_USAGE;
		}
	}
	if (!a->form == !a->ship || (a->form && a->results)) {
		fprintf(stderr, "usage: wheelhouse assess SHIP.yaml [-r results.json] "
				"[--side starboard|port|both] [--json]\n       wheelhouse assess --form FORM.yaml "
				"[--json]\n");
		return WH_EXIT_USAGE;
	}
	return 0;
}

/* The results tree: simulated now, or read from -r FILE. */
static int results_tree(vsl_vessel *v, const char *file, cJSON **out)
{
	*out = NULL;
	if (!file) {
		cli_sim s;
		int rc = cli_simulate_all(v, &s);
		if (rc == WH_EXIT_OK)
			*out = cli_results_tree(&s);
		cli_sim_free(&s);
		return rc;
	}
	return cli_read_results(file, out);
}

int cli_read_results(const char *file, cJSON **out)
{
	size_t n;
	*out = NULL;
	wh_diag d;
	wh_diag_init(&d);
	char *text = wh_read_text(file, &n, &d);
	wh_diag_print(&d, stderr);
	wh_diag_free(&d);
	if (!text)
		return WH_EXIT_NOINPUT;
	*out = cJSON_ParseWithLength(text, n);
	if (!*out) {
		wh_error("%s: not a JSON file (near byte %ld)", file,
			 (long)(cJSON_GetErrorPtr() - text));
		free(text);
		return WH_EXIT_DATA;
	}
	free(text);
	return WH_EXIT_OK;
}

static const cJSON *find_condition(const cJSON *root, const char *name)
{
	const cJSON *c;
	cJSON_ArrayForEach(c, cJSON_GetObjectItemCaseSensitive(root, "conditions"))
	{
		const cJSON *nm = cJSON_GetObjectItemCaseSensitive(c, "name");
		if (cJSON_IsString(nm) && !strcmp(nm->valuestring, name))
			return c;
	}
	return NULL;
}

/* The first manoeuvre figure the criteria need that the object lacks. */
static const char *missing_figure(const cJSON *m)
{
	static const char *const need[][2] = {
		{"turning_starboard", "tactical_diameter_m"},
		{"turning_port", "tactical_diameter_m"},
		{"zigzag_10_starboard", "first_overshoot_deg"},
		{"zigzag_10_port", "first_overshoot_deg"},
		{"zigzag_20_starboard", "first_overshoot_deg"},
		{"zigzag_20_port", "first_overshoot_deg"},
		{"crash_stop", "head_reach_m"}};
	static char what[96];
	for (size_t i = 0; i < sizeof need / sizeof need[0]; i++) {
		const cJSON *o = cJSON_GetObjectItemCaseSensitive(m, need[i][0]);
		const cJSON *x = cJSON_GetObjectItemCaseSensitive(o, need[i][1]);
		if (!x || !(cJSON_IsNumber(x) || cJSON_IsNull(x))) {
			snprintf(what, sizeof what, "manoeuvres.%s.%s", need[i][0],
				 need[i][1]);
			return what;
		}
	}
	return NULL;
}

static int assess_vessel(const assess_args *a)
{
	vsl_vessel *v;
	int rc = cli_load(a->ship, &v);
	if (rc)
		return rc;
	cJSON *tree;
	rc = results_tree(v, a->results, &tree);
	cJSON *out = cJSON_CreateObject();
	cJSON_AddStringToObject(out, "vessel", v->name);
	cJSON_AddStringToObject(out, "source", a->results ? a->results : "simulation");
	cJSON *conds = cJSON_AddArrayToObject(out, "conditions");
	for (int i = 0; i < v->n_conditions && rc == WH_EXIT_OK; i++) {
		const vsl_condition *c = &v->conditions[i];
		const cJSON *jc = find_condition(tree, c->name);
		if (!jc) {
			wh_error("%s: no condition \"%s\" in it", a->results, c->name);
			rc = WH_EXIT_DATA;
			break;
		}
		const cJSON *man = cJSON_GetObjectItemCaseSensitive(jc, "manoeuvres");
		const char *lack = missing_figure(man);
		if (a->results && lack) {
			wh_error("%s: condition \"%s\" has no %s: not a results file "
				 "of 'wheelhouse simulate'",
				 a->results, c->name, lack);
			rc = WH_EXIT_DATA;
			break;
		}
		crit_ship ship;
		crit_figures fig;
		crit_result res;
		cli_crit_ship(v, c, &ship);
		cli_figures_from_json(man, a->sides, &fig);
		crit_evaluate(&ship, &fig, &res);
		if (a->json) {
			cJSON *o = cJSON_CreateObject();
			cJSON_AddStringToObject(o, "name", c->name);
			cJSON_AddItemToObject(o, "assessment", cli_assessment_json(&res));
			cJSON_AddItemToArray(conds, o);
		} else {
			char title[512];
			snprintf(title, sizeof title,
				 "%sassessment of \"%s\", condition \"%s\" (%s; %s)",
				 i ? "\n" : "", v->name, c->name,
				 a->results ? a->results : "simulation",
				 a->sides == CLI_SIDES_BOTH
					 ? "port and starboard averaged, Section 2/1"
				 : a->sides == CLI_SIDE_STBD ? "starboard side only"
							     : "port side only");
			cli_assessment_text(stdout, title, &ship, &res);
		}
		/* the notation is for full load (conditions[0], V3) */
		if (i == 0 && res.mandatory_failed)
			rc = WH_EXIT_CRITERION;
	}
	if (a->json && (rc == WH_EXIT_OK || rc == WH_EXIT_CRITERION)) {
		char *t = cJSON_Print(out);
		printf("%s\n", t);
		cJSON_free(t);
	}
	cJSON_Delete(out);
	cJSON_Delete(tree);
	vsl_free(v);
	return rc;
}

static void form_ship(const trl_form *f, crit_ship *s, crit_figures *g)
{
	double L = f->lpp_m;
	s->lpp_m = L;
	s->displacement_t = f->displacement_kg / 1000;
	s->cb = f->cb;
	s->test_speed_mps = f->approach_speed_mps;
	s->low_powered_large = f->low_powered_large;
	s->from_trials = 1; /* an Appendix 5 form reports sea trials */
	for (int k = 0; k < 2; k++) {
		g->td_m[k] = f->td_L[k] * L;
		g->ad_m[k] = f->ad_L[k] * L;
		g->os10_1_deg[k] = f->os10_1_deg[k];
		g->os10_2_deg[k] = f->os10_2_deg[k];
		g->l10_m[k] = f->l10_L[k] * L;
		g->os20_1_deg[k] = f->os20_1_deg[k];
		g->residual_rad_s[k] = f->residual_rad_s[k];
	}
	g->hr_m = f->hr_L * L;
	g->tr_m = f->tr_L * L;
	g->stable = f->pullout_stable;
	g->loop_width_deg = f->loop_width_deg;
}

static int assess_form(const assess_args *a)
{
	struct stat st;
	if (stat(a->form, &st) != 0) {
		wh_error("cannot read '%s': %s", a->form, strerror(errno));
		return WH_EXIT_NOINPUT;
	}
	wh_diag d;
	wh_diag_init(&d);
	trl_form *f = trl_form_load(a->form, &d);
	wh_diag_print(&d, stderr);
	wh_diag_free(&d);
	if (!f)
		return WH_EXIT_DATA;
	crit_ship ship;
	crit_figures fig;
	crit_result res;
	form_ship(f, &ship, &fig);
	for (int k = 0; k < 2; k++)
		if (!(a->sides & (1 << k)))
			fig.td_m[k] = fig.ad_m[k] = fig.os10_1_deg[k] =
				fig.os10_2_deg[k] = fig.l10_m[k] = fig.os20_1_deg[k] = NAN;
	crit_evaluate(&ship, &fig, &res);
	if (a->json) {
		cJSON *o = cJSON_CreateObject();
		cJSON_AddStringToObject(o, "form", f->path);
		cJSON_AddStringToObject(o, "ship", f->ship_name);
		cJSON_AddStringToObject(o, "reported_by",
					f->by_shipyard ? f->shipyard : f->surveyor);
		cJSON_AddStringToObject(o, "trial_date", f->trial_date);
		cJSON_AddItemToObject(o, "assessment", cli_assessment_json(&res));
		char *t = cJSON_Print(o);
		printf("%s\n", t);
		cJSON_free(t);
		cJSON_Delete(o);
	} else {
		char title[512];
		snprintf(title, sizeof title,
			 "assessment of \"%s\" from the Appendix 5 form %s (%s %s, "
			 "trials of %s)",
			 f->ship_name, f->path, f->by_shipyard ? "shipyard" : "surveyor",
			 f->by_shipyard ? f->shipyard : f->surveyor, f->trial_date);
		cli_assessment_text(stdout, title, &ship, &res);
	}
	int rc = res.mandatory_failed ? WH_EXIT_CRITERION : WH_EXIT_OK;
	trl_form_free(f);
	return rc;
}

int cli_cmd_assess(int argc, char **argv)
{
	assess_args a;
	int rc = parse_assess(argc, argv, &a);
	if (rc)
		return rc;
	return a.form ? assess_form(&a) : assess_vessel(&a);
}

/* ---- check ------------------------------------------------------------- */

static void a4_input(const vsl_vessel *v, const vsl_condition *c,
		     crit_a4_input *in)
{
	memset(in, 0, sizeof *in);
	in->lpp_m = v->lpp_m;
	in->breadth_m = v->breadth_m;
	in->draft_design_m = v->design_draft_m;
	in->draft_m = 0.5 * (c->draft_fwd_m + c->draft_aft_m); /* T_L */
	in->trim_m = c->draft_aft_m - c->draft_fwd_m; /* + by the stern */
	in->cb = v->cb;
	in->rudder_deg = wh_rad2deg(v->rudder.max_angle_rad);
	in->span_m = v->rudder.span_m;
	in->chord_m = v->rudder.chord_m;
	in->bow_area_m2 = v->bow_profile_area_m2;
	in->stern_type = (int)v->stern;
	in->speed_kn = wh_mps2kn(c->test_speed_mps);
	in->type = (crit_vessel_type)v->type; /* same order as Table 2 */
	in->steam_turbine = v->engine.type == VSL_ENGINE_STEAM_TURBINE;
	/* T_Rv: the engine stopped, then full reverse reached (NOTES.md 5) */
	in->t_reverse_s = v->engine.time_to_stop_s + v->engine.time_to_full_reverse_s;
}

/* The tables the poster prints beside the manoeuvres, for condition c. */
static const double squat_ukc_m[] = {0.5, 1, 2, 3, 5};
static const double squat_kn[] = {4, 6, 8, 10, 12, 14};
static const double heel_deg[] = {1, 2, 3, 5, 10};
#define NSQ_U (int)(sizeof squat_ukc_m / sizeof squat_ukc_m[0])
#define NSQ_V (int)(sizeof squat_kn / sizeof squat_kn[0])
#define N_HEEL (int)(sizeof heel_deg / sizeof heel_deg[0])

static double squat_of(const vsl_vessel *v, const vsl_condition *c, int i,
		       int j)
{
	return crit_condition_squat_m(v, c, squat_ukc_m[i], wh_kn2mps(squat_kn[j]));
}

static double blind_of(const vsl_vessel *v, const vsl_condition *c,
		       double *limit, int *by)
{
	return crit_vessel_blind_m(v, c->draft_fwd_m, c->draft_aft_m, limit, by);
}

static void poster_tables_text(const vsl_vessel *v, const vsl_condition *c)
{
	double t = 0.5 * (c->draft_fwd_m + c->draft_aft_m);
	printf("squat (ICORELS, PIANC 1997; open water), mean draft %.2f m: "
	       "sinkage, m\n  UKC / speed", t);
	for (int j = 0; j < NSQ_V; j++)
		printf(" %6.0f kn", squat_kn[j]);
	printf("\n");
	for (int i = 0; i < NSQ_U; i++) {
		printf("  %5.1f m    ", squat_ukc_m[i]);
		for (int j = 0; j < NSQ_V; j++) {
			double sq = squat_of(v, c, i, j);
			if (isfinite(sq))
				printf(" %9.2f", sq);
			else
				printf(" %9s", "-");
		}
		printf("\n");
	}
	printf("draft increase with heel (rectangular section): ");
	for (int i = 0; i < N_HEEL; i++)
		printf("%s%.0f deg %.2f m", i ? ", " : "", heel_deg[i],
		       crit_heel_draft_increase_m(v->breadth_m, t,
						  wh_deg2rad(heel_deg[i])));
	printf("\n");
	int by;
	double lim;
	double d = blind_of(v, c, &lim, &by);
	if (v->bridge.given)
		printf("blind sector ahead of the bow: %.0f m%s%s; SOLAS V/22 limit "
		       "%.0f m: %s\n",
		       d, by >= 0 ? ", behind the " : "",
		       by >= 0 ? v->bridge.obstructions[by].name : "",
		       lim, d <= lim ? "met" : "NOT MET");
}

static cJSON *poster_tables_json(const vsl_vessel *v, const vsl_condition *c)
{
	cJSON *o = cJSON_CreateObject();
	cJSON *sq = cJSON_AddArrayToObject(o, "squat_m");
	for (int i = 0; i < NSQ_U; i++)
		for (int j = 0; j < NSQ_V; j++) {
			cJSON *e = cJSON_CreateObject();
			cli_json_num(e, "ukc_m", squat_ukc_m[i], 2);
			cli_json_num(e, "speed_kn", squat_kn[j], 2);
			cli_json_num(e, "squat_m", squat_of(v, c, i, j), 3);
			cJSON_AddItemToArray(sq, e);
		}
	cJSON *hl = cJSON_AddArrayToObject(o, "heel_draft_increase_m");
	double t = 0.5 * (c->draft_fwd_m + c->draft_aft_m);
	for (int i = 0; i < N_HEEL; i++) {
		cJSON *e = cJSON_CreateObject();
		cli_json_num(e, "heel_deg", heel_deg[i], 1);
		cli_json_num(e, "increase_m",
			     crit_heel_draft_increase_m(v->breadth_m, t,
							wh_deg2rad(heel_deg[i])),
			     3);
		cJSON_AddItemToArray(hl, e);
	}
	int by;
	double lim;
	double d = blind_of(v, c, &lim, &by);
	cli_json_num(o, "blind_sector_m", isinf(d) ? NAN : d, 1);
	cli_json_num(o, "blind_sector_limit_m", lim, 1);
	return o;
}

static cJSON *check_json(const vsl_condition *c, const crit_a4_result *p,
			 const sim_linear *k)
{
	cJSON *o = cJSON_CreateObject();
	cJSON_AddStringToObject(o, "name", c->name);
	cJSON *t = cJSON_AddObjectToObject(o, "appendix4_turning");
	cli_json_num(t, "steady_diameter_L", p->std_L, 3);
	cli_json_num(t, "tactical_diameter_L", p->td_L, 3);
	cli_json_num(t, "advance_L", p->ad_L, 3);
	cli_json_num(t, "transfer_L", p->tr_L, 3);
	cli_json_num(t, "steady_turn_speed_kn", p->vt_kn, 3);
	cJSON *w = cJSON_AddArrayToObject(t, "outside_table_1");
	for (int i = 0; i < p->n_warn; i++) {
		cJSON *x = cJSON_CreateObject();
		cJSON_AddStringToObject(x, "parameter", p->warn[i].parameter);
		cli_json_num(x, "value", p->warn[i].value, 4);
		cli_json_num(x, "min", p->warn[i].min, 4);
		cli_json_num(x, "max", p->warn[i].max, 4);
		cJSON_AddItemToArray(w, x);
	}
	cJSON *s = cJSON_AddObjectToObject(o, "appendix4_stopping");
	cli_json_num(s, "A_low", p->a_low, 3);
	cli_json_num(s, "A_high", p->a_high, 3);
	cli_json_num(s, "B_low", p->b_low, 3);
	cli_json_num(s, "B_high", p->b_high, 3);
	cli_json_num(s, "C", p->c, 3);
	cli_json_num(s, "C_L", p->c_l, 3);
	cli_json_num(s, "track_reach_low_L", p->reach_low_L, 3);
	cli_json_num(s, "track_reach_high_L", p->reach_high_L, 3);
	cJSON *l = cJSON_AddObjectToObject(o, "linear_stability");
	cli_json_num(l, "a", k->a, 9);
	cli_json_num(l, "b", k->b, 9);
	cli_json_num(l, "c", k->c, 10);
	cJSON *ev = cJSON_AddArrayToObject(l, "eigenvalues");
	for (int i = 0; i < 2; i++) {
		cJSON *e = cJSON_CreateObject();
		cli_json_num(e, "re", k->lambda_re[i], 5);
		cli_json_num(e, "im", k->lambda_im[i], 5);
		cli_json_num(e, "re_per_s", k->lambda_s[i], 7);
		cJSON_AddItemToArray(ev, e);
	}
	cJSON_AddBoolToObject(l, "stable", k->stable);
	cli_json_num(l, "rudder_deg", wh_rad2deg(k->rudder_rad), 3);
	cli_json_num(l, "turning_radius_L", k->radius_L, 3);
	cli_json_num(l, "drift_angle_deg", k->drift_deg, 4);
	return o;
}

static void check_text(const vsl_vessel *v, const vsl_condition *c,
		       const crit_a4_result *p, const sim_linear *k)
{
	printf("condition \"%s\": early-design prediction (Appendix 4)\n", c->name);
	printf("  steady turning diameter STD/L  %7.2f   (A4.1)\n", p->std_L);
	printf("  tactical diameter      TD/L    %7.2f   (A4.2)\n", p->td_L);
	printf("  advance                Ad/L    %7.2f   (A4.3)\n", p->ad_L);
	printf("  transfer               Tr/L    %7.2f   (A4.4)\n", p->tr_L);
	printf("  speed in steady turn   V_T     %7.2f kn (A4.5)\n", p->vt_kn);
	for (int i = 0; i < p->n_warn; i++)
		printf("  warning: %s = %.4g is outside Appendix 4 Table 1 (%.4g to "
		       "%.4g): the prediction may mislead\n",
		       p->warn[i].parameter, p->warn[i].value, p->warn[i].min,
		       p->warn[i].max);
	printf("  stopping: A %.0f to %.0f (Table 2), B %.1f to %.1f (Table 3), "
	       "C_L %.2f (A4.9), C %.2f (A4.8)\n",
	       p->a_low, p->a_high, p->b_low, p->b_high, p->c_l, p->c);
	printf("  track reach %.2f to %.2f L  (A4.6), (A4.7); limit 15 L%s\n",
	       p->reach_low_L, p->reach_high_L,
	       v->low_powered_large ? " (20 L: low-powered large displacement)" : "");
	printf("linear straight-line stability (Appendix 3)\n");
	printf("  m' %.5f  I'z %.6f  Y'v %.5f  Y'r %.5f  N'v %.5f  N'r %.5f\n",
	       k->m, k->iz, k->yv, k->yr, k->nv, k->nr);
	printf("  a %.4e  b %.4e  c %.4e   (A3.46)\n", k->a, k->b, k->c);
	for (int i = 0; i < 2; i++)
		printf("  lambda%d = %.4f%+.4fi  (t' = t U/L; %.5f 1/s)   (A3.47)\n",
		       i + 1, k->lambda_re[i], k->lambda_im[i], k->lambda_s[i]);
	printf("  %s: c %s 0   (A3.51)\n",
	       k->stable ? "straight-line stable" : "straight-line unstable",
	       k->c > 0 ? ">" : "<=");
	if (k->stable)
		printf("  linear steady turn, 1 deg of rudder: radius %.1f L (as 1/delta), "
		       "drift angle %.3f deg (as delta)   (A3/2.9, small angles "
		       "only)\n",
		       k->radius_L, k->drift_deg);
}

int cli_cmd_check(int argc, char **argv)
{
	const char *ship = NULL;
	int json = 0;
	for (int i = 1; i < argc; i++) {
		if (!strcmp(argv[i], "--json"))
			json = 1;
		else if (argv[i][0] == '-' && argv[i][1]) {
			wh_error("check: unknown option '%s'", argv[i]);
			return WH_EXIT_USAGE;
		} else if (!ship)
			ship = argv[i];
		else {
			wh_error("check: one vessel file only (got '%s' too)", argv[i]);
			return WH_EXIT_USAGE;
		}
	}
	if (!ship) {
		fprintf(stderr, "usage: wheelhouse check SHIP.yaml [--json]\n");
		return WH_EXIT_USAGE;
	}
	vsl_vessel *v;
	int rc = cli_load(ship, &v);
	if (rc)
		return rc;
	if (!json)
		printf("%s: vessel file is valid (\"%s\", %d loading condition%s)\n\n",
		       ship, v->name, v->n_conditions, v->n_conditions == 1 ? "" : "s");
	cJSON *out = cJSON_CreateObject();
	cJSON_AddStringToObject(out, "vessel", v->name);
	cJSON *conds = cJSON_AddArrayToObject(out, "conditions");
	wh_diag d;
	wh_diag_init(&d);
	for (int i = 0; i < v->n_conditions && !rc; i++) {
		const vsl_condition *c = &v->conditions[i];
		crit_a4_input in;
		crit_a4_result p;
		a4_input(v, c, &in);
		crit_appendix4(&in, &p);
		hyd_model m;
		sim_ctx x;
		sim_linear k;
		if (hyd_build(v, c, &m, &d) < 0) {
			rc = WH_EXIT_DATA;
			break;
		}
		if (sim_ctx_init(&x, v, c, &m, &d) == 0) {
			sim_linearise(&x, c->test_speed_mps, &k);
			sim_ctx_free(&x);
			if (json) {
				cJSON *o = check_json(c, &p, &k);
				cJSON_AddItemToObject(o, "poster_tables",
						      poster_tables_json(v, c));
				cJSON_AddItemToArray(conds, o);
			} else {
				check_text(v, c, &p, &k);
				poster_tables_text(v, c);
			}
		} else {
			rc = WH_EXIT_SOFTWARE;
		}
		hyd_free(&m);
		if (!json && i + 1 < v->n_conditions)
			printf("\n");
	}
	wh_diag_print(&d, stderr);
	wh_diag_free(&d);
	if (json && !rc) {
		char *t = cJSON_Print(out);
		printf("%s\n", t);
		cJSON_free(t);
	}
	cJSON_Delete(out);
	vsl_free(v);
	return rc;
}
