/*
 * test_form.c - unit tests of trials/form.c: the Appendix 5 form loader.
 *
 * The bundled sample (samples/abs-vlcc-form.yaml; the tests run from the
 * repository root) must load with the Guide's Appendix 1 Table 11 and
 * Table 1 values, in SI, ship lengths and degrees.  A small form written
 * here in memory (`base`, every line numbered in its comment) is loaded as
 * is, and then with one edit at a time, each of which must be refused with
 * an exact "t.yaml:line:col: message".  The broader catalogue of broken
 * forms is tests/bad-form/, run through the command line.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "edit.h"
#include "trials/trials.h"

#define SAMPLE "samples/abs-vlcc-form.yaml"

/* A small, valid surveyor's form.  Line numbers are in the comments. */
static const char base[] =
	"form: surveyor\n"                                            /*  1 */
	"surveyor: A. Surveyor\n"                                     /*  2 */
	"trial_date: 2026-06-01\n"                                    /*  3 */
	"ship:\n"                                                     /*  4 */
	"  name: TEST SHIP\n"                                         /*  5 */
	"  type: cargo\n"                                             /*  6 */
	"  lpp: 100\n"                                                /*  7 */
	"  breadth: 16\n"                                             /*  8 */
	"  draft: 6\n"                                                /*  9 */
	"  block_coefficient: 0.7\n"                                  /* 10 */
	"  displacement: 7000\n"                                      /* 11 */
	"  approach_speed: 14\n"                                      /* 12 */
	"turning: {tactical_diameter: 3.1, advance: 2.9}\n"           /* 13 */
	"zigzag_10:\n"                                                /* 14 */
	"  first_overshoot: {port: 8, starboard: 9}\n"                /* 15 */
	"  second_overshoot: 20\n"                                    /* 16 */
	"  distance_to_10_deg: 1.4\n"                                 /* 17 */
	"zigzag_20: {first_overshoot: 14}\n"                          /* 18 */
	"pullout: {result: stable}\n"                                 /* 19 */
	"stopping: {head_reach: 5.1, track_reach: 6.2}\n";            /* 20 */

/* ---- helpers ----------------------------------------------------------- */

/* A copy of base with one edit. */
static char *edited(const char *from, const char *to)
{
	return replaced(base, from, to);
}

static trl_form *load(const char *text, wh_diag *d)
{
	wh_diag_init(d);
	return trl_form_load_text("t.yaml", text, strlen(text), d);
}

/* The edit must be refused, with `msg` among the messages. */
static void refused(const char *from, const char *to, const char *msg)
{
	char *t = edited(from, to);
	wh_diag d;
	trl_form *f = load(t, &d);
	if (f || !strstr(text_of(&d), msg))
		print_error("edit '%s' -> '%s'\nwanted: %s\ngot:\n%s", from, to,
			    msg, text_of(&d));
	assert_null(f);
	assert_non_null(strstr(text_of(&d), msg));
	wh_diag_free(&d);
	free(t);
}

/* The edit must load without errors; the form is returned. */
static trl_form *accepted(const char *from, const char *to, wh_diag *d)
{
	char *t = edited(from, to);
	trl_form *f = load(t, d);
	if (!f)
		print_error("edit '%s' -> '%s' refused:\n%s", from, to,
			    text_of(d));
	assert_non_null(f);
	assert_int_equal(d->errors, 0);
	free(t);
	return f;
}

static int near(double a, double b)
{
	return fabs(a - b) <= 1e-12 * fabs(b);
}

/* Both sides of a pair equal x. */
static int both(const double v[2], double x)
{
	return near(v[TRL_PORT], x) && near(v[TRL_STBD], x);
}

/* ---- the sample -------------------------------------------------------- */

static void test_sample_ship(void **state)
{
	wh_diag d;
	wh_diag_init(&d);
	trl_form *f = trl_form_load(SAMPLE, &d);
	if (!f)
		print_error("%s", text_of(&d));
	assert_non_null(f);
	assert_int_equal(d.errors, 0);
	assert_int_equal(d.warnings, 0);
	assert_string_equal(f->path, SAMPLE);
	assert_int_equal(f->by_shipyard, 0);
	assert_string_equal(f->surveyor, "A. Surveyor");
	assert_string_equal(f->shipyard, "");
	assert_string_equal(f->trial_date, "2026-06-01");
	assert_non_null(strstr(f->signature, "A. Surveyor"));
	assert_string_equal(f->ship_name, "ABS SAMPLE VLCC");
	assert_string_equal(f->ship_type, "vlcc");
	assert_true(near(f->lpp_m, 349.8));                 /* Table 1 */
	assert_true(near(f->breadth_m, 58.3));
	assert_true(near(f->draft_m, 19.4));
	assert_true(near(f->cb, 0.875));
	assert_true(near(f->displacement_kg, 355600e3));
	assert_true(near(f->approach_speed_mps, 15 * WH_KN_MPS));
	assert_true(f->trim_m == 0.0);
	assert_true(near(f->rudder_area_m2, 164.8));
	assert_int_equal(f->n_rudders, 1);
	assert_int_equal(f->n_propellers, 1);
	assert_string_equal(f->engine_type, "diesel");
	assert_string_equal(f->rudder_type, "");
	assert_int_equal(f->low_powered_large, 0);
	wh_diag_free(&d);
	trl_form_free(f);
}

static void test_sample_results(void **state)
{
	wh_diag d;
	wh_diag_init(&d);
	trl_form *f = trl_form_load(SAMPLE, &d);
	assert_non_null(f);
	assert_true(both(f->td_L, 2.79));                   /* Table 11 */
	assert_true(both(f->ad_L, 2.4));
	assert_true(both(f->os10_1_deg, 11.07));
	assert_true(both(f->os10_2_deg, 32.4));
	assert_true(both(f->l10_L, 1.59));
	assert_true(both(f->os20_1_deg, 17.32));
	assert_int_equal(f->pullout_stable, 0);
	assert_true(both(f->residual_rad_s, 0.0038));       /* Table 8 */
	assert_true(near(f->hr_L, 7.64));
	assert_true(near(f->tr_L, 9.92));
	assert_true(near(f->loop_width_deg, 4.5));
	assert_string_equal(f->spiral_type, "direct");
	wh_diag_free(&d);
	trl_form_free(f);
}

/* ---- the small form ---------------------------------------------------- */

static void test_base_defaults(void **state)
{
	wh_diag d;
	trl_form *f = load(base, &d);
	if (!f)
		print_error("%s", text_of(&d));
	assert_non_null(f);
	assert_int_equal(d.errors, 0);
	assert_int_equal(d.warnings, 0);
	assert_true(both(f->td_L, 3.1)); /* one number: both sides */
	assert_true(near(f->os10_1_deg[TRL_PORT], 8.0));
	assert_true(near(f->os10_1_deg[TRL_STBD], 9.0));
	assert_true(both(f->os10_2_deg, 20.0));
	assert_int_equal(f->pullout_stable, 1);
	assert_true(isnan(f->trim_m) && isnan(f->rudder_area_m2));
	assert_true(isnan(f->residual_rad_s[TRL_PORT]) &&
		    isnan(f->residual_rad_s[TRL_STBD]));
	assert_true(isnan(f->loop_width_deg));
	assert_string_equal(f->spiral_type, "");
	assert_string_equal(f->signature, "");
	assert_string_equal(f->engine_type, "");
	assert_int_equal(f->n_rudders, 0);
	assert_int_equal(f->n_propellers, 0);
	assert_int_equal(f->low_powered_large, 0);
	wh_diag_free(&d);
	trl_form_free(f);
}

static void test_shipyard_form(void **state)
{
	wh_diag d;
	trl_form *f = accepted("form: surveyor\nsurveyor: A. Surveyor\n",
			       "form: shipyard\nshipyard: 'Yard & Co'\n"
			       "representative: B. Builder\n", &d);
	assert_int_equal(f->by_shipyard, 1);
	assert_string_equal(f->shipyard, "Yard & Co");
	assert_string_equal(f->representative, "B. Builder");
	assert_string_equal(f->surveyor, "");
	wh_diag_free(&d);
	trl_form_free(f);
}

static void test_units_and_flags(void **state)
{
	wh_diag d;
	trl_form *f = accepted("  approach_speed: 14\n",
			       "  approach_speed: 7.2 m/s\n"
			       "  low_powered_large: true\n  trim: -1.5 ft\n",
			       &d);
	assert_true(f->approach_speed_mps == 7.2);
	assert_int_equal(f->low_powered_large, 1);
	assert_true(near(f->trim_m, -1.5 * 0.3048));
	wh_diag_free(&d);
	trl_form_free(f);
	f = accepted("  second_overshoot: 20\n",
		     "  second_overshoot: {port: 0.35 rad, starboard: 20}\n",
		     &d);
	assert_true(near(f->os10_2_deg[TRL_PORT], 0.35 * 180 / WH_PI));
	wh_diag_free(&d);
	trl_form_free(f);
	f = accepted("trial_date: 2026-06-01", "trial_date: 2024-02-29", &d);
	assert_string_equal(f->trial_date, "2024-02-29"); /* a leap year */
	wh_diag_free(&d);
	trl_form_free(f);
}

static void test_pullout_spiral_warnings(void **state)
{
	wh_diag d;
	trl_form *f = accepted("{result: stable}", "{result: unstable}", &d);
	assert_int_equal(d.warnings, 1);
	assert_non_null(strstr(text_of(&d), "t.yaml:19:19: warning: "
			       "pullout.result is unstable, but no spiral is "
			       "reported"));
	wh_diag_free(&d);
	trl_form_free(f);
	f = accepted("", "spiral: {loop_width: 2, type: inverse}\n", &d);
	assert_int_equal(d.warnings, 1);
	assert_non_null(strstr(text_of(&d), "t.yaml:21:22: warning: "
			       "spiral.loop_width is 2 deg, but pullout.result "
			       "is stable"));
	assert_string_equal(f->spiral_type, "inverse");
	wh_diag_free(&d);
	trl_form_free(f);
}

/* ---- refusals with exact positions ------------------------------------- */

static void test_refused_results(void **state)
{
	refused("{port: 8,", "{port: -3,",
		"t.yaml:15:27: zigzag_10.first_overshoot.port must be >= 0 "
		"and < 90 deg (got -3)");
	refused("tactical_diameter: 3.1", "tactical_diameter: 310 m",
		"t.yaml:13:30: turning.tactical_diameter: values in ship "
		"lengths are pure numbers (got '310 m')");
	refused("tactical_diameter: 3.1", "tactical_diameter: 25",
		"t.yaml:13:30: turning.tactical_diameter must be > 0 and < 20 "
		"ship lengths (got 25)");
	refused("{port: 8, starboard: 9}", "{port: 8}",
		"t.yaml:15:20: zigzag_10.first_overshoot.starboard is "
		"required");
	refused("  second_overshoot: 20\n", "  second_overshoot: [20, 21]\n",
		"t.yaml:16:21: zigzag_10.second_overshoot must be a number or "
		"a mapping {port: ..., starboard: ...} (got a sequence)");
	refused("head_reach: 5.1", "head_reach: 7",
		"t.yaml:20:24: stopping.head_reach must be <= track_reach = "
		"6.2");
	refused("{result: stable}", "{result: stabel}",
		"t.yaml:19:19: pullout.result must be one of unstable or "
		"stable (got 'stabel'; did you mean 'stable'?)");
}

static void test_refused_people_and_date(void **state)
{
	refused("surveyor: A. Surveyor\n", "",
		"t.yaml:1:7: surveyor is required when form is surveyor");
	refused("", "shipyard: Yard\n",
		"t.yaml:21:1: shipyard belongs to form: shipyard, and this is "
		"form: surveyor");
	refused("2026-06-01", "2026-02-30",
		"t.yaml:3:13: trial_date must be a real date: 2026-02 has 28 "
		"days (got '2026-02-30')");
	refused("2026-06-01", "2026-13-01",
		"t.yaml:3:13: trial_date must be a real date: there is no "
		"month 13 (got '2026-13-01')");
	refused("2026-06-01", "1 June 2026",
		"t.yaml:3:13: trial_date must be a date written YYYY-MM-DD "
		"(got '1 June 2026')");
}

static void test_refused_ship_and_structure(void **state)
{
	refused("  draft: 6\n", "  darft: 6\n",
		"t.yaml:9:3: unknown key 'darft' in ship (did you mean "
		"'draft'?)");
	refused("  draft: 6\n", "  darft: 6\n",
		"t.yaml:5:3: ship.draft is required");
	refused("  lpp: 100\n", "  lpp: 100\n  lpp: 101\n",
		"t.yaml:8:3: duplicate key 'lpp' in ship (first at line 7)");
	refused("  breadth: 16\n", "  breadth: 120\n",
		"t.yaml:8:12: ship.breadth must be < lpp = 100 m (got 120)");
	refused("  type: cargo\n", "  type: tanker\n",
		"t.yaml:6:9: ship.type must be one of cargo, "
		"passenger_car_ferry, gas_carrier, product_tanker or vlcc "
		"(got 'tanker')");
	refused("stopping: {head_reach: 5.1, track_reach: 6.2}\n", "",
		"t.yaml:1:1: stopping is required");
	refused("zigzag_20: {first_overshoot: 14}",
		"zigzag_20: {first_overshoot: 14, second_overshoot: 20}",
		"t.yaml:18:34: unknown key 'second_overshoot' in zigzag_20");
}

static void test_refused_document(void **state)
{
	wh_diag d;
	assert_null(load("", &d));
	assert_non_null(strstr(text_of(&d), "t.yaml:1:1: the file is empty: "
			       "a form file needs form, trial_date, ship"));
	wh_diag_free(&d);
	assert_null(load("- 1\n", &d));
	assert_non_null(strstr(text_of(&d), "t.yaml:1:1: a form file must be "
			       "a mapping of sections"));
	wh_diag_free(&d);
	char *t = edited("", "---\nform: shipyard\n");
	assert_null(load(t, &d));
	assert_non_null(strstr(text_of(&d), "t.yaml:22:1: a form file holds "
			       "one YAML document"));
	wh_diag_free(&d);
	free(t);
	wh_diag_init(&d);
	assert_null(trl_form_load("/nonexistent/form.yaml", &d));
	assert_string_equal(text_of(&d), "cannot read '/nonexistent/form.yaml'"
			    ": No such file or directory\n");
	wh_diag_free(&d);
}

static void test_all_errors_collected(void **state)
{
	wh_diag d;
	char *t = edited("  lpp: 100\n", "  lpp: -1\n");
	char *u = malloc(strlen(t) + 64);
	assert_non_null(u);
	strcpy(u, t);
	strcat(u, "spiral: {loop_width: 120}\n");
	assert_null(load(u, &d));
	assert_int_equal(d.errors, 3); /* lpp, loop_width, spiral.type */
	assert_non_null(strstr(text_of(&d), "t.yaml:7:8: ship.lpp must be "
			       "> 0"));
	assert_non_null(strstr(text_of(&d), "t.yaml:21:22: spiral.loop_width "
			       "must be >= 0 and < 90 deg (got 120)"));
	assert_non_null(strstr(text_of(&d), "t.yaml:21:9: spiral.type is "
			       "required"));
	wh_diag_free(&d);
	free(u);
	free(t);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_sample_ship),
		cmocka_unit_test(test_sample_results),
		cmocka_unit_test(test_base_defaults),
		cmocka_unit_test(test_shipyard_form),
		cmocka_unit_test(test_units_and_flags),
		cmocka_unit_test(test_pullout_spiral_warnings),
		cmocka_unit_test(test_refused_results),
		cmocka_unit_test(test_refused_people_and_date),
		cmocka_unit_test(test_refused_ship_and_structure),
		cmocka_unit_test(test_refused_document),
		cmocka_unit_test(test_all_errors_collected),
	};
	return cmocka_run_group_tests_name("form", tests, NULL, NULL);
}
