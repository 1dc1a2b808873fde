/*
 * test_assess.c - every band edge of every rating, on both sides of the
 * edge, written from the Guide's Section 2 formulas (not from our output);
 * the L/V branches of f101, f102 and fU; the Cb and displacement
 * dependence; the notation; Appendix 1 Table 11; Appendix 4 Tables 2-3.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "assess/assess.h"
#include "guide.h"

#define EPS 1e-9

static void test_f101_f102_fu_branches(void **state)
{
	/* (2.3) */
	assert_true(crit_f101(5) == 10 && crit_f101(10) == 10);
	assert_true(fabs(crit_f101(10 + EPS) - 10) < 1e-6);
	assert_true(fabs(crit_f101(20) - 15) < 1e-12);
	assert_true(fabs(crit_f101(30 - EPS) - 20) < 1e-6);
	assert_true(crit_f101(30) == 20 && crit_f101(100) == 20);
	/* (2.9) */
	assert_true(crit_f102(10) == 25);
	assert_true(fabs(crit_f102(20) - 32.5) < 1e-12);
	assert_true(crit_f102(30) == 40);
	/* (2.18): 0 below 9 s, L/(3V) - 3 up to 45 s, then 12 */
	assert_true(crit_fu(9 - EPS) == 0);
	assert_true(fabs(crit_fu(9)) < 1e-12);
	assert_true(fabs(crit_fu(30) - 7) < 1e-12);
	assert_true(fabs(crit_fu(45 - EPS) - 12) < 1e-6);
	assert_true(crit_fu(45) == 12);
}

/* Rtd: (2.2) with k = 1.62e-6 D */
static void test_rtd_edges(void **state)
{
	double L = 200, D = 50000, k = 1.62e-6 * D, ad = 3 * L;
	double edge[4] = {4.26 - k, 3.63 - k, 2.79 - k, 2.16 - k};
	for (int i = 0; i < 4; i++) {
		/* just above an edge: the rating of the band above it */
		assert_int_equal(crit_rating_td(edge[i] * L + 1e-6, ad, L, D), i + 1);
		/* on the edge (<=): the band below */
		assert_int_equal(crit_rating_td(edge[i] * L, ad, L, D), i + 2);
	}
	assert_int_equal(crit_rating_td(5 * L, ad, L, D), 1);
	assert_int_equal(crit_rating_td(5 * L + 1e-6, ad, L, D), 0); /* IMO 5 L */
	assert_int_equal(crit_rating_td(1.0 * L, ad, L, D), 5);
	/* displacement moves the edges: 100 000 t more is 0.162 L lower */
	assert_int_equal(crit_rating_td(3.5 * L, ad, L, 50000), 3);  /* <= 3.549 */
	assert_int_equal(crit_rating_td(3.5 * L, ad, L, 150000), 2); /* > 3.387 */
	assert_int_equal(crit_rating_td(3.95 * L, ad, L, 150000), 2); /* <= 4.017 */
	assert_int_equal(crit_rating_td(3.95 * L, ad, L, 250000), 1); /* > 3.855 */
	/* (2.1) first: an advance over 4.5 L gives no rating */
	assert_int_equal(crit_rating_td(2 * L, 4.5 * L, L, D), 5);
	assert_int_equal(crit_rating_td(2 * L, 4.5 * L + 1e-6, L, D), 0);
}

/* Rta10: (2.4)-(2.8), C = 2.22 Cb */
static void test_rta10_edges(void **state)
{
	double cb = 0.8, c = 2.22 * cb, f = 20; /* (2.4) holds: 11.816 < 20 */
	assert_int_equal(crit_rating_os10(f, cb, f), 1);
	assert_int_equal(crit_rating_os10(f + 1e-9, cb, f), 0);
	assert_int_equal(crit_rating_os10(10.04 + c + 1e-9, cb, f), 1);
	assert_int_equal(crit_rating_os10(10.04 + c, cb, f), 2);
	assert_int_equal(crit_rating_os10(7.42 + c + 1e-9, cb, f), 2);
	assert_int_equal(crit_rating_os10(7.42 + c, cb, f), 3);
	assert_int_equal(crit_rating_os10(3.92 + c + 1e-9, cb, f), 3);
	assert_int_equal(crit_rating_os10(3.92 + c, cb, f), 4);
	assert_int_equal(crit_rating_os10(1.29 + c + 1e-9, cb, f), 4);
	assert_int_equal(crit_rating_os10(1.29 + c, cb, f), 5);
	assert_int_equal(crit_rating_os10(0, cb, f), 5);
	/* (2.4) fails (f101 = 10 at L/V <= 10 s): (2.7) gives 2 up to f101 */
	double f10 = crit_f101(8);
	assert_true(!(10.04 + c < f10));
	assert_int_equal(crit_rating_os10(f10, cb, f10), 2);
	assert_int_equal(crit_rating_os10(7.42 + c + 1e-9, cb, f10), 2);
	assert_int_equal(crit_rating_os10(f10 + 1e-9, cb, f10), 0);
	/* Cb moves the edges: 10.5 deg is rating 1 at Cb 0.2, 2 at Cb 0.9 */
	assert_int_equal(crit_rating_os10(10.5, 0.2, 20), 1);
	assert_int_equal(crit_rating_os10(10.5, 0.9, 20), 2);
}

/* Rta20: (2.11), C = 4.44 Cb */
static void test_rta20_edges(void **state)
{
	double cb = 0.7, c = 4.44 * cb;
	assert_int_equal(crit_rating_os20(25, cb), 1);
	assert_int_equal(crit_rating_os20(25 + 1e-9, cb), 0);
	double e[4] = {20.09 + c, 14.84 + c, 7.84 + c, 2.59 + c};
	for (int i = 0; i < 4; i++) {
		assert_int_equal(crit_rating_os20(e[i] + 1e-9, cb), i + 1);
		assert_int_equal(crit_rating_os20(e[i], cb), i + 2);
	}
	/* (2.12) only when both ratings are one or more */
	assert_true(crit_rating_os(2, 3) == 2.5);
	assert_true(crit_rating_os(0, 5) == 0 && crit_rating_os(5, 0) == 0);
}

/* Rti: (2.13) */
static void test_rti_edges(void **state)
{
	double L = 150;
	double e[4] = {2.24, 2.07, 1.89, 1.63};
	assert_int_equal(crit_rating_l10(2.50 * L, L), 1);
	assert_int_equal(crit_rating_l10(2.50 * L + 1e-9, L), 0);
	for (int i = 0; i < 4; i++) {
		assert_int_equal(crit_rating_l10(e[i] * L + 1e-9, L), i + 1);
		assert_int_equal(crit_rating_l10(e[i] * L, L), i + 2);
	}
}

/* Rts: (2.14)-(2.17) with docs/model.md's 69.4 for the top of rating 2 */
static void test_rts_edges(void **state)
{
	double L = 300, D = 200000, V = 7.5, fn = crit_froude(V, L);
	double k = 0.000139 * D, tr = 10 * L;
	assert_true(fabs(fn - V / sqrt(9.807 * L)) < 1e-15); /* (2.16) */
	double e[4] = {69.4, 56.2, 29.8, 16.6};
	for (int i = 0; i < 4; i++) {
		double hr = fn * (e[i] + k) * L;
		assert_int_equal(crit_rating_hr(hr * (1 + 1e-12), tr, L, D, fn, 0),
				 i + 1);
		assert_int_equal(crit_rating_hr(hr, tr, L, D, fn, 0), i + 2);
	}
	/* no gap between 64.9 and 69.4: 67 lies in rating 2 */
	assert_int_equal(crit_rating_hr(fn * (67 + k) * L, tr, L, D, fn, 0), 2);
	/* (2.14): no rating unless TR < 15 L, or 20 L if low-powered */
	double hr = fn * (20 + k) * L;
	assert_int_equal(crit_rating_hr(hr, 15 * L, L, D, fn, 0), 0);
	assert_int_equal(crit_rating_hr(hr, 15 * L - 1e-6, L, D, fn, 0), 4);
	assert_int_equal(crit_rating_hr(hr, 19 * L, L, D, fn, 1), 4);
	assert_int_equal(crit_rating_hr(hr, 20 * L, L, D, fn, 1), 0);
}

static void test_overall_and_notation(void **state)
{
	assert_true(crit_overall(3, 2.5, 5, 5) == 3.875); /* (1.1), Table 11 */
	assert_string_equal(crit_notation(3, 2.5, 5, 5, 3.875, 1), "MAN-A");
	assert_string_equal(crit_notation(1, 1, 1, 1, 1, 1), "MAN");
	assert_string_equal(crit_notation(2, 3, 3, 2, 2.5, 1), "MAN-A");
	assert_string_equal(crit_notation(2, 2.5, 3, 2, 2.375, 1), "MAN");
	assert_string_equal(crit_notation(5, 5, 5, 0, 3.75, 1), "none");
	assert_string_equal(crit_notation(5, 5, 5, 5, 5, 0), "none");
}

/* Appendix 1 Table 11 from its own figures (the form case). */
static void test_table11(void **state)
{
	double L = 349.8;
	crit_ship s = {L, 355600, 0.875, 15 * WH_KN_MPS, 0, 1}; /* trials */
	crit_figures f;
	for (int k = 0; k < 2; k++) {
		f.td_m[k] = 2.79 * L;
		f.ad_m[k] = 2.4 * L;
		f.os10_1_deg[k] = 11.07;
		f.os10_2_deg[k] = 32.4;
		f.l10_m[k] = 1.59 * L;
		f.os20_1_deg[k] = 17.32;
		f.residual_rad_s[k] = k ? -0.0038 : 0.0038;
	}
	f.hr_m = 7.64 * L;
	f.tr_m = 9.92 * L;
	f.stable = 0;
	f.loop_width_deg = 4.5;
	crit_result r;
	crit_evaluate(&s, &f, &r);
	assert_table11(&r); /* Appendix 1 Table 11 */
	assert_true(r.waiver_open);
	assert_false(r.mandatory_failed);
	/* the Required column: f102 = 40, fU = 12 for L/V = 45.3 s */
	assert_true(r.f102_deg == 40 && r.fu_deg == 12);
	int seen = 0;
	for (int i = 0; i < r.n_rows; i++) {
		if (!strcmp(r.rows[i].id, "overshoot_10_first")) {
			assert_non_null(strstr(r.rows[i].required, "9.363 < a10_1 <= 11.982"));
			seen++;
		}
		if (!strcmp(r.rows[i].id, "overshoot_20_first")) {
			assert_non_null(strstr(r.rows[i].required, "11.725 < a20_1 <= 18.725"));
			seen++;
		}
		if (!strcmp(r.rows[i].id, "head_reach")) {
			assert_non_null(strstr(r.rows[i].required, "HR <= 8.699 L"));
			seen++;
		}
	}
	assert_int_equal(seen, 3);
	/* an advance over 4.5 L is a failed mandatory criterion: no notation */
	f.ad_m[0] = f.ad_m[1] = 4.6 * L;
	crit_evaluate(&s, &f, &r);
	assert_true(r.mandatory_failed);
	assert_string_equal(r.notation, "none");
}

/* Port and starboard are averaged (Section 2/1), stopping is not. */
static void test_sides_averaged(void **state)
{
	double L = 200;
	crit_ship s = {L, 30000, 0.7, 8, 0, 0};
	crit_figures f = {.td_m = {2.0 * L, 3.0 * L}, .ad_m = {3 * L, 3 * L},
			  .os10_1_deg = {8, 12}, .os10_2_deg = {20, 20},
			  .l10_m = {2 * L, 2 * L}, .os20_1_deg = {15, 15},
			  .hr_m = 5 * L, .tr_m = 7 * L, .stable = 1,
			  .residual_rad_s = {0, 0}, .loop_width_deg = NAN};
	crit_result r;
	crit_evaluate(&s, &f, &r);
	assert_true(fabs(r.rows[1].value - 2.5 * L) < 1e-9); /* TD mean */
	assert_true(fabs(r.rows[2].value - 10) < 1e-12);     /* a10_1 mean */
	/* one side missing: the other stands alone, and the row says so */
	f.os10_1_deg[1] = NAN;
	crit_evaluate(&s, &f, &r);
	assert_true(fabs(r.rows[2].value - 8) < 1e-12);
	assert_non_null(strstr(r.rows[2].note, "starboard side only"));
}

/* A ship with round figures, for edge cases of the whole evaluation. */
static void good_ship(crit_ship *s, crit_figures *f)
{
	double L = 200;
	*s = (crit_ship){L, 30000, 0.7, 8, 0, 0};
	for (int k = 0; k < 2; k++) {
		f->td_m[k] = 2.5 * L, f->ad_m[k] = 3 * L;
		f->os10_1_deg[k] = 6, f->os10_2_deg[k] = 12;
		f->l10_m[k] = 1.5 * L, f->os20_1_deg[k] = 10;
		f->residual_rad_s[k] = 0;
	}
	f->hr_m = 3 * L, f->tr_m = 5 * L;
	f->stable = 0;
	f->loop_width_deg = 3;
}

static void test_edges_of_the_evaluation(void **state)
{
	crit_ship s;
	crit_figures f;
	crit_result r;
	good_ship(&s, &f);
	crit_evaluate(&s, &f, &r);
	assert_string_equal(r.notation, "MAN-A");
	/* a prediction cannot open the waiver: trials must confirm it */
	assert_true(r.overall >= 3.0);
	assert_false(r.waiver_open);
	assert_string_equal(r.waiver, "open if full-scale trials confirm it");
	s.from_trials = 1;
	crit_evaluate(&s, &f, &r);
	assert_true(r.waiver_open);
	/* (2.18) aU <= fU passes on the edge, and is not mandatory */
	f.loop_width_deg = r.fu_deg;
	crit_evaluate(&s, &f, &r);
	assert_false(r.mandatory_failed);
	f.loop_width_deg = r.fu_deg + 0.01;
	crit_evaluate(&s, &f, &r);
	assert_false(r.mandatory_failed);
	assert_string_equal(r.notation, "MAN-A");
	/* a failed pass/fail criterion with every rating good: no notation */
	f.os10_2_deg[0] = f.os10_2_deg[1] = r.f102_deg; /* (2.10) is strict */
	crit_evaluate(&s, &f, &r);
	assert_true(r.mandatory_failed);
	assert_string_equal(r.notation, "none");
	/* a yaw never checked on one side: the mean is unbounded, rating 0 */
	good_ship(&s, &f);
	f.os10_1_deg[1] = INFINITY;
	crit_evaluate(&s, &f, &r);
	assert_int_equal(r.rta10, 0);
	assert_true(isinf(r.rows[2].value));
	assert_non_null(strstr(r.rows[2].note, "never checked"));
	/* a figure not measured is said so, and gives no notation */
	good_ship(&s, &f);
	f.tr_m = NAN;
	crit_evaluate(&s, &f, &r);
	assert_true(r.mandatory_failed);
	for (int i = 0; i < r.n_rows; i++)
		if (!strcmp(r.rows[i].id, "track_reach")) {
			assert_int_equal(r.rows[i].passed, -1);
			assert_string_equal(r.rows[i].note, "not measured");
		}
}

/* ---- edges in exact decimal arithmetic ----------------------------------
 * Each edge written out by hand as the decimal the Guide's formula gives
 * (not computed in binary floating point): a value exactly on it falls
 * where the Guide's "<" or "<=" puts it, one unit of the last decimal
 * either side falls in the neighbouring band. */

/* The example: D = 483 109 t gives (3.63 - 1.62e-6 D) = 2.84736342. */
static void test_exact_td_edge(void **state)
{
	double L = 349.8, D = 483109;
	/* TD = 2.84736342 L = 996.007724316 m exactly: on the edge of 2 and 3 */
	assert_int_equal(crit_rating_td(996.007724316, 1000, L, D), 3);
	assert_int_equal(crit_rating_td(996.007724317, 1000, L, D), 2);
	/* the other edges at that displacement, from the same arithmetic:
	 * 4.26 - 0.78263658 = 3.47736342, 2.79 - ... = 2.00736342,
	 * 2.16 - ... = 1.37736342; times 349.8 */
	static const struct {
		const char *on, *above;
		int below_rating;
	} e[] = {{"1216.381724316", "1216.381724317", 2},
		 {"702.175724316", "702.175724317", 4},
		 {"481.801724316", "481.801724317", 5}};
	for (int k = 0; k < 3; k++) {
		assert_int_equal(crit_rating_td(strtod(e[k].on, NULL), 1000, L, D),
				 e[k].below_rating);
		assert_int_equal(crit_rating_td(strtod(e[k].above, NULL), 1000, L, D),
				 e[k].below_rating - 1);
	}
	/* TD <= 5 L and (2.1) Ad <= 4.5 L, on the edge and one step above */
	assert_int_equal(crit_rating_td(1749.0, 1000, L, D), 1);
	assert_int_equal(crit_rating_td(1749.01, 1000, L, D), 0);
	assert_int_equal(crit_rating_td(900, 1574.1, L, D), 3);
	assert_int_equal(crit_rating_td(900, 1574.11, L, D), 0);
}

/* 10.04 + 2.22 Cb and the other overshoot edges at Cb = 0.81: the
 * products are 1.7982 (10/10) and 3.5964 (20/20). */
static void test_exact_overshoot_edges(void **state)
{
	double cb = 0.81, f101 = 20;
	static const struct {
		double on, above;
		int rating_on;
	} e10[] = {{11.8382, 11.8383, 2}, {9.2182, 9.2183, 3},
		   {5.7182, 5.7183, 4}, {3.0882, 3.0883, 5}};
	for (int k = 0; k < 4; k++) {
		assert_int_equal(crit_rating_os10(e10[k].on, cb, f101), e10[k].rating_on);
		assert_int_equal(crit_rating_os10(e10[k].above, cb, f101),
				 e10[k].rating_on - 1);
	}
	assert_int_equal(crit_rating_os10(20, cb, f101), 1);     /* a <= f101 */
	assert_int_equal(crit_rating_os10(20.0001, cb, f101), 0);
	/* (2.4) exactly on its edge: 10.04 + 2.22 Cb == f101 is not "<" */
	assert_int_equal(crit_rating_os10(11.8382, cb, 11.8382), 2);
	static const struct {
		double on, above;
		int rating_on;
	} e20[] = {{23.6864, 23.6865, 2}, {18.4364, 18.4365, 3},
		   {11.4364, 11.4365, 4}, {6.1864, 6.1865, 5}};
	for (int k = 0; k < 4; k++) {
		assert_int_equal(crit_rating_os20(e20[k].on, cb), e20[k].rating_on);
		assert_int_equal(crit_rating_os20(e20[k].above, cb), e20[k].rating_on - 1);
	}
	assert_int_equal(crit_rating_os20(25, cb), 1);
	assert_int_equal(crit_rating_os20(25.001, cb), 0);
}

/* (2.13) in ship lengths and (2.14) with L = 349.8 m. */
static void test_exact_length_edges(void **state)
{
	double L = 349.8;
	/* 2.50, 2.24, 2.07, 1.89, 1.63 L */
	static const struct {
		double on, above;
		int rating_on;
	} e[] = {{874.5, 874.51, 1}, {783.552, 783.553, 2}, {724.086, 724.087, 3},
		 {661.122, 661.123, 4}, {570.174, 570.175, 5}};
	assert_int_equal(crit_rating_l10(e[0].on, L), 1);
	assert_int_equal(crit_rating_l10(e[0].above, L), 0);
	for (int k = 1; k < 5; k++) {
		assert_int_equal(crit_rating_l10(e[k].on, L), e[k].rating_on);
		assert_int_equal(crit_rating_l10(e[k].above, L), e[k].rating_on - 1);
	}
	/* (2.14): TR < 15 L = 5247 m is strict; 20 L for the low-powered */
	assert_int_equal(crit_rating_hr(100, 5246.99, L, 300000, 0.1, 0), 5);
	assert_int_equal(crit_rating_hr(100, 5247, L, 300000, 0.1, 0), 0);
	assert_int_equal(crit_rating_hr(100, 6995.99, L, 300000, 0.1, 1), 5);
	assert_int_equal(crit_rating_hr(100, 6996, L, 300000, 0.1, 1), 0);
}

/* The sides are averaged as decimals: 4.55 L and 4.45 L are 4.5 L, and
 * (2.1) "<=" passes. */
static void test_exact_mean_of_sides(void **state)
{
	crit_ship s;
	crit_figures f;
	crit_result r;
	good_ship(&s, &f);
	s.lpp_m = 349.8;
	f.ad_m[0] = 4.55 * 349.8; /* as a form gives them: L times the ratio */
	f.ad_m[1] = 4.45 * 349.8;
	crit_evaluate(&s, &f, &r);
	assert_string_equal(r.rows[0].id, "advance");
	assert_int_equal(r.rows[0].passed, 1);
	assert_true(r.rows[0].value == 1574.1);
	f.ad_m[1] = 4.4501 * 349.8;
	crit_evaluate(&s, &f, &r);
	assert_int_equal(r.rows[0].passed, 0);
	assert_true(crit_exact_mean(0.1, 0.2) == 0.15);
	assert_true(crit_exact_mean(-1.25, 1.25) == 0);
	assert_true(isinf(crit_exact_mean(1, INFINITY)));
	assert_true(isnan(crit_exact_mean(1, NAN)));
}

static void test_more_dependences(void **state)
{
	/* (2.4) on its edge: 10.04 + 2.22 Cb == f101 is not "<": rating 1
	 * cannot be given, (2.7) gives 2 up to f101 */
	double cb = 0.8, f101 = 10.04 + 2.22 * cb;
	assert_int_equal(crit_rating_os10(f101, cb, f101), 2);
	assert_int_equal(crit_rating_os10(f101 + 1e-9, cb, f101 + 1), 1); /* (2.4) holds */
	/* Rta20 depends on Cb: 18 deg is rating 2 at Cb 0.5, 3 at Cb 0.9 */
	assert_int_equal(crit_rating_os20(18, 0.5), 2); /* 14.84+2.22 < 18 */
	assert_int_equal(crit_rating_os20(18, 0.9), 3); /* 18 <= 14.84+4.0 */
	/* Rts depends on displacement through Fn (c + 0.000139 D) */
	double L = 250, fn = crit_froude(7, L), hr = fn * (40 + 0.000139 * 50000) * L;
	assert_int_equal(crit_rating_hr(hr, 5 * L, L, 50000, fn, 0), 3);
	assert_int_equal(crit_rating_hr(hr, 5 * L, L, 200000, fn, 0), 4);
	/* f102 on both sides of 10 s and 30 s */
	assert_true(crit_f102(10 - 1e-9) == 25);
	assert_true(fabs(crit_f102(10 + 1e-6) - 25) < 1e-5);
	assert_true(fabs(crit_f102(30 - 1e-6) - 40) < 1e-5);
	assert_true(crit_f102(30 + 1e-9) == 40);
}

/* ICORELS squat (PIANC 1997), written out */
static void test_squat_icorels(void **state)
{
	double vol = 355600 / 1.025, L = 349.8, T = 19.4, g = 9.807;
	double v = 8 * WH_KN_MPS, ukc = 2, h = T + ukc;
	double fnh = v / sqrt(g * h);
	double want = 2.4 * vol / (L * L) * fnh * fnh / sqrt(1 - fnh * fnh);
	assert_true(fabs(crit_squat_m(vol, L, T, ukc, v) - want) < 1e-12);
	assert_true(fabs(want - 0.5728) < 0.001); /* the sample at 8 kn, 2 m */
	assert_true(crit_squat_m(vol, L, T, ukc, 0) == 0);
	/* deeper water, less squat; faster, more */
	assert_true(crit_squat_m(vol, L, T, 4, v) < crit_squat_m(vol, L, T, 2, v));
	assert_true(crit_squat_m(vol, L, T, 2, 1.2 * v) > crit_squat_m(vol, L, T, 2, v));
	/* the formula's range: Fnh < 0.7 */
	double v07 = 0.7 * sqrt(g * h);
	assert_true(isnan(crit_squat_m(vol, L, T, ukc, v07)));
	assert_true(isfinite(crit_squat_m(vol, L, T, ukc, v07 * (1 - 1e-9))));
	assert_true(isnan(crit_squat_m(vol, L, 0, 0, v)));
}

static void test_heel_draft_increase(void **state)
{
	double B = 58.3, T = 19.4, th = wh_deg2rad(5);
	double want = 0.5 * B * sin(th) - T * (1 - cos(th));
	assert_true(fabs(crit_heel_draft_increase_m(B, T, th) - want) < 1e-12);
	assert_true(fabs(want - 2.4667) < 0.001);
	assert_true(crit_heel_draft_increase_m(B, T, 0) == 0);
	assert_true(crit_heel_draft_increase_m(B, T, -th) ==
		    crit_heel_draft_increase_m(B, T, th));
}

/* The sight line from the eye over an obstruction's top meets the water
 * where h_e + k (x - x_e) = T (even keel), k the line's slope. */
static void test_blind_sector(void **state)
{
	double ox[3] = {170, -200, 100}, oh[3] = {31, 60, 40};
	crit_sight s = {.eye_x_m = -150, .eye_height_m = 52, .bow_x_m = 182,
			.lpp_m = 349.8, .draft_fwd_m = 19.4, .draft_aft_m = 19.4,
			.obs_x_m = ox, .obs_height_m = oh, .n_obs = 3};
	double k0 = (31.0 - 52) / (170 + 150), k2 = (40.0 - 52) / (100 + 150);
	/* x = x_e + (T - h_e) / k */
	double x0 = -150 + (19.4 - 52) / k0, x2 = -150 + (19.4 - 52) / k2;
	int b;
	double d = crit_blind_distance_m(&s, &b);
	assert_true(fabs(d - (fmax(x0, x2) - 182)) < 1e-9);
	assert_int_equal(b, x0 > x2 ? 0 : 2); /* the mast aft of the eye hides nothing */
	assert_true(d < crit_blind_limit_m(364)); /* SOLAS: 500 m here */
	/* trimmed by the head, the water forward is higher: less blind */
	s.draft_fwd_m = 21, s.draft_aft_m = 17.8;
	assert_true(crit_blind_distance_m(&s, &b) < d);
	/* an obstruction as high as the eye hides the sea entirely */
	oh[0] = 52;
	assert_true(isinf(crit_blind_distance_m(&s, &b)) && b == 0);
	/* nothing ahead: 0 */
	s.n_obs = 0;
	assert_true(crit_blind_distance_m(&s, &b) == 0 && b == -1);
	assert_true(crit_blind_limit_m(200) == 400 && crit_blind_limit_m(300) == 500);
}

/* The same figures for a vessel file's bridge and a condition: the sample
 * (eye 52 m at -150 m, crane 40 m at 100 m, forecastle 31 m at 170 m). */
static void test_vessel_sight_and_squat(void **state)
{
	wh_diag d;
	wh_diag_init(&d);
	vsl_vessel *v = vsl_load("samples/abs-vlcc.yaml", &d);
	assert_non_null(v);
	double lim;
	int by;
	double dist = crit_vessel_blind_m(v, 19.4, 19.4, &lim, &by);
	double k = (40.0 - 52) / (100 + 150), x = -150 + (19.4 - 52) / k;
	assert_true(fabs(dist - (x - 182)) < 1e-9);
	assert_string_equal(v->bridge.obstructions[by].name, "crane");
	assert_true(lim == 500); /* 2 x 364 m > 500 m */
	/* lighter, the water is lower and further to see */
	assert_true(crit_vessel_blind_m(v, 8.6, 11.4, &lim, &by) > dist);
	/* squat at the condition's mean draft, volume at 1.025 t/m3 */
	const vsl_condition *c = &v->conditions[0];
	double want = crit_squat_m(355600 / 1.025, 349.8, 19.4, 3.88, 12 * WH_KN_MPS);
	assert_true(fabs(crit_condition_squat_m(v, c, 3.88, 12 * WH_KN_MPS) - want) < 1e-9);
	v->bridge.given = 0;
	assert_true(isnan(crit_vessel_blind_m(v, 19.4, 19.4, &lim, &by)) && by == -1);
	vsl_free(v);
	wh_diag_free(&d);
}

static void test_appendix4_table2_table3(void **state)
{
	crit_a4_input in = {.lpp_m = 349.8, .breadth_m = 58.3,
			    .draft_design_m = 19.4, .draft_m = 19.4, .trim_m = 0,
			    .cb = 0.875, .rudder_deg = 35, .span_m = 15.2,
			    .chord_m = 10.8, .bow_area_m2 = 8.0, .stern_type = 1,
			    .speed_kn = 15, .type = CRIT_VLCC, .steam_turbine = 0,
			    .t_reverse_s = 540};
	crit_a4_result o;
	crit_appendix4(&in, &o);
	/* Appendix 1 Table 2, to the printed digits */
	assert_true(fabs(o.std_L - 2.41) < 0.005);
	assert_true(fabs(o.td_L - 3.21) < 0.005);
	assert_true(fabs(o.ad_L - 2.99) < 0.005);
	assert_true(fabs(o.tr_L - 1.53) < 0.005);
	assert_true(fabs(o.vt_kn - 5.79) < 0.005);
	assert_int_equal(o.n_warn, 0); /* the sample is inside Table 1 */
	/* Table 3: A 14/16, B 0.6/1.0, C 7.2, C_L 0.8; 13.7 (13.78) and 18.3 */
	assert_true(o.a_low == 14 && o.a_high == 16);
	assert_true(o.b_low == 0.6 && o.b_high == 1.0);
	assert_true(fabs(o.c - 7.2) < 1e-12 && o.c_l == 0.8);
	assert_true(fabs(o.reach_low_L - (14 * log(1.6) + 7.2)) < 1e-12);
	assert_true(fabs(o.reach_high_L - 18.3) < 0.05);
	/* a 400 m ship is outside Table 1 */
	in.lpp_m = 400;
	crit_appendix4(&in, &o);
	assert_true(o.n_warn >= 1);
	assert_string_equal(o.warn[0].parameter, "L, m");
}

static void test_a4_c_branches(void **state)
{
	/* (A4.9) */
	assert_true(crit_a4_c_l(100) == 2.3);
	assert_true(fabs(crit_a4_c_l(150) - (-0.012 * 150 + 3.5)) < 1e-12);
	assert_true(fabs(crit_a4_c_l(200) - 1.1) < 1e-12);
	assert_true(fabs(crit_a4_c_l(250) - 0.95) < 1e-12);
	assert_true(fabs(crit_a4_c_l(300) - 0.8) < 1e-12);
	assert_true(crit_a4_c_l(300.1) == 0.8);
	/* (A4.8) in order: C_L below 15 kn or T_Rv < 60 s */
	assert_true(crit_a4_c(14.9, 540, 350) == 0.8);
	assert_true(crit_a4_c(20, 59, 350) == 0.8);
	assert_true(fabs(crit_a4_c(20, 60, 350) - 0.8 * 20 / 15) < 1e-12); /* 20 > 15 */
	assert_true(fabs(crit_a4_c(15, 540, 350) - 0.8 * 9) < 1e-12);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_f101_f102_fu_branches),
		cmocka_unit_test(test_rtd_edges),
		cmocka_unit_test(test_rta10_edges),
		cmocka_unit_test(test_rta20_edges),
		cmocka_unit_test(test_rti_edges),
		cmocka_unit_test(test_rts_edges),
		cmocka_unit_test(test_overall_and_notation),
		cmocka_unit_test(test_table11),
		cmocka_unit_test(test_sides_averaged),
		cmocka_unit_test(test_edges_of_the_evaluation),
		cmocka_unit_test(test_more_dependences),
		cmocka_unit_test(test_squat_icorels),
		cmocka_unit_test(test_heel_draft_increase),
		cmocka_unit_test(test_blind_sector),
		cmocka_unit_test(test_vessel_sight_and_squat),
		cmocka_unit_test(test_appendix4_table2_table3),
		cmocka_unit_test(test_a4_c_branches),
		cmocka_unit_test(test_exact_td_edge),
		cmocka_unit_test(test_exact_overshoot_edges),
		cmocka_unit_test(test_exact_length_edges),
		cmocka_unit_test(test_exact_mean_of_sides),
	};
	return cmocka_run_group_tests_name("assess", tests, NULL, NULL);
}
