/*
 * test_xcg.c - a ship whose centre of gravity lies well aft of midships
 * (x_cg = -0.03 L): results.json, the assessment, the poster and the pilot
 * card must agree on every figure they share, and those figures must be
 * of the midship point, as IMO defines advance, transfer, the diameters
 * and the reaches.  With x_cg = 0 (the sample) the centre of gravity and
 * midships coincide, and no other test can see the two disagree.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/app.h"
#include "docs/internal.h"
#include "edit.h"

static vsl_vessel *ship;
static app_sim sim;
static cJSON *tree;
static double xb_m; /* midships, forward of the centre of gravity */

static int setup(void **state)
{
	wh_diag d;
	wh_diag_init(&d);
	size_t n;
	char *text = wh_read_text("samples/abs-vlcc.yaml", &n, &d);
	if (!text)
		return -1;
	/* 0.03 of the sample's 349.8 m, aft */
	char *aft = replaced(text, "  x_cg: 0 m ", "  x_cg: -10.494 m ");
	ship = vsl_load_text("xcg-aft.yaml", aft, strlen(aft), &d);
	free(text);
	free(aft);
	wh_diag_print(&d, stderr);
	wh_diag_free(&d);
	if (!ship || app_simulate(ship, &sim) != 0)
		return -1;
	xb_m = -ship->conditions[0].x_cg_m;
	tree = app_results_tree(&sim);
	return dl_fonts_init("fonts", NULL) < 0 ? -1 : 0;
}

static int teardown(void **state)
{
	cJSON_Delete(tree);
	app_sim_free(&sim);
	vsl_free(ship);
	dl_fonts_done();
	return 0;
}

static const cJSON *manoeuvres(void)
{
	const cJSON *c0 =
		cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(tree, "conditions"), 0);
	return cJSON_GetObjectItemCaseSensitive(c0, "manoeuvres");
}

/* results.json's number at manoeuvres.RUN.KEY (NAN for null). */
static double json_fig(const char *run, const char *key)
{
	const cJSON *o = cJSON_GetObjectItemCaseSensitive(manoeuvres(), run);
	const cJSON *x = cJSON_GetObjectItemCaseSensitive(o, key);
	assert_non_null(x);
	return cJSON_IsNumber(x) ? x->valuedouble : NAN;
}

/* The figures are of midships: advance differs from the centre of
 * gravity's by the distance between them (the point is that far ahead
 * at the execute and abeam at 90 deg); the tactical diameter, measured
 * 180 deg later when the point is as far astern, does not. */
static void test_figures_of_midships(void **state)
{
	assert_true(xb_m > 10);
	int differ = 0;
	for (int s = 0; s < 2; s++) {
		const meas_run_fig *r = meas_figures_side(&sim.figs[0], MEAS_TURNING,
							  s ? -1 : 1, 0);
		assert_non_null(r);
		meas_turning cg;
		assert_int_equal(meas_turning_circle(r->run.traj, &cg), 0);
		assert_true(fabs(r->turn.advance_m - (cg.advance_m - xb_m)) < 0.05);
		assert_true(fabs(r->turn.tactical_diameter_m - cg.tactical_diameter_m) < 0.5);
		/* and the speed at 90 deg the poster prints is the midship
		 * point's, which a reader of the poster can tell from the
		 * centre of gravity's */
		char mid[32], at_cg[32];
		snprintf(mid, sizeof mid, "%.1f", wh_mps2kn(r->turn.speed_at_heading_mps[0]));
		snprintf(at_cg, sizeof at_cg, "%.1f", wh_mps2kn(cg.speed_at_heading_mps[0]));
		differ += strcmp(mid, at_cg) != 0;
	}
	assert_true(differ > 0); /* so the poster test below can tell */
	assert_true(sim.figs[0].x_ref_m == xb_m);
}

/* results.json holds the Figures, every number of every run, at the
 * precision it prints. */
static void test_results_json_is_the_figures(void **state)
{
	const meas_figures *f = &sim.figs[0];
	int checked = 0;
	for (int i = 0; i < f->n_runs; i++) {
		const meas_run_fig *r = &f->runs[i];
		if (r->run.m->json != MEAS_JSON_RUN)
			continue;
		const cJSON *o = cJSON_GetObjectItemCaseSensitive(manoeuvres(), r->run.name);
		assert_non_null(o);
		for (const meas_field *fd = r->run.m->fields; fd->key; fd++) {
			if (fd->conv == MEAS_ERROR || fd->conv == MEAS_EXECUTES ||
			    fd->conv == MEAS_BOOL)
				continue;
			const cJSON *x = o;
			char key[64];
			snprintf(key, sizeof key, "%s", fd->key);
			for (char *part = strtok(key, "."); part; part = strtok(NULL, "."))
				x = cJSON_GetObjectItemCaseSensitive(x, part);
			assert_non_null(x);
			double want = meas_printed(meas_field_value(f, r, fd), fd->decimals);
			if (isfinite(want))
				assert_true(cJSON_IsNumber(x) && x->valuedouble == want);
			else
				assert_true(cJSON_IsNull(x));
			checked++;
		}
	}
	assert_true(checked > 70);
}

/* The assessment rates what results.json says: Ad and TD as the mean of
 * its two sides. */
static void test_assessment_agrees(void **state)
{
	crit_ship s;
	crit_result r;
	app_assess(&sim, 0, CRIT_SIDES_BOTH, &s, &r);
	double ad = 0.5 * (json_fig("turning_starboard", "advance_m") +
			   json_fig("turning_port", "advance_m"));
	double td = 0.5 * (json_fig("turning_starboard", "tactical_diameter_m") +
			   json_fig("turning_port", "tactical_diameter_m"));
	double hr = json_fig("crash_stop", "head_reach_m");
	int seen = 0;
	for (int i = 0; i < r.n_rows; i++) {
		if (!strcmp(r.rows[i].id, "advance"))
			assert_true(fabs(r.rows[i].value - ad) < 1e-9), seen++;
		if (!strcmp(r.rows[i].id, "tactical_diameter"))
			assert_true(fabs(r.rows[i].value - td) < 1e-9), seen++;
		if (!strcmp(r.rows[i].id, "head_reach"))
			assert_true(fabs(r.rows[i].value - hr) < 1e-9), seen++;
	}
	assert_int_equal(seen, 3);
}

/* Does the document's display list print `text` as a whole run of text,
 * or as the end of one (end != 0: after bold words, as in a hull mark's
 * "<b>90°</b> 2 min 50 s, 7.8 kn")? */
static int prints_as(const char *dump, const char *text, int end)
{
	char q[256];
	snprintf(q, sizeof q, "%s%s\"\n", end ? "" : "\"", text);
	return strstr(dump, q) != NULL;
}

static int prints(const char *dump, const char *text)
{
	return prints_as(dump, text, 0);
}

/* The poster prints results.json's crash stop, Williamson turn and the
 * turning circle's speed at 90 deg (of midships). */
static void test_poster_agrees(void **state)
{
	wh_diag d;
	wh_diag_init(&d);
	doc_template *t = doc_template_load("templates/poster.yaml", "poster",
					    doc_poster_blocks, 1, &d);
	assert_non_null(t);
	dl_doc doc;
	dl_doc_init(&doc, 0);
	assert_int_equal(app_poster_doc(&sim, t, NULL, 0, 0, &doc, &d), 0);
	char *dump = dl_dump(&doc);
	char want[64], b[160];
	/* Parts 6: the crash stop's reaches, in cables */
	dx_num(b, sizeof b, json_fig("crash_stop", "head_reach_m") / WH_CABLE_M, 1);
	assert_true(prints(dump, b));
	dx_num(b, sizeof b, json_fig("crash_stop", "track_reach_m") / WH_CABLE_M, 1);
	assert_true(prints(dump, b));
	dx_mmss(b, sizeof b, json_fig("crash_stop", "time_to_stop_s"));
	assert_true(prints(dump, b));
	/* Part 3: the Williamson turn */
	dx_mmss(b, sizeof b, json_fig("williamson_starboard", "time_to_reciprocal_s"));
	assert_true(prints(dump, b));
	dx_num(want, sizeof want,
	       fabs(json_fig("williamson_starboard", "lateral_offset_m")) / WH_CABLE_M, 2);
	snprintf(b, sizeof b, "%s cables", want);
	assert_true(prints(dump, b));
	/* Part 5: time and speed at each hull mark, as results.json has them */
	static const char *const at[4] = {"90", "180", "270", "360"};
	for (int side = 0; side < 2; side++)
		for (int q = 0; q < 4; q++) {
			const cJSON *tr = cJSON_GetObjectItemCaseSensitive(
				manoeuvres(), side ? "turning_port" : "turning_starboard");
			double tq = cJSON_GetObjectItemCaseSensitive(
					    cJSON_GetObjectItemCaseSensitive(tr, "time_to_heading_s"),
					    at[q])->valuedouble;
			double vq = cJSON_GetObjectItemCaseSensitive(
					    cJSON_GetObjectItemCaseSensitive(tr, "speed_at_heading_kn"),
					    at[q])->valuedouble;
			dx_mmss(want, sizeof want, tq);
			snprintf(b, sizeof b, " %s, %.1f kn", want, vq);
			if (!prints_as(dump, b, 1))
				print_error("no hull mark '%s'\n", b);
			assert_true(prints_as(dump, b, 1));
		}
	/* Part 8: every engine order's stop */
	const cJSON *o;
	int orders = 0;
	cJSON_ArrayForEach(o, cJSON_GetObjectItemCaseSensitive(manoeuvres(), "stopping")) {
		const cJSON *hr = cJSON_GetObjectItemCaseSensitive(o, "head_reach_m");
		const cJSON *trr = cJSON_GetObjectItemCaseSensitive(o, "track_reach_m");
		const cJSON *sp = cJSON_GetObjectItemCaseSensitive(o, "approach_speed_kn");
		const cJSON *ts = cJSON_GetObjectItemCaseSensitive(o, "time_to_stop_s");
		dx_num(want, sizeof want, hr->valuedouble / WH_CABLE_M, 1);
		snprintf(b, sizeof b, "%s cbl", want);
		assert_true(prints(dump, b));
		dx_num(want, sizeof want, trr->valuedouble / WH_CABLE_M, 1);
		snprintf(b, sizeof b, "%s cbl", want);
		assert_true(prints(dump, b));
		dx_num(want, sizeof want, sp->valuedouble, 1);
		snprintf(b, sizeof b, "%s kn", want);
		assert_true(prints(dump, b));
		dx_mmss(b, sizeof b, ts->valuedouble);
		assert_true(prints(dump, b));
		orders++;
	}
	assert_true(orders >= 3);
	free(dump);
	dl_doc_free(&doc);
	doc_template_free(t);
	wh_diag_free(&d);
}

/* The pilot card's steady turning diameter is results.json's, both sides
 * averaged, in ship lengths. */
static void test_card_agrees(void **state)
{
	wh_diag d;
	wh_diag_init(&d);
	doc_template *t = doc_template_load("templates/pilot-card-imo.yaml", "pilot_card",
					    doc_card_blocks, 2, &d);
	assert_non_null(t);
	doc_source src;
	app_doc_source(&sim, 0, &src);
	doc_card_src cs = {ship, &src, NULL, NULL};
	dl_doc doc;
	dl_doc_init(&doc, 0);
	assert_int_equal(doc_pilot_card(&doc, t, &cs, 0, 0, &d), 0);
	char *dump = dl_dump(&doc);
	double sd = 0.5 * (json_fig("turning_starboard", "steady_diameter_m") +
			   json_fig("turning_port", "steady_diameter_m"));
	char b[64];
	dx_num(b, sizeof b, sd / ship->lpp_m, 2);
	assert_true(prints(dump, b));
	free(dump);
	dl_doc_free(&doc);
	app_doc_source_free(&src);
	doc_template_free(t);
	wh_diag_free(&d);
}

/* Read back: `assess -r` rates and `poster -r` prints what results.json
 * says, from the same Figures. */
static void test_read_back_agrees(void **state)
{
	char dir[] = "build/test_xcg.XXXXXX";
	assert_non_null(mkdtemp(dir));
	wh_diag d;
	wh_diag_init(&d);
	wh_out o;
	wh_out_init(&o, dir, WH_OUT_WHOLE);
	assert_int_equal(app_queue_simulation(&sim, dir, &o, &d), 0);
	assert_int_equal(wh_out_commit(&o, &d), 0);
	wh_out_abort(&o);
	char file[64];
	snprintf(file, sizeof file, "%s/results.json", dir);
	app_sim back;
	assert_int_equal(app_read_back(ship, file, 0, &back), 0);
	/* the read-back Figures are results.json's numbers */
	const meas_run_fig *ts = meas_figures_find(&back.figs[0], "turning_starboard");
	assert_non_null(ts);
	assert_true(ts->turn.advance_m == json_fig("turning_starboard", "advance_m"));
	assert_non_null(ts->run.traj); /* with the CSV's track to draw */
	/* and rate as the fresh ones do */
	crit_ship s;
	crit_result a, b;
	app_assess(&sim, 0, CRIT_SIDES_BOTH, &s, &a);
	app_assess(&back, 0, CRIT_SIDES_BOTH, &s, &b);
	for (int i = 0; i < a.n_rows; i++)
		assert_true(a.rows[i].value == b.rows[i].value ||
			    (isnan(a.rows[i].value) && isnan(b.rows[i].value)));
	/* `assess -r` prints results.json's advance */
	char *text = NULL;
	size_t n = 0;
	FILE *f = open_memstream(&text, &n);
	fprintf(f, "%.2f m", 0.5 * (json_fig("turning_starboard", "advance_m") +
				   json_fig("turning_port", "advance_m")));
	fclose(f);
	crit_ship s2;
	crit_result r;
	app_assess(&back, 0, CRIT_SIDES_BOTH, &s2, &r);
	char *out = NULL;
	size_t on = 0;
	FILE *g = open_memstream(&out, &on);
	app_assessment_text(g, "read back", &s2, &r);
	fclose(g);
	assert_non_null(strstr(out, text));
	free(out), free(text);
	app_sim_free(&back);
	wh_diag_free(&d);
	char rm[128];
	snprintf(rm, sizeof rm, "rm -rf '%s'", dir);
	assert_int_equal(system(rm), 0);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_figures_of_midships),
		cmocka_unit_test(test_results_json_is_the_figures),
		cmocka_unit_test(test_assessment_agrees),
		cmocka_unit_test(test_poster_agrees),
		cmocka_unit_test(test_card_agrees),
		cmocka_unit_test(test_read_back_agrees),
	};
	return cmocka_run_group_tests(tests, setup, teardown);
}
