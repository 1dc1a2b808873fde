/*
 * test_vessel.c - unit tests of vessel/: the loader and its checks.
 *
 * Two kinds of input.  The bundled sample (samples/abs-vlcc.yaml; the tests
 * run from the repository root) must load with the Guide's values in SI.
 * A small vessel written here in memory (`base`, every line numbered in its
 * comment) is loaded as is, and then with one edit at a time, each of which
 * must be refused with an exact "t.yaml:line:col: message".  The broader
 * catalogue of broken files is tests/bad/, run through the command line.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include "edit.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vessel/vessel.h"

#define SAMPLE "samples/abs-vlcc.yaml"

/* The line of the sample that holds `needle` (1-based), so that adding a
 * key to the sample does not move the tests' expectations. */
static int sample_line(const char *needle)
{
	FILE *f = fopen(SAMPLE, "r");
	char line[512];
	int n = 0, at = 0;
	while (f && !at && fgets(line, sizeof line, f)) {
		n++;
		if (strstr(line, needle))
			at = n;
	}
	if (f)
		fclose(f);
	return at;
}

/* A small, valid vessel.  Line numbers are in the comments. */
static const char base[] =
	"vessel: {name: TEST SHIP, type: cargo}\n"                   /*  1 */
	"particulars:\n"                                              /*  2 */
	"  lpp: 100\n"                                                /*  3 */
	"  breadth: 16\n"                                             /*  4 */
	"  design_draft: 6\n"                                         /*  5 */
	"  block_coefficient: 0.7\n"                                  /*  6 */
	"  displacement: 7000\n"                                      /*  7 */
	"  k_zz: 25\n"                                                /*  8 */
	"  bow_profile_area: 10\n"                                    /*  9 */
	"  stern_type: open\n"                                        /* 10 */
	"rudder: {area: 12, chord: 3, span: 4, max_angle: 35, rate: 2.3}\n"
	"engine:\n"                                                   /* 12 */
	"  type: diesel\n"                                            /* 13 */
	"  mcr_rpm: 120\n"                                            /* 14 */
	"  ncr_rpm: 110\n"                                            /* 15 */
	"  reverse_rpm: 80\n"                                         /* 16 */
	"  time_to_stop: 300\n"                                       /* 17 */
	"  time_to_full_reverse: 100\n"                               /* 18 */
	"engine_orders:\n"                                            /* 19 */
	"  - {name: full, rpm: 110, speed_loaded: 14}\n"              /* 20 */
	"  - {name: astern, rpm: -80, speed_loaded: -6}\n"            /* 21 */
	"conditions:\n"                                               /* 22 */
	"  - name: full load\n"                                       /* 23 */
	"    draft_fwd: 6\n"                                          /* 24 */
	"    draft_aft: 6\n"                                          /* 25 */
	"    displacement: 7000\n"                                    /* 26 */
	"    test_speed: 14\n"                                        /* 27 */
	"    coefficients: {Yv: -0.01, Nr: -0.003}\n"                 /* 28 */
	"    thrust_resistance:\n"                                    /* 29 */
	"      - {eta_min: 0, a: -0.001, b: -0.0006, c: 0.0015}\n"    /* 30 */
	"      - {a: -0.0017, b: -0.0006, c: -0.0008}\n";             /* 31 */

/* A second condition that can be appended to base. */
static const char ballast[] =
	"  - name: ballast\n"                                         /* 32 */
	"    draft_fwd: 3\n"                                          /* 33 */
	"    draft_aft: 4.5\n"                                        /* 34 */
	"    displacement: 4000\n"                                    /* 35 */
	"    test_speed: 15\n"                                        /* 36 */
	"    coefficients: {Yv: -0.012}\n"                            /* 37 */
	"    thrust_resistance: [{a: -0.001, b: 0, c: 0.001}]\n";     /* 38 */

/* ---- helpers ----------------------------------------------------------- */

/* base with one edit. */
static char *edited(const char *from, const char *to)
{
	return replaced(base, from, to);
}

static vsl_vessel *load(const char *text, wh_diag *d)
{
	wh_diag_init(d);
	return vsl_load_text("t.yaml", text, strlen(text), d);
}

/* The edit must be refused, with `msg` among the messages. */
static void refused(const char *from, const char *to, const char *msg)
{
	char *t = edited(from, to);
	wh_diag d;
	vsl_vessel *v = load(t, &d);
	if (v || !strstr(text_of(&d), msg))
		print_error("edit '%s' -> '%s'\nwanted: %s\ngot:\n%s", from, to,
			    msg, text_of(&d));
	assert_null(v);
	assert_non_null(strstr(text_of(&d), msg));
	assert_true(d.errors > 0);
	wh_diag_free(&d);
	free(t);
}

/* The edit must load without errors; the vessel is returned. */
static vsl_vessel *accepted(const char *from, const char *to, wh_diag *d)
{
	char *t = edited(from, to);
	vsl_vessel *v = load(t, d);
	if (!v)
		print_error("edit '%s' -> '%s' refused:\n%s", from, to,
			    text_of(d));
	assert_non_null(v);
	assert_int_equal(d->errors, 0);
	free(t);
	return v;
}

static int near(double a, double b)
{
	return fabs(a - b) <= 1e-9 * fabs(b) + 1e-15;
}

/* ---- the sample -------------------------------------------------------- */

static void test_sample_values(void **state)
{
	wh_diag d;
	wh_diag_init(&d);
	vsl_vessel *v = vsl_load(SAMPLE, &d);
	if (!v)
		print_error("%s", text_of(&d));
	assert_non_null(v);
	assert_int_equal(d.errors, 0);
	assert_int_equal(d.warnings, 0);
	assert_string_equal(v->path, SAMPLE);
	assert_string_equal(v->name, "ABS SAMPLE VLCC");
	assert_string_equal(v->call_sign, "ABSV1");
	assert_string_equal(v->imo_number, "9999993");
	assert_int_equal(v->type, VSL_SHIP_VLCC);
	assert_true(near(v->lpp_m, 349.8));
	assert_true(near(v->loa_m, 364.0));
	assert_true(near(v->breadth_m, 58.3));
	assert_true(near(v->design_draft_m, 19.4));
	assert_true(near(v->cb, 0.875));
	assert_true(near(v->displacement_kg, 355600e3));
	assert_true(v->x_cg_m == 0.0);
	assert_true(near(v->k_zz_m, 87.45));
	assert_true(near(v->bow_profile_area_m2, 8.0));
	assert_int_equal(v->stern, VSL_STERN_CLOSED);
	assert_string_equal(v->rudder.type, "semi-balanced");
	assert_int_equal(v->rudder.count, 1);
	assert_true(near(v->rudder.area_m2, 164.8));
	assert_true(near(v->rudder.chord_m, 10.8));
	assert_true(near(v->rudder.span_m, 15.2));
	assert_true(near(v->rudder.max_angle_rad, 35 * WH_PI / 180));
	assert_true(near(v->rudder.rate_rad_s, 0.04));
	assert_int_equal(v->propellers.count, 1);
	assert_int_equal(v->propellers.controllable_pitch, 0);
	assert_int_equal(v->propellers.right_handed, 1);
	wh_diag_free(&d);
	vsl_free(v);
}

static void test_sample_engine(void **state)
{
	wh_diag d;
	wh_diag_init(&d);
	vsl_vessel *v = vsl_load(SAMPLE, &d);
	assert_non_null(v);
	assert_int_equal(v->engine.type, VSL_ENGINE_DIESEL);
	assert_true(v->engine.mcr_rpm == 93 && v->engine.ncr_rpm == 87);
	assert_true(v->engine.reverse_rpm == 65);
	assert_true(v->engine.mcr_power_w == 27000e3);
	assert_true(v->engine.time_to_stop_s == 420.0);       /* 7 min */
	assert_true(v->engine.time_to_full_reverse_s == 120.0); /* 2 min */
	assert_true(v->engine.camshaft_reversal_s == 10.0);
	assert_true(v->engine.reaction_delay_s == 10.0);
	assert_int_equal(v->n_orders, 9);
	for (int i = 1; i < v->n_orders; i++) /* V5 */
		assert_true(v->orders[i - 1].rpm >= v->orders[i].rpm);
	assert_string_equal(v->orders[0].name, "full sea");
	assert_true(near(v->orders[0].speed_loaded_mps, 15 * WH_KN_MPS));
	assert_true(near(v->orders[0].speed_ballast_mps, 16 * WH_KN_MPS));
	assert_true(isnan(v->orders[0].pitch));
	assert_int_equal(v->orders[0].mark.line, sample_line("{ name: full sea,"));
	assert_int_equal(v->orders[0].mark.col, 5);
	assert_string_equal(v->orders[8].name, "full astern");
	assert_true(v->orders[8].rpm == -65);
	assert_true(near(v->orders[8].speed_loaded_mps, -7.8 * WH_KN_MPS));
	assert_true(v->sim.output_interval_s == 1.0);
	assert_true(v->sim.approach_s == 60.0);
	assert_true(near(v->sim.envelope_step_rad, 5 * WH_PI / 180));
	assert_null(v->sim.spiral);
	assert_int_equal(v->sim.n_spiral, 0);
	wh_diag_free(&d);
	vsl_free(v);
}

static void test_sample_condition(void **state)
{
	wh_diag d;
	wh_diag_init(&d);
	vsl_vessel *v = vsl_load(SAMPLE, &d);
	assert_non_null(v);
	assert_int_equal(v->n_conditions, 1);
	const vsl_condition *c = &v->conditions[0];
	assert_string_equal(c->name, "full load"); /* V3 */
	assert_ptr_equal(vsl_condition_by_name(v, "full load"), c);
	assert_null(vsl_condition_by_name(v, "ballast"));
	assert_int_equal(c->speeds, VSL_SPEEDS_LOADED);
	assert_int_equal(c->trial, 0);
	assert_true(near(c->draft_fwd_m, 19.4) && near(c->draft_aft_m, 19.4));
	assert_true(near(c->displacement_kg, 355600e3));
	assert_true(near(c->test_speed_mps, 15 * 1852.0 / 3600.0));
	assert_true(near(c->k_zz_m, 87.45)); /* from the particulars */
	assert_true(c->x_cg_m == 0.0);
	assert_non_null(strstr(c->source, "Roseman 1987"));
	assert_int_equal(c->n_coefs, 36);
	assert_string_equal(c->coefs[0].name, "Xudot");
	assert_true(c->coefs[0].value == -0.00086);
	assert_int_equal(c->coefs[0].mark.line, sample_line("Xudot:"));
	assert_int_equal(c->coefs[0].mark.col, 7);
	assert_string_equal(c->coefs[27].name, "Navr");
	assert_true(c->coefs[27].value == -0.00495);
	assert_string_equal(c->coefs[35].name, "Nstareta");
	assert_int_equal(c->n_tr_sets, 4); /* V4 */
	assert_true(c->tr_sets[0].has_eta_min && c->tr_sets[0].eta_min == 2.032);
	assert_true(c->tr_sets[1].has_eta_min && c->tr_sets[1].eta_min == 0);
	assert_true(c->tr_sets[2].has_eta_min && c->tr_sets[2].eta_min == -1);
	assert_false(c->tr_sets[3].has_eta_min);
	assert_true(c->tr_sets[2].c == 0.0000004);
	assert_true(c->tr_sets[3].a == -0.001722);
	assert_true(near(vsl_order_speed_mps(&v->orders[0], c),
			 15 * WH_KN_MPS));
	wh_diag_free(&d);
	vsl_free(v);
}

/* ---- the small vessel -------------------------------------------------- */

static void test_base_defaults(void **state)
{
	wh_diag d;
	vsl_vessel *v = load(base, &d);
	if (!v)
		print_error("%s", text_of(&d));
	assert_non_null(v);
	assert_int_equal(d.errors, 0);
	assert_int_equal(d.warnings, 0);
	assert_true(isnan(v->loa_m));
	assert_string_equal(v->call_sign, "");
	assert_string_equal(v->imo_number, "");
	assert_int_equal(v->stern, VSL_STERN_OPEN);
	assert_string_equal(v->rudder.type, "");
	assert_int_equal(v->rudder.count, 1);
	assert_true(near(v->rudder.rate_rad_s, 2.3 * WH_PI / 180));
	assert_int_equal(v->propellers.count, 1);
	assert_int_equal(v->propellers.right_handed, 1);
	assert_true(v->engine.camshaft_reversal_s == 0.0);
	assert_true(v->engine.reaction_delay_s == 10.0);
	assert_true(near(v->conditions[0].test_speed_mps, 14 * WH_KN_MPS));
	assert_true(v->conditions[0].k_zz_m == 25.0);
	assert_string_equal(v->conditions[0].source, "");
	assert_true(isnan(v->orders[1].speed_ballast_mps));
	wh_diag_free(&d);
	vsl_free(v);
}

static void test_full_load_first(void **state)
{
	/* ballast written first: it must end up second */
	char *t = malloc(sizeof base + sizeof ballast);
	wh_diag d;
	assert_non_null(t);
	const char *conds = strstr(base, "  - name: full load");
	size_t head = (size_t)(conds - base);
	memcpy(t, base, head);
	strcpy(t + head, ballast);
	strcat(t, conds);
	vsl_vessel *v = load(t, &d);
	if (!v)
		print_error("%s", text_of(&d));
	assert_non_null(v);
	assert_int_equal(v->n_conditions, 2);
	assert_string_equal(v->conditions[0].name, "full load");
	assert_string_equal(v->conditions[1].name, "ballast");
	const vsl_condition *b = vsl_condition_by_name(v, "ballast");
	assert_ptr_equal(b, &v->conditions[1]);
	assert_int_equal(b->speeds, VSL_SPEEDS_BALLAST); /* by its name */
	assert_int_equal(b->n_tr_sets, 1);
	assert_false(b->tr_sets[0].has_eta_min);
	assert_true(near(b->draft_aft_m, 4.5));
	assert_int_equal(b->mark.line, 23); /* where full load was */
	wh_diag_free(&d);
	vsl_free(v);
	free(t);
}

static void test_order_speed_column(void **state)
{
	wh_diag d;
	vsl_vessel *v = accepted(
		"  - {name: full, rpm: 110, speed_loaded: 14}",
		"  - {name: full, rpm: 110, speed_loaded: 14, "
		"speed_ballast: 7.7 m/s}", &d);
	vsl_condition c = v->conditions[0];
	assert_true(near(vsl_order_speed_mps(&v->orders[0], &c),
			 14 * WH_KN_MPS));
	c.speeds = VSL_SPEEDS_BALLAST;
	assert_true(near(vsl_order_speed_mps(&v->orders[0], &c), 7.7));
	assert_true(isnan(vsl_order_speed_mps(&v->orders[1], &c)));
	wh_diag_free(&d);
	vsl_free(v);
}

static void test_order_stop_times(void **state)
{
	/* not given: NAN, the simulation derives them from the engine */
	wh_diag d;
	vsl_vessel *v = load(base, &d);
	assert_non_null(v);
	for (int i = 0; i < v->n_orders; i++) {
		assert_true(isnan(v->orders[i].time_to_stop_s));
		assert_true(isnan(v->orders[i].time_to_full_reverse_s));
	}
	wh_diag_free(&d);
	vsl_free(v);
	v = accepted("  - {name: full, rpm: 110, speed_loaded: 14}",
		     "  - {name: full, rpm: 110, speed_loaded: 14, "
		     "time_to_stop: 2 min, time_to_full_reverse: 90}", &d);
	assert_true(v->orders[0].time_to_stop_s == 120.0);
	assert_true(v->orders[0].time_to_full_reverse_s == 90.0);
	assert_true(isnan(v->orders[1].time_to_stop_s));
	wh_diag_free(&d);
	vsl_free(v);
	/* the time to stop may be the reaction delay itself */
	v = accepted("  - {name: full, rpm: 110, speed_loaded: 14}",
		     "  - {name: full, rpm: 110, speed_loaded: 14, "
		     "time_to_stop: 10 s}", &d);
	assert_true(v->orders[0].time_to_stop_s == 10.0);
	wh_diag_free(&d);
	vsl_free(v);
	refused("speed_loaded: 14}", "speed_loaded: 14, time_to_stop: 5}",
		"t.yaml:20:60: engine_orders[0].time_to_stop must be >= "
		"engine.reaction_delay = 10 s (got 5)");
	refused("speed_loaded: 14}", "speed_loaded: 14, time_to_stop: -5}",
		"t.yaml:20:60: engine_orders[0].time_to_stop must be >= 0 "
		"(got -5)");
	refused("speed_loaded: 14}", "speed_loaded: 14, "
		"time_to_full_reverse: 1 kn}",
		"t.yaml:20:68: engine_orders[0].time_to_full_reverse: 'kn' is "
		"for a speed, not a time");
	refused("speed_loaded: -6}", "speed_loaded: -6, time_to_stop: 60}",
		"t.yaml:21:62: engine_orders[1].time_to_stop is only for an "
		"ahead order: the crash stops start from those (rpm -80)");
	refused("speed_loaded: -6}", "speed_loaded: -6, "
		"time_to_full_reverse: 60}",
		"t.yaml:21:70: engine_orders[1].time_to_full_reverse is only for "
		"an ahead order: the crash stops start from those (rpm -80)");
}

static void test_units_in_file(void **state)
{
	wh_diag d;
	vsl_vessel *v = accepted("  lpp: 100\n", "  lpp: 328.084 ft\n", &d);
	assert_true(fabs(v->lpp_m - 100.0) < 1e-3);
	wh_diag_free(&d);
	vsl_free(v);
	v = accepted("max_angle: 35, rate: 2.3}",
		     "max_angle: 0.6 rad, rate: 0.04 rad/s}", &d);
	assert_true(v->rudder.max_angle_rad == 0.6);
	assert_true(v->rudder.rate_rad_s == 0.04);
	wh_diag_free(&d);
	vsl_free(v);
	v = accepted("  time_to_stop: 300\n", "  time_to_stop: 5 min\n"
		     "  mcr_power: 9.5 MW\n", &d);
	assert_true(v->engine.time_to_stop_s == 300.0);
	assert_true(v->engine.mcr_power_w == 9.5e6);
	wh_diag_free(&d);
	vsl_free(v);
}

static void test_simulation_section(void **state)
{
	wh_diag d;
	vsl_vessel *v = accepted("", "simulation:\n"
				 "  output_interval: 0.5 s\n"
				 "  approach: 2 min\n"
				 "  envelope_step: 2.5\n"
				 "  spiral:\n"
				 "    - {time: 0, rudder: 15}\n"
				 "    - {time: 10 min, rudder: -2.25 deg}\n", &d);
	assert_true(v->sim.output_interval_s == 0.5);
	assert_true(v->sim.approach_s == 120.0);
	assert_true(near(v->sim.envelope_step_rad, 2.5 * WH_PI / 180));
	assert_int_equal(v->sim.n_spiral, 2);
	assert_true(v->sim.spiral[1].t_s == 600.0);
	assert_true(near(v->sim.spiral[1].helm_rad, -2.25 * WH_PI / 180));
	wh_diag_free(&d);
	vsl_free(v);
}

static void test_controllable_pitch(void **state)
{
	/* a CPP runs astern at positive rpm with negative pitch */
	wh_diag d;
	char *t = edited("  - {name: astern, rpm: -80, speed_loaded: -6}",
			 "  - {name: astern, rpm: 110, pitch: -0.7, "
			 "speed_loaded: -6}\n"
			 "propellers: {count: 2, pitch: controllable, "
			 "turning: left}");
	vsl_vessel *v = load(t, &d);
	if (!v)
		print_error("%s", text_of(&d));
	assert_non_null(v);
	assert_int_equal(v->propellers.count, 2);
	assert_int_equal(v->propellers.controllable_pitch, 1);
	assert_int_equal(v->propellers.right_handed, 0);
	assert_true(v->orders[1].pitch == -0.7);
	wh_diag_free(&d);
	vsl_free(v);
	free(t);
	refused("  - {name: astern, rpm: -80, speed_loaded: -6}",
		"  - {name: astern, rpm: 110, pitch: 0.7, speed_loaded: -6}\n"
		"propellers: {pitch: controllable}",
		"t.yaml:21:56: engine_orders[1].speed_loaded must be > 0: "
		"rpm 110 at pitch 0.7 is ahead (got -6)");
}

static void test_aliases(void **state)
{
	wh_diag d;
	vsl_vessel *v = accepted("  displacement: 7000\n",
				 "  displacement: &disp 7000\n", &d);
	wh_diag_free(&d);
	vsl_free(v);
	/* the condition's displacement refers to the particulars' one */
	char *t = edited("  displacement: 7000\n",
			 "  displacement: &disp 7100\n");
	char *u = replaced(t, "    displacement: 7000",
			   "    displacement: *disp");
	v = load(u, &d);
	if (!v)
		print_error("%s", text_of(&d));
	assert_non_null(v);
	assert_true(near(v->conditions[0].displacement_kg, 7100e3));
	wh_diag_free(&d);
	vsl_free(v);
	free(u);
	free(t);
}

static void test_displacement_warning(void **state)
{
	/* rho Cb L B T = 1.025 * 0.7 * 100 * 16 * 6 = 6888 t; 8000 is 16 % */
	wh_diag d;
	vsl_vessel *v = accepted("  displacement: 7000\n",
				 "  displacement: 8000\n", &d);
	assert_int_equal(d.warnings, 1);
	assert_non_null(strstr(text_of(&d), "t.yaml:7:17: warning: "
			       "particulars.displacement 8000 t is +16 % off "
			       "rho Cb L B T = 6888 t"));
	wh_diag_free(&d);
	vsl_free(v);
	v = accepted("  displacement: 7000\n", "  displacement: 7500\n", &d);
	assert_int_equal(d.warnings, 0); /* 8.9 %: within 10 % */
	wh_diag_free(&d);
	vsl_free(v);
}

/* ---- refusals with exact positions ------------------------------------- */

/* What the documents print (all illustrative in the sample), in SI. */
static void test_sample_documents(void **state)
{
	wh_diag d;
	wh_diag_init(&d);
	vsl_vessel *v = vsl_load(SAMPLE, &d);
	assert_non_null(v);
	assert_string_equal(v->doc.flag, "Liberia");
	assert_string_equal(v->doc.original_name, "ABS SAMPLE VLCC");
	assert_int_equal(v->doc.year_built, 1987);
	assert_true(v->doc.gross_tonnage == 150000);
	assert_true(v->doc.net_tonnage == 100000);
	assert_true(near(v->doc.deadweight_kg, 320000e3));
	assert_true(v->doc.air_draft_m == 45);
	assert_int_equal(v->doc.bulbous_bow, 1);
	assert_true(v->rudder.hard_over_one_unit_s == 56);
	assert_true(v->rudder.hard_over_two_units_s == 28);
	assert_true(near(v->rudder.min_speed_course_mps, 4 * WH_KN_MPS));
	assert_string_equal(v->engine.maker, "ILLUSTRATIVE DIESEL WORKS");
	assert_true(v->engine.critical_rpm_lo == 50);
	assert_true(v->engine.critical_rpm_hi == 58);
	assert_true(v->engine.minimum_rpm == 25);
	assert_true(v->engine.time_limit_astern_s == 1800);
	assert_true(v->engine.time_limit_min_rpm_s == 3600);
	assert_true(v->doc.parallel_body_m == 190);
	assert_true(v->engine.ahead_to_astern_s == 540);
	assert_true(v->engine.stop_to_astern_s == 130);
	assert_true(v->engine.astern_power_pct == 70);
	assert_int_equal(v->engine.max_consecutive_starts, 12);
	assert_true(v->shackle_m == 27.5);
	assert_int_equal(v->n_anchors, 2);
	assert_int_equal(v->anchors[0].position, VSL_ANCHOR_PORT);
	assert_int_equal(v->anchors[1].position, VSL_ANCHOR_STBD);
	for (int i = 0; i < 2; i++) {
		assert_int_equal(v->anchors[i].shackles, 13);
		assert_true(v->anchors[i].heaving_rate_s == 180);
	}
	assert_int_equal(v->anchors[0].mark.line, sample_line("{ position: port,"));
	assert_int_equal(v->anchors[0].mark.col, 5);
	assert_int_equal(v->n_thrusters, 1);
	const vsl_thruster *t = &v->thrusters[0];
	assert_string_equal(t->name, "bow thruster");
	assert_int_equal(t->bow, 1);
	assert_true(t->x_m == 160 && near(t->power_w, 2000e3));
	assert_true(isnan(t->time_to_full_s) && isnan(t->time_to_reverse_s));
	assert_true(isnan(t->turning_rate_zero_speed_rad_s));
	assert_true(isnan(t->max_effective_speed_mps));
	assert_int_equal(v->bridge.given, 1);
	assert_true(v->bridge.eye_x_m == -150);
	assert_true(v->bridge.eye_height_m == 52);
	assert_true(v->bridge.bow_x_m == 182);
	assert_int_equal(v->bridge.n_obstructions, 2);
	assert_string_equal(v->bridge.obstructions[0].name, "forecastle");
	assert_true(v->bridge.obstructions[0].x_m == 170);
	assert_true(v->bridge.obstructions[0].height_m == 31);
	assert_string_equal(v->bridge.obstructions[1].name, "crane");
	assert_true(v->bridge.obstructions[1].x_m == 100);
	assert_true(v->bridge.obstructions[1].height_m == 40);
	wh_diag_free(&d);
	vsl_free(v);
}

/* Without any of the document keys: NAN / 0 / "" / -1 (vessel.h). */
static void test_document_defaults(void **state)
{
	wh_diag d;
	vsl_vessel *v = load(base, &d);
	assert_non_null(v);
	assert_string_equal(v->doc.flag, "");
	assert_string_equal(v->doc.original_name, "");
	assert_int_equal(v->doc.year_built, 0);
	assert_true(isnan(v->doc.gross_tonnage) && isnan(v->doc.net_tonnage));
	assert_true(isnan(v->doc.deadweight_kg) && isnan(v->doc.air_draft_m));
	assert_int_equal(v->doc.bulbous_bow, -1);
	assert_true(isnan(v->rudder.hard_over_one_unit_s));
	assert_true(isnan(v->rudder.hard_over_two_units_s));
	assert_true(isnan(v->rudder.min_speed_course_mps));
	assert_string_equal(v->engine.maker, "");
	assert_true(isnan(v->engine.critical_rpm_lo));
	assert_true(isnan(v->engine.critical_rpm_hi));
	assert_true(isnan(v->engine.minimum_rpm));
	assert_true(isnan(v->engine.time_limit_astern_s));
	assert_true(isnan(v->engine.time_limit_min_rpm_s));
	assert_true(isnan(v->doc.parallel_body_m));
	assert_true(isnan(v->engine.ahead_to_astern_s));
	assert_true(isnan(v->engine.stop_to_astern_s));
	assert_true(isnan(v->engine.astern_power_pct));
	assert_int_equal(v->engine.max_consecutive_starts, 0);
	assert_null(v->anchors);
	assert_int_equal(v->n_anchors, 0);
	assert_true(v->shackle_m == 27.5);
	assert_null(v->thrusters);
	assert_int_equal(v->n_thrusters, 0);
	assert_int_equal(v->bridge.given, 0);
	assert_true(isnan(v->bridge.eye_x_m) && isnan(v->bridge.eye_height_m));
	assert_true(v->bridge.bow_x_m == 50); /* lpp/2: base has no loa */
	assert_int_equal(v->bridge.n_obstructions, 0);
	wh_diag_free(&d);
	vsl_free(v);

	/* a bridge without bow_x takes the stem at lpp/2; units convert */
	v = accepted("", "bridge: {eye_x: -30, eye_height: 20}\n"
		     "thrusters:\n  - {name: st, position: stern, x: -45, "
		     "power: 1 MW, time_to_full_thrust: 0.5 min, "
		     "turning_rate_at_zero_speed: 0.1 rad/s}\n"
		     "shackle_length: 90 ft\n", &d);
	assert_int_equal(v->bridge.given, 1);
	assert_true(v->bridge.bow_x_m == 50);
	assert_int_equal(v->thrusters[0].bow, 0);
	assert_true(near(v->thrusters[0].power_w, 1e6));
	assert_true(v->thrusters[0].time_to_full_s == 30);
	assert_true(near(v->shackle_m, 90 * 0.3048));
	wh_diag_free(&d);
	vsl_free(v);
}

static void test_refused_documents(void **state)
{
	refused("type: cargo}", "type: cargo, year_built: 1849}",
		"t.yaml:1:52: vessel.year_built must be a whole number >= "
		"1850 and <= 2100 (got 1849)");
	refused("type: cargo}", "type: cargo, gross_tonnage: 100, "
		"net_tonnage: 120}",
		"t.yaml:1:73: vessel.net_tonnage must be <= gross_tonnage = "
		"100 (got 120)");
	refused("  stern_type: open\n", "  stern_type: open\n"
		"  deadweight: 7000\n",
		"t.yaml:11:15: particulars.deadweight must be < displacement "
		"= 7000 t (got 7000)");
	refused("  stern_type: open\n", "  stern_type: open\n"
		"  bulbous_bow: yes\n",
		"t.yaml:11:16: particulars.bulbous_bow must be true or false "
		"(got 'yes')");
	refused("rate: 2.3}", "rate: 2.3, hard_over_one_unit: 20, "
		"hard_over_two_units: 25}",
		"t.yaml:11:110: rudder.hard_over_two_units must be <= "
		"hard_over_one_unit = 20 s (got 25)");
	refused("  time_to_full_reverse: 100\n", "  time_to_full_reverse: 100\n"
		"  critical_rpm: [60, 50]\n",
		"t.yaml:19:22: engine.critical_rpm[1] must be > "
		"critical_rpm[0] = 60 (got 50)");
	refused("  time_to_full_reverse: 100\n", "  time_to_full_reverse: 100\n"
		"  critical_rpm: [60]\n",
		"t.yaml:19:17: engine.critical_rpm must be two numbers "
		"[lo, hi] in rpm (got 1)");
	refused("  time_to_full_reverse: 100\n", "  time_to_full_reverse: 100\n"
		"  critical_rpm: [60, 130]\n",
		"t.yaml:19:22: engine.critical_rpm[1] must be <= mcr_rpm = "
		"120 (got 130)");
	refused("  time_to_full_reverse: 100\n", "  time_to_full_reverse: 100\n"
		"  minimum_rpm: 115\n",
		"t.yaml:19:16: engine.minimum_rpm must be <= ncr_rpm = 110 "
		"(got 115)");
	refused("  time_to_full_reverse: 100\n", "  time_to_full_reverse: 100\n"
		"  astern_power: 70 %\n",
		"t.yaml:19:17: engine.astern_power:");
	refused("  time_to_full_reverse: 100\n", "  time_to_full_reverse: 100\n"
		"  astern_power: 151\n",
		"t.yaml:19:17: engine.astern_power must be > 0 and <= 150 "
		"percent (got 151)");
	refused("  time_to_full_reverse: 100\n", "  time_to_full_reverse: 100\n"
		"  max_consecutive_starts: 0\n",
		"t.yaml:19:27: engine.max_consecutive_starts must be a whole "
		"number >= 1 (got 0)");
	refused("", "anchors:\n  - {position: port, shackles: 10}\n"
		"  - {position: port, shackles: 12}\n",
		"t.yaml:34:16: anchors[1].position 'port' is already used by "
		"anchors[0] (line 33)");
	refused("", "anchors:\n  - {position: bow, shackles: 10}\n",
		"t.yaml:33:16: anchors[0].position must be");
	refused("", "anchors:\n  - {position: port, shackles: 10.5}\n",
		"t.yaml:33:32: anchors[0].shackles must be a whole number >= 1 "
		"(got 10.5)");
	refused("", "anchors:\n  - {position: port}\n",
		"t.yaml:33:5: anchors[0].shackles is required");
	refused("", "shackle_length: 0\n",
		"t.yaml:32:17: shackle_length must be > 0 (got 0)");
	refused("", "thrusters:\n  - {name: bt, position: bow, x: 40}\n",
		"t.yaml:33:5: thrusters[0].power is required");
	refused("", "thrusters:\n  - {name: bt, position: bow, x: 51, "
		"power: 500}\n",
		"t.yaml:33:34: thrusters[0].x must lie within +/- lpp/2 = 50 m "
		"(got 51)");
	refused("", "thrusters:\n  - {name: bt, position: bow, x: -40, "
		"power: 500}\n",
		"t.yaml:33:34: thrusters[0].x must be > 0: a bow thruster is "
		"forward of midships (got -40)");
	refused("", "thrusters:\n  - {name: bt, position: bow, x: 40, "
		"power: 500}\n  - {name: bt, position: stern, x: -40, "
		"power: 500}\n",
		"t.yaml:34:12: thrusters[1].name 'bt' is already used by "
		"thrusters[0] (line 33)");
	refused("", "bridge: {eye_x: -30}\n",
		"t.yaml:32:9: bridge.eye_height is required");
	refused("", "bridge: {eye_x: -30, eye_height: 6}\n",
		"t.yaml:32:34: bridge.eye_height must be > "
		"particulars.design_draft = 6 m: it is measured from the keel "
		"(got 6)");
	refused("", "bridge: {eye_x: -52, eye_height: 20}\n",
		"t.yaml:32:17: bridge.eye_x must lie within the hull, +/- "
		"(lpp/2 + 1 m) = 51 m of midships (got -52)");
	refused("", "bridge:\n  eye_x: -30\n  eye_height: 20\n"
		"  obstructions:\n    - {name: mast, x: 60, height: 30}\n",
		"t.yaml:36:23: bridge.obstructions[0].x must lie within the "
		"hull, +/- (lpp/2 + 1 m) = 51 m of midships (got 60)");
	refused("", "bridge:\n  eye_x: -30\n  eye_height: 20\n"
		"  obstructions:\n    - {name: mast, x: 40, height: 0}\n",
		"t.yaml:36:35: bridge.obstructions[0].height must be > 0 "
		"(got 0)");
	refused("", "bridge: {eye_x: 45, eye_height: 20, bow_x: 40}\n",
		"t.yaml:32:17: bridge.eye_x must be < bow_x = 40 m: the "
		"conning position is abaft the stem (got 45)");
}

static void test_refused_numbers(void **state)
{
	refused("  lpp: 100\n", "  lpp: -3\n",
		"t.yaml:3:8: particulars.lpp must be > 0 and < 500 m (got -3)");
	refused("  lpp: 100\n", "  lpp: 500 m\n",
		"t.yaml:3:8: particulars.lpp must be > 0 and < 500 m "
		"(got 500 m)");
	refused("area: 12,", "area: -3,",
		"t.yaml:11:16: rudder.area must be > 0 (got -3)");
	refused("  block_coefficient: 0.7\n", "  block_coefficient: 0\n",
		"t.yaml:6:22: particulars.block_coefficient must be > 0 and "
		"<= 1 (got 0)");
	refused("  block_coefficient: 0.7\n", "  block_coefficient: 1.01\n",
		"t.yaml:6:22: particulars.block_coefficient must be > 0 and "
		"<= 1 (got 1.01)");
	refused("max_angle: 35", "max_angle: 95",
		"t.yaml:11:50: rudder.max_angle must be > 0 and <= 90 deg "
		"(got 95)");
	refused("rate: 2.3}", "rate: 201}",
		"t.yaml:11:60: rudder.rate must be > 0 and <= 200 deg/s "
		"(got 201)");
	refused("  breadth: 16\n", "  breadth: .nan\n",
		"t.yaml:4:12: particulars.breadth: not a finite number");
	refused("  breadth: 16\n", "  breadth: -.inf\n",
		"t.yaml:4:12: particulars.breadth: not a finite number");
	refused("    test_speed: 14\n", "    test_speed: 14 m\n",
		"t.yaml:27:17: conditions[0].test_speed: 'm' is for a length, "
		"not a speed (use kn or m/s)");
	refused("    test_speed: 14\n", "    test_speed: 14 knots\n",
		"t.yaml:27:17: conditions[0].test_speed: unknown unit 'knots' "
		"for a speed (use kn or m/s)");
	refused("    test_speed: 14\n", "    test_speed: 0\n",
		"t.yaml:27:17: conditions[0].test_speed must be > 0 (got 0)");
	refused("Yv: -0.01", "Yv: -0.01 kn",
		"t.yaml:28:24: conditions[0].coefficients.Yv: this value "
		"takes no unit (got 'kn')");
	refused("  ncr_rpm: 110\n", "  ncr_rpm: 121\n",
		"t.yaml:15:12: engine.ncr_rpm must be <= mcr_rpm = 120 "
		"(got 121)");
}

static void test_refused_structure(void **state)
{
	refused("  lpp: 100\n", "",
		"t.yaml:3:3: particulars.lpp is required");
	refused("  lpp: 100\n", "  lpp:\n",
		"t.yaml:3:3: particulars.lpp has no value");
	refused("  lpp: 100\n", "  lenght: 100\n",
		"t.yaml:3:3: unknown key 'lenght' in particulars");
	refused("  lpp: 100\n", "  lppp: 100\n",
		"t.yaml:3:3: unknown key 'lppp' in particulars (did you mean "
		"'lpp'?)");
	refused("  k_zz: 25\n", "  kzz: 25\n",
		"(did you mean 'k_zz'?)");
	refused("  k_zz: 25\n", "  k_zz: 25\n  k_zz: 26\n",
		"t.yaml:9:3: duplicate key 'k_zz' in particulars (first at "
		"line 8)");
	refused("  lpp: 100\n", "  lpp: [100, 101]\n",
		"t.yaml:3:8: particulars.lpp must be a number (got a "
		"sequence)");
	refused("rudder: {area: 12, chord: 3, span: 4, max_angle: 35, "
		"rate: 2.3}", "rudder: spade",
		"t.yaml:11:9: rudder must be a mapping of keys (got 'spade')");
	refused("vessel: {name: TEST SHIP, type: cargo}",
		"vessel: {name: TEST SHIP, type: tanker}",
		"t.yaml:1:33: vessel.type must be one of cargo, "
		"passenger_car_ferry, gas_carrier, product_tanker or vlcc "
		"(got 'tanker')");
	refused("  - name: full load\n", "  - name: loaded\n",
		"t.yaml:23:3: conditions must include one named 'full load'");
	refused("  - {name: astern,", "  - {name: full,",
		"t.yaml:21:12: engine_orders[1].name 'full' is already used "
		"by engine_orders[0] (line 20)");
	refused("{Yv: -0.01, Nr: -0.003}", "{Yv: -0.01, Yv: -0.003}",
		"t.yaml:28:31: duplicate key 'Yv' in "
		"conditions[0].coefficients (first at line 28)");
	refused("", "vesel: {}\n",
		"t.yaml:32:1: unknown key 'vesel' at the top level (did you "
		"mean 'vessel'?)");
}

static void test_refused_rules(void **state)
{
	refused("      - {eta_min: 0, a: -0.001,", "      - {a: -0.001,",
		"t.yaml:30:9: conditions[0].thrust_resistance[0] has no "
		"eta_min: only the last set may leave it out");
	refused("      - {a: -0.0017,", "      - {eta_min: 0, a: -0.0017,",
		"t.yaml:31:19: conditions[0].thrust_resistance[1].eta_min "
		"must be left out in the last set");
	refused("    thrust_resistance:\n",
		"    thrust_resistance:\n      - {eta_min: -1, a: 0, b: 0, "
		"c: 0}\n",
		"t.yaml:31:19: conditions[0].thrust_resistance[1].eta_min "
		"must be < -1, the eta_min of the set before");
	refused("speed_loaded: -6}", "speed_loaded: 6}",
		"t.yaml:21:44: engine_orders[1].speed_loaded must be < 0: "
		"rpm -80 is astern (got 6)");
	refused("rpm: 110, speed_loaded: 14}", "rpm: -10, speed_loaded: -1}",
		"t.yaml:20:3: engine_orders needs at least one ahead order");
	refused("", "simulation:\n  spiral:\n    - {time: 10, rudder: 5}\n"
		"    - {time: 10, rudder: 4}\n",
		"t.yaml:35:14: simulation.spiral[1].time must be > 10 s, the "
		"time of the step before (got 10)");
	refused("", "simulation:\n  spiral:\n    - {time: 10, rudder: 36}\n",
		"t.yaml:34:26: simulation.spiral[0].rudder must be >= -35 deg and "
		"<= 35 deg (got 36)");
	refused("", "simulation: {envelope_step: 40}\n",
		"t.yaml:32:29: simulation.envelope_step must be <= "
		"rudder.max_angle = 35 deg (got 40)");
	refused("  breadth: 16\n", "  breadth: 120\n",
		"t.yaml:4:12: particulars.breadth must be < lpp = 100 m "
		"(got 120)");
	refused("  bow_profile_area: 10\n", "  bow_profile_area: -700\n",
		"t.yaml:9:21: particulars.bow_profile_area must be smaller in "
		"size than lpp * design_draft = 600 m2 (got -700)");
}

static void test_refused_document(void **state)
{
	wh_diag d;
	assert_null(load("", &d));
	assert_string_equal(text_of(&d), "t.yaml:1:1: the file is empty: a "
			    "vessel file needs the sections vessel, "
			    "particulars, rudder, engine, engine_orders and "
			    "conditions\n");
	wh_diag_free(&d);
	assert_null(load("- a\n- b\n", &d));
	assert_non_null(strstr(text_of(&d), "t.yaml:1:1: a vessel file must "
			       "be a mapping of sections"));
	wh_diag_free(&d);
	assert_null(load("vessel: {name: x\nparticulars:\n", &d));
	assert_non_null(strstr(text_of(&d), "t.yaml:2:12: yaml syntax error: "
			       "did not find expected ',' or '}' (while "
			       "parsing a flow mapping at line 1)"));
	assert_int_equal(d.errors, 1);
	wh_diag_free(&d);
	assert_null(load("vessel:\n\tname: x\n", &d));
	assert_non_null(strstr(text_of(&d), "t.yaml:2:1: yaml syntax error"));
	wh_diag_free(&d);
	assert_null(load("vessel: {name: \"\xff\"}\n", &d));
	assert_non_null(strstr(text_of(&d), "t.yaml:1:17: not readable as "
			       "text"));
	wh_diag_free(&d);
	char *t = edited("", "---\nvessel: {}\n");
	assert_null(load(t, &d));
	assert_non_null(strstr(text_of(&d), "t.yaml:33:1: a vessel file "
			       "holds one YAML document"));
	wh_diag_free(&d);
	free(t);
}

/* Every mistake is reported, not only the first. */
static void test_all_errors_collected(void **state)
{
	char *t = edited("  lpp: 100\n  breadth: 16\n",
			 "  lpp: -1\n  breadth: 16 kn\n");
	char *u = malloc(strlen(t) + 64);
	wh_diag d;
	assert_non_null(u);
	strcpy(u, t);
	strcat(u, "simulation: {approach: -1, spiral: []}\n");
	assert_null(load(u, &d));
	assert_non_null(strstr(text_of(&d), "t.yaml:3:8: particulars.lpp "));
	assert_non_null(strstr(text_of(&d), "t.yaml:4:12: particulars."
			       "breadth: 'kn' is for a speed"));
	assert_non_null(strstr(text_of(&d), "t.yaml:32:24: simulation."
			       "approach must be >= 0 (got -1)"));
	assert_non_null(strstr(text_of(&d), "t.yaml:32:36: simulation.spiral "
			       "is empty"));
	assert_int_equal(d.errors, 4);
	/* every message carries a line and a column */
	for (const char *p = d.text; *p; p = strchr(p, '\n') + 1)
		assert_int_equal(strncmp(p, "t.yaml:", 7), 0);
	wh_diag_free(&d);
	free(u);
	free(t);
}

static void test_text_limits(void **state)
{
	wh_diag d;
	char name[200];
	memset(name, 'X', 161);
	name[161] = '\0';
	char *t = malloc(sizeof base + 200);
	assert_non_null(t);
	snprintf(t, sizeof base + 200, "vessel: {name: %s, type: cargo}%s",
		 name, strchr(base, '\n'));
	assert_null(load(t, &d));
	assert_non_null(strstr(text_of(&d), "t.yaml:1:16: vessel.name is too "
			       "long (161 bytes, at most 160)"));
	wh_diag_free(&d);
	free(t);
	refused("{Yv: -0.01,", "{Yvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvv: -0.01,",
		"t.yaml:28:20: conditions[0].coefficients: coefficient name");
	vsl_vessel *v = accepted("{Yv: -0.01,",
				 "{Yvvvvvvvvvvvvvvvvvvvvvvvvvvvvvv: -0.01,", &d);
	assert_int_equal(strlen(v->conditions[0].coefs[0].name), 31);
	wh_diag_free(&d);
	vsl_free(v);
	refused("name: TEST SHIP,", "name: \"\",",
		"t.yaml:1:16: vessel.name must not be empty");
}

/* ---- files and helpers ------------------------------------------------- */

static void test_missing_file(void **state)
{
	wh_diag d;
	wh_diag_init(&d);
	assert_null(vsl_load("no/such/vessel.yaml", &d));
	assert_string_equal(text_of(&d), "cannot read 'no/such/vessel.yaml': "
			    "No such file or directory\n");
	assert_int_equal(d.errors, 1);
	wh_diag_free(&d);
	assert_null(vsl_load("samples", &d));
	assert_string_equal(text_of(&d), "cannot read 'samples': Is a "
			    "directory\n");
	wh_diag_free(&d);
}

static void test_imo(void **state)
{
	assert_true(vsl_imo_valid("9999993"));
	assert_true(vsl_imo_valid("9074729"));
	assert_true(vsl_imo_valid("8814275"));
	assert_false(vsl_imo_valid("9074728"));
	assert_false(vsl_imo_valid("9999994"));
	assert_false(vsl_imo_valid("907472"));
	assert_false(vsl_imo_valid("90747290"));
	assert_false(vsl_imo_valid("907472a"));
	assert_false(vsl_imo_valid("IMO 9074729"));
	assert_false(vsl_imo_valid(""));
	assert_false(vsl_imo_valid(NULL));
	refused("name: TEST SHIP,", "name: TEST SHIP, imo_number: 9074728,",
		"t.yaml:1:39: vessel.imo_number '9074728' has a wrong check "
		"digit (it should end in 9)");
	wh_diag d;
	vsl_vessel *v = accepted("name: TEST SHIP,",
				 "name: TEST SHIP, imo_number: 9074729,", &d);
	assert_string_equal(v->imo_number, "9074729");
	wh_diag_free(&d);
	vsl_free(v);
}

static void test_enum_names(void **state)
{
	assert_string_equal(vsl_ship_type_name(VSL_SHIP_CARGO), "cargo");
	assert_string_equal(vsl_ship_type_name(VSL_SHIP_FERRY),
			    "passenger_car_ferry");
	assert_string_equal(vsl_ship_type_name(VSL_SHIP_GAS_CARRIER),
			    "gas_carrier");
	assert_string_equal(vsl_ship_type_name(VSL_SHIP_PRODUCT_TANKER),
			    "product_tanker");
	assert_string_equal(vsl_ship_type_name(VSL_SHIP_VLCC), "vlcc");
	assert_string_equal(vsl_engine_type_name(VSL_ENGINE_DIESEL), "diesel");
	assert_string_equal(vsl_engine_type_name(VSL_ENGINE_STEAM_TURBINE),
			    "steam_turbine");
	vsl_free(NULL);
}

/* The yard's own draft-increase tables, in SI. */
static void test_draft_increase_tables(void **state)
{
	wh_diag d;
	wh_diag_init(&d);
	vsl_vessel *v = accepted("", "draft_increase:\n"
				 "  source: model tests\n  squat:\n"
				 "    - { ukc: 7 m, speed: 13 kn, squat: 0.68 m }\n"
				 "    - { ukc: 2.8 m, speed: 15 kn, squat: 1.132 m }\n",
				 &d);
	assert_int_equal(v->draft_increase.n_squat, 2);
	assert_int_equal(v->draft_increase.n_heel, 0);
	assert_string_equal(v->draft_increase.source, "model tests");
	assert_true(v->draft_increase.squat[1].ukc_m == 2.8);
	assert_true(near(v->draft_increase.squat[1].speed_mps, 15 * WH_KN_MPS));
	assert_true(v->draft_increase.squat[1].squat_m == 1.132);
	vsl_free(v);
	wh_diag_free(&d);
}

/* The condition of the day for a pilot card: each range at its edge. */
static void test_now_ranges(void **state)
{
	wh_diag d;
	wh_diag_init(&d);
	vsl_vessel *v = vsl_load(SAMPLE, &d);
	assert_non_null(v);
	vsl_now n;
	vsl_now_init(&n);
	assert_false(vsl_now_given(&n));
	assert_int_equal(vsl_now_check(v, &n, &d), 0); /* nothing given: fine */
	double tmax = 1.1 * v->design_draft_m;
	n.draft_fwd_m = tmax;
	n.draft_aft_m = tmax - 0.05 * v->lpp_m; /* the trim at its limit */
	assert_true(vsl_now_given(&n));
	assert_int_equal(vsl_now_check(v, &n, &d), 0);
	n.draft_fwd_m = tmax + 0.01;
	assert_int_equal(vsl_now_check(v, &n, &d), -1);
	assert_non_null(strstr(text_of(&d), "--draft-fwd must be > 0 and <= 21.34 m"));
	n.draft_fwd_m = tmax, n.draft_aft_m = tmax - 0.05 * v->lpp_m - 0.01;
	assert_int_equal(vsl_now_check(v, &n, &d), -1);
	n.draft_aft_m = tmax - 1;
	n.draft_mid_m = tmax - 1.5; /* 0.5 m below the lower end: the edge */
	assert_int_equal(vsl_now_check(v, &n, &d), 0);
	n.draft_mid_m = tmax - 1.51;
	assert_int_equal(vsl_now_check(v, &n, &d), -1);
	vsl_now_init(&n);
	n.displacement_kg = 1.1 * v->displacement_kg;
	n.gyro_error_rad = wh_deg2rad(-10);
	n.air_draft_m = v->doc.air_draft_m + v->design_draft_m;
	assert_int_equal(vsl_now_check(v, &n, &d), 0);
	n.displacement_kg *= 1.001;
	assert_int_equal(vsl_now_check(v, &n, &d), -1);
	vsl_now_init(&n);
	n.gyro_error_rad = wh_deg2rad(10.01);
	assert_int_equal(vsl_now_check(v, &n, &d), -1);
	vsl_now_init(&n);
	n.air_draft_m = v->doc.air_draft_m + v->design_draft_m + 0.1;
	assert_int_equal(vsl_now_check(v, &n, &d), -1);
	vsl_free(v);
	wh_diag_free(&d);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_now_ranges),
		cmocka_unit_test(test_draft_increase_tables),
		cmocka_unit_test(test_sample_values),
		cmocka_unit_test(test_sample_engine),
		cmocka_unit_test(test_sample_condition),
		cmocka_unit_test(test_sample_documents),
		cmocka_unit_test(test_document_defaults),
		cmocka_unit_test(test_refused_documents),
		cmocka_unit_test(test_base_defaults),
		cmocka_unit_test(test_full_load_first),
		cmocka_unit_test(test_order_speed_column),
		cmocka_unit_test(test_order_stop_times),
		cmocka_unit_test(test_units_in_file),
		cmocka_unit_test(test_simulation_section),
		cmocka_unit_test(test_controllable_pitch),
		cmocka_unit_test(test_aliases),
		cmocka_unit_test(test_displacement_warning),
		cmocka_unit_test(test_refused_numbers),
		cmocka_unit_test(test_refused_structure),
		cmocka_unit_test(test_refused_rules),
		cmocka_unit_test(test_refused_document),
		cmocka_unit_test(test_all_errors_collected),
		cmocka_unit_test(test_text_limits),
		cmocka_unit_test(test_missing_file),
		cmocka_unit_test(test_imo),
		cmocka_unit_test(test_enum_names),
	};
	return cmocka_run_group_tests_name("vessel", tests, NULL, NULL);
}
