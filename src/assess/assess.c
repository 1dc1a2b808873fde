/*
 * assess.c - Section 2 criteria, ratings and the class notation.
 *
 * Each rating function is the Guide's formula written out band by band,
 * with the Guide's strict and non-strict inequalities, compared in exact
 * decimal arithmetic (exact.c) so that a value on an edge falls where the
 * Guide puts it.  Port and starboard
 * figures are averaged (Section 2/1) except for stopping.  Resolutions of
 * the Guide's gaps and misprints (docs/model.md section 5):
 *   N1. (2.2): TD exactly at (2.16 - 1.62e-6 D) L falls in no band: 5.
 *   N2. (2.17): the upper edge of Rts = 2 is Fn (69.4 + 0.000139 D), the
 *       lower edge of Rts = 1 of (2.15), not the printed 64.9.
 *   N3. Table 11's second-overshoot row names f101 where it means f102.
 */
#include "assess/assess.h"

#include <math.h>
#include <string.h>

double crit_f101(double lv)
{
	if (lv <= 10)
		return 10.0;
	if (lv < 30)
		return 5 + 0.5 * lv;
	return 20.0; /* (2.3) */
}

double crit_f102(double lv)
{
	if (lv <= 10)
		return 25.0;
	if (lv < 30)
		return 17.5 + 0.75 * lv;
	return 40.0; /* (2.9) */
}

double crit_fu(double lv)
{
	if (lv < 9)
		return 0.0;
	if (lv < 45)
		return lv / 3 - 3;
	return 12.0; /* (2.18) */
}

double crit_froude(double v, double l)
{
	return v / sqrt(WH_G_MPS2 * l); /* (2.16) */
}

/* x above the edge (a + b y) l, exactly (exact.c); never for NAN. */
static int above(double x, const char *a, const char *b, double y, double l)
{
	return !isnan(x) && !crit_exact_le(x, a, b, y, l);
}

/* (2.2), in ship lengths, k = 1.62e-6 D; 0 if TD > 5 L or Ad fails (2.1) */
int crit_rating_td(double td, double ad, double l, double disp_t)
{
	if (!crit_exact_le(ad, "4.5", "0", 0, l) || !crit_exact_le(td, "5", "0", 0, l))
		return 0; /* (2.1) first, then TD <= 5 L */
	if (above(td, "4.26", "-1.62e-6", disp_t, l))
		return 1;
	if (above(td, "3.63", "-1.62e-6", disp_t, l))
		return 2;
	if (above(td, "2.79", "-1.62e-6", disp_t, l))
		return 3;
	if (above(td, "2.16", "-1.62e-6", disp_t, l))
		return 4;
	return 5; /* N1: TD == (2.16 - k) L too */
}

/* (2.4)-(2.8), c = 2.22 Cb */
int crit_rating_os10(double a, double cb, double f101)
{
	if (!crit_exact_le(a, "0", "1", f101, 1))
		return 0;
	int cond24 = above(f101, "10.04", "2.22", cb, 1); /* (2.4) */
	if (cond24 && above(a, "10.04", "2.22", cb, 1))
		return 1; /* (2.5) */
	if (above(a, "7.42", "2.22", cb, 1))
		return 2; /* (2.6), or (2.7) without (2.4) */
	if (above(a, "3.92", "2.22", cb, 1))
		return 3;
	if (above(a, "1.29", "2.22", cb, 1))
		return 4;
	return 5; /* (2.8) */
}

/* (2.11), c = 4.44 Cb */
int crit_rating_os20(double a, double cb)
{
	if (!crit_exact_le(a, "25", "0", 0, 1))
		return 0;
	if (above(a, "20.09", "4.44", cb, 1))
		return 1;
	if (above(a, "14.84", "4.44", cb, 1))
		return 2;
	if (above(a, "7.84", "4.44", cb, 1))
		return 3;
	if (above(a, "2.59", "4.44", cb, 1))
		return 4;
	return 5;
}

/* (2.12): only when both are one or more */
double crit_rating_os(int rta10, int rta20)
{
	if (rta10 < 1 || rta20 < 1)
		return 0;
	return 0.5 * (rta10 + rta20);
}

/* (2.13) */
int crit_rating_l10(double l10, double l)
{
	if (!crit_exact_le(l10, "2.50", "0", 0, l))
		return 0;
	if (above(l10, "2.24", "0", 0, l))
		return 1;
	if (above(l10, "2.07", "0", 0, l))
		return 2;
	if (above(l10, "1.89", "0", 0, l))
		return 3;
	if (above(l10, "1.63", "0", 0, l))
		return 4;
	return 5;
}

/* (2.14)-(2.17); HR in ship lengths against Fn (c + 0.000139 D) */
int crit_rating_hr(double hr, double tr, double l, double disp_t, double fn,
		   int low_powered_large)
{
	const char *limit = low_powered_large ? "20" : "15";
	if (!crit_exact_lt(tr, limit, "0", 0, l) || !isfinite(hr))
		return 0; /* (2.14) */
	double fl = fn * l; /* Fn is not a decimal: its nearest one */
	if (above(hr, "69.4", "0.000139", disp_t, fl))
		return 1; /* (2.15) */
	if (above(hr, "56.2", "0.000139", disp_t, fl))
		return 2; /* N2 */
	if (above(hr, "29.8", "0.000139", disp_t, fl))
		return 3;
	if (above(hr, "16.6", "0.000139", disp_t, fl))
		return 4;
	return 5;
}

double crit_overall(int rtd, double rta, int rti, int rts)
{
	return 0.25 * (rtd + rta + rti + rts); /* (1.1) */
}

const char *crit_notation(int rtd, double rta, int rti, int rts,
			  double overall, int nonrated_ok)
{
	if (!nonrated_ok || rtd < 1 || rta < 1 || rti < 1 || rts < 1)
		return "none";
	return overall >= 2.5 ? "MAN-A" : "MAN"; /* Section 1 Table 1 */
}

/* Mean of the two sides, exact in decimal (so 4.55 L and 4.45 L are
 * 4.5 L); one side alone when the other is missing. */
static double mean2(const double x[2])
{
	if (!isnan(x[0]) && !isnan(x[1]))
		return crit_exact_mean(x[0], x[1]); /* unbounded stays unbounded */
	return !isnan(x[0]) ? x[0] : x[1];
}

/* Say on the row when the mean of the two sides is one side alone. */
static void one_side(crit_row *w, const double x[2])
{
	if (isnan(x[0]) != isnan(x[1]))
		snprintf(w->note, sizeof w->note, "%s side only (Section 2/1 asks "
			 "for the mean of both)",
			 !isnan(x[0]) ? "starboard" : "port");
}

static crit_row *row(crit_result *r, const char *id, const char *label,
		     const char *eq, crit_kind kind, int mandatory)
{
	crit_row *w = &r->rows[r->n_rows++];
	memset(w, 0, sizeof *w);
	w->id = id;
	w->label = label;
	w->equation = eq;
	w->kind = kind;
	w->mandatory = mandatory;
	w->passed = -1;
	w->value_L = NAN;
	w->unit = "";
	return w;
}

/* "lo < x <= hi" text for the band a rating fell in (in L or deg). */
static void band(char *out, size_t n, const char *sym, double lo, double hi,
		 const char *u)
{
	if (isfinite(lo) && isfinite(hi))
		snprintf(out, n, "%.3f%s < %s <= %.3f%s", lo, u, sym, hi, u);
	else if (isfinite(hi))
		snprintf(out, n, "%s <= %.3f%s", sym, hi, u);
	else if (isfinite(lo))
		snprintf(out, n, "%s > %.3f%s", sym, lo, u);
	else
		snprintf(out, n, "-");
}

static void td_row(crit_result *r, const crit_ship *s, double td, double ad)
{
	double l = s->lpp_m, k = 1.62e-6 * s->displacement_t;
	crit_row *w = row(r, "tactical_diameter", "Tactical diameter", "(2.2)",
			  CRIT_RATED, 1);
	w->value = td;
	w->unit = "m";
	w->value_L = td / l;
	r->rtd = w->rating = crit_rating_td(td, ad, l, s->displacement_t);
	double lo[6] = {NAN, 4.26 - k, 3.63 - k, 2.79 - k, 2.16 - k, NAN};
	double hi[6] = {5.0, 5.0, 4.26 - k, 3.63 - k, 2.79 - k, 2.16 - k};
	if (w->rating == 0 && !crit_exact_le(ad, "4.5", "0", 0, l))
		snprintf(w->required, sizeof w->required,
			 "rated only when Ad <= 4.5 L (2.1)");
	else
		band(w->required, sizeof w->required, "TD", lo[w->rating],
		     hi[w->rating], " L");
}

static void os10_rows(crit_result *r, const crit_ship *s, const crit_figures *f)
{
	double cb = s->cb, c = 2.22 * cb, a1 = mean2(f->os10_1_deg);
	crit_row *w = row(r, "overshoot_10_first", "10/10 zig-zag 1st overshoot angle",
			  "(2.4)-(2.8)", CRIT_RATED, 1);
	w->value = a1;
	w->unit = "deg";
	one_side(w, f->os10_1_deg);
	r->rta10 = w->rating = crit_rating_os10(a1, cb, r->f101_deg);
	int cond24 = 10.04 + c < r->f101_deg;
	double lo[6] = {NAN, cond24 ? 10.04 + c : 7.42 + c, 7.42 + c, 3.92 + c,
			1.29 + c, NAN};
	double hi[6] = {r->f101_deg, r->f101_deg, cond24 ? 10.04 + c : r->f101_deg,
			7.42 + c, 3.92 + c, 1.29 + c};
	int g = w->rating;
	if (g == 0)
		band(w->required, sizeof w->required, "a10_1", NAN, r->f101_deg, "");
	else
		band(w->required, sizeof w->required, "a10_1", lo[g], hi[g], "");
	if (!cond24)
		snprintf(w->note, sizeof w->note,
			 "(2.4) not met: 10.04 + 2.22 Cb >= f101, so rating 1 "
			 "cannot be given");

	double a2 = mean2(f->os10_2_deg);
	w = row(r, "overshoot_10_second", "10/10 zig-zag 2nd overshoot angle",
		"(2.10)", CRIT_PASSFAIL, 1);
	w->value = a2;
	w->unit = "deg";
	one_side(w, f->os10_2_deg);
	w->passed = crit_exact_lt_x(a2, r->f102_deg); /* N3: f102, not f101 */
	snprintf(w->required, sizeof w->required, "a10_2 < f102(L/V) = %.3f",
		 r->f102_deg);
}

static void os20_row(crit_result *r, const crit_ship *s, const crit_figures *f)
{
	double c = 4.44 * s->cb, a = mean2(f->os20_1_deg);
	crit_row *w = row(r, "overshoot_20_first", "20/20 zig-zag 1st overshoot angle",
			  "(2.11)", CRIT_RATED, 1);
	w->value = a;
	w->unit = "deg";
	one_side(w, f->os20_1_deg);
	r->rta20 = w->rating = crit_rating_os20(a, s->cb);
	double lo[6] = {NAN, 20.09 + c, 14.84 + c, 7.84 + c, 2.59 + c, NAN};
	double hi[6] = {25, 25, 20.09 + c, 14.84 + c, 7.84 + c, 2.59 + c};
	band(w->required, sizeof w->required, "a20_1", lo[w->rating],
	     hi[w->rating], "");
	w = row(r, "overshoot_rating", "Resulting overshoot angle rating", "(2.12)",
		CRIT_INFO, 0);
	r->rta = crit_rating_os(r->rta10, r->rta20);
	w->value = r->rta;
	snprintf(w->required, sizeof w->required, "Rta = 0.5 (Rta10 + Rta20)");
}

static void l10_row(crit_result *r, const crit_ship *s, const crit_figures *f)
{
	double l = s->lpp_m, d = mean2(f->l10_m);
	crit_row *w = row(r, "initial_turning", "10/10 zig-zag distance to 10 deg", "(2.13)", CRIT_RATED, 1);
	w->value = d;
	w->unit = "m";
	w->value_L = d / l;
	one_side(w, f->l10_m);
	r->rti = w->rating = crit_rating_l10(d, l);
	double lo[6] = {NAN, 2.24, 2.07, 1.89, 1.63, NAN};
	double hi[6] = {2.50, 2.50, 2.24, 2.07, 1.89, 1.63};
	band(w->required, sizeof w->required, "l10", lo[w->rating], hi[w->rating],
	     " L");
}

static void stop_rows(crit_result *r, const crit_ship *s, const crit_figures *f)
{
	double l = s->lpp_m, limit = s->low_powered_large ? 20 : 15;
	crit_row *w = row(r, "track_reach", "Track reach", "(2.14)", CRIT_PASSFAIL, 1);
	w->value = f->tr_m;
	w->unit = "m";
	w->value_L = f->tr_m / l;
	w->passed = crit_exact_lt(f->tr_m, s->low_powered_large ? "20" : "15", "0", 0, l);
	snprintf(w->required, sizeof w->required, "TR < %.0f L", limit);
	if (s->low_powered_large)
		snprintf(w->note, sizeof w->note,
			 "low-powered large-displacement vessel: 20 L, subject to "
			 "ABS approval (2/4.2)");

	double k = 0.000139 * s->displacement_t, fn = r->froude;
	w = row(r, "head_reach", "Head reach", "(2.15)-(2.17)", CRIT_RATED, 1);
	w->value = f->hr_m;
	w->unit = "m";
	w->value_L = f->hr_m / l;
	r->rts = w->rating = crit_rating_hr(f->hr_m, f->tr_m, l,
					    s->displacement_t, fn,
					    s->low_powered_large);
	double lo[6] = {NAN, 69.4, 56.2, 29.8, 16.6, NAN};
	double hi[6] = {NAN, NAN, 69.4, 56.2, 29.8, 16.6};
	int g = w->rating;
	if (g == 0)
		snprintf(w->required, sizeof w->required,
			 "rated only when TR < %.0f L (2.14)", limit);
	else
		band(w->required, sizeof w->required, "HR",
		     isfinite(lo[g]) ? fn * (lo[g] + k) : NAN,
		     isfinite(hi[g]) ? fn * (hi[g] + k) : NAN, " L");
}

static void stability_rows(crit_result *r, const crit_figures *f)
{
	crit_row *w = row(r, "pullout", "Pull-out test", "2/5.2", CRIT_INFO, 0);
	/* the two residual rates are not averaged: their signs are the test */
	w->value = NAN;
	w->unit = "rad/s";
	snprintf(w->required, sizeof w->required, "residual turning rate r != 0");
	char rates[96] = "";
	if (isfinite(f->residual_rad_s[0]) || isfinite(f->residual_rad_s[1]))
		snprintf(rates, sizeof rates,
			 " (residual yaw rate after starboard %.5f, port %.5f rad/s)",
			 f->residual_rad_s[0], f->residual_rad_s[1]);
	snprintf(w->note, sizeof w->note, "%s%s",
		 f->stable == 1 ? "vessel is straight-line stable"
		 : f->stable == 0 ? "vessel is straight-line unstable"
				  : "not tested",
		 rates);
	if (f->stable != 0)
		return;
	w = row(r, "loop_width", "Width of instability loop", "(2.18)",
		CRIT_PASSFAIL, 0);
	w->value = f->loop_width_deg;
	w->unit = "deg";
	w->passed = isfinite(f->loop_width_deg)
			    ? !crit_exact_lt_x(r->fu_deg, f->loop_width_deg)
			    : -1;
	snprintf(w->required, sizeof w->required, "aU <= fU(L/V) = %.3f",
		 r->fu_deg);
	snprintf(w->note, sizeof w->note,
		 "recommended, not mandatory for the notation");
}

void crit_evaluate(const crit_ship *s, const crit_figures *f, crit_result *r)
{
	memset(r, 0, sizeof *r);
	double l = s->lpp_m;
	r->l_over_v_s = l / s->test_speed_mps;
	r->froude = crit_froude(s->test_speed_mps, l);
	r->f101_deg = crit_f101(r->l_over_v_s);
	r->f102_deg = crit_f102(r->l_over_v_s);
	r->fu_deg = crit_fu(r->l_over_v_s);

	double ad = mean2(f->ad_m), td = mean2(f->td_m);
	crit_row *w = row(r, "advance", "Advance", "(2.1)", CRIT_PASSFAIL, 1);
	w->value = ad;
	w->unit = "m";
	w->value_L = ad / l;
	one_side(w, f->ad_m);
	w->passed = crit_exact_le(ad, "4.5", "0", 0, l);
	snprintf(w->required, sizeof w->required, "Ad <= 4.5 L");
	td_row(r, s, td, ad);
	one_side(&r->rows[r->n_rows - 1], f->td_m);
	os10_rows(r, s, f);
	os20_row(r, s, f);
	l10_row(r, s, f);
	stop_rows(r, s, f);
	stability_rows(r, f);

	int nonrated_ok = 1;
	for (int i = 0; i < r->n_rows; i++) {
		const crit_row *x = &r->rows[i];
		if (!x->mandatory)
			continue;
		if ((x->kind == CRIT_PASSFAIL && x->passed != 1) ||
		    (x->kind == CRIT_RATED && x->rating < 1))
			r->mandatory_failed = 1;
		if (x->kind == CRIT_PASSFAIL && x->passed != 1)
			nonrated_ok = 0;
	}
	r->overall = crit_overall(r->rtd, r->rta, r->rti, r->rts);
	r->notation = crit_notation(r->rtd, r->rta, r->rti, r->rts, r->overall,
				    nonrated_ok);
	/* Section 1/5: the tested vessel's attained overall rating from
	 * full-scale tests; a prediction can only say what trials would need */
	int qualifies = strcmp(r->notation, "none") && r->overall >= 3.0;
	r->waiver_open = qualifies && s->from_trials;
	r->waiver = !qualifies ? "closed"
		    : s->from_trials ? "open"
				     : "open if full-scale trials confirm it";
	r->residual_rad_s[0] = f->residual_rad_s[0];
	r->residual_rad_s[1] = f->residual_rad_s[1];
	/* a figure that was not measured (NAN) is said so, not "failed"; an
	 * unbounded one (INFINITY: the yaw never checked) fails */
	for (int i = 0; i < r->n_rows; i++) {
		crit_row *x = &r->rows[i];
		if (x->kind == CRIT_INFO || isfinite(x->value))
			continue;
		if (isinf(x->value)) {
			snprintf(x->note, sizeof x->note,
				 "the counter-rudder never checked the yaw");
			continue;
		}
		x->passed = x->kind == CRIT_PASSFAIL ? -1 : x->passed;
		snprintf(x->note, sizeof x->note, "not measured");
	}
}

void crit_row_text(const crit_row *w, char val[CRIT_TEXT_VALUE],
		   char inl[CRIT_TEXT_L], char res[CRIT_TEXT_RESULT])
{
	if (!strcmp(w->id, "overshoot_rating"))
		snprintf(val, CRIT_TEXT_VALUE, "-");
	else if (isinf(w->value))
		snprintf(val, CRIT_TEXT_VALUE, "unbounded");
	else if (isfinite(w->value))
		snprintf(val, CRIT_TEXT_VALUE, "%.*f %s",
			 !strcmp(w->unit, "rad/s") ? 5 : 2, w->value, w->unit);
	else
		snprintf(val, CRIT_TEXT_VALUE, "n/a");
	if (isfinite(w->value_L))
		snprintf(inl, CRIT_TEXT_L, "%.3f", w->value_L);
	else
		snprintf(inl, CRIT_TEXT_L, "-");
	if (w->kind == CRIT_RATED && !isnan(w->value))
		snprintf(res, CRIT_TEXT_RESULT, "rating %d", w->rating);
	else if (w->kind == CRIT_PASSFAIL)
		snprintf(res, CRIT_TEXT_RESULT, "%s", w->passed < 0 ? "not measured"
						  : w->passed ? "passed" : "FAILED");
	else if (w->kind == CRIT_RATED && isnan(w->value))
		snprintf(res, CRIT_TEXT_RESULT, "rating 0 (not measured)");
	else if (!strcmp(w->id, "overshoot_rating"))
		snprintf(res, CRIT_TEXT_RESULT, "Rta = %g", w->value);
	else
		snprintf(res, CRIT_TEXT_RESULT, "%s", w->note);
}
