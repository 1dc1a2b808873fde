/*
 * appendix4.c - the Guide's Appendix 4 early-design predictions: elements
 * of the turning circle after Lyster and Knights 1979, (A4.1)-(A4.5), with
 * the applicability ranges of its Table 1; and the bounds of the stopping
 * track reach (A4.6)-(A4.9) with Tables 2 and 3.
 *
 * (A4.1) divides by the rudder angle in degrees; for a turn to port the
 * magnitude is used there and the sign only in its last term, as printed.
 */
#include "assess/assess.h"

#include <math.h>
#include <string.h>

double crit_a4_c_l(double l)
{
	if (l <= 100)
		return 2.3;
	if (l <= 200)
		return -0.012 * l + 3.5;
	if (l <= 300)
		return -0.003 * l + 1.7;
	return 0.8; /* (A4.9) */
}

double crit_a4_c(double v_kn, double t_rv_s, double l)
{
	double cl = crit_a4_c_l(l);
	if (v_kn < 15 || t_rv_s < 60)
		return cl;
	if (v_kn > 0.25 * t_rv_s)
		return cl * v_kn / 15;
	return cl * t_rv_s / 60; /* (A4.8) */
}

/* Table 2 (A) and Table 3 (B) */
static const double a_bounds[5][2] = {
	{5, 8}, {8, 9}, {10, 11}, {12, 13}, {14, 16}};
static const double b_bounds[2][2] = {{0.6, 1.0}, {1.0, 1.5}};

static void check_range(crit_a4_result *o, const char *name, double x,
			double lo, double hi)
{
	if (x >= lo && x <= hi)
		return;
	if (o->n_warn < (int)(sizeof o->warn / sizeof o->warn[0]))
		o->warn[o->n_warn++] = (crit_a4_warning){name, x, lo, hi};
}

void crit_appendix4(const crit_a4_input *in, crit_a4_result *o)
{
	memset(o, 0, sizeof *o);
	double L = in->lpp_m, B = in->breadth_m, T = in->draft_design_m;
	double TL = in->draft_m, cb = in->cb, d = fabs(in->rudder_deg);
	double st = in->stern_type, spch = in->span_m * in->chord_m / (L * T);
	double ab = in->bow_area_m2 / (L * T);
	double sgn = in->rudder_deg >= 0 ? 1 : -1;

	/* Table 1 */
	check_range(o, "L, m", L, 55, 350);
	check_range(o, "C_B", cb, 0.56, 0.88);
	check_range(o, "delta_R, deg", d, 10, 45);
	check_range(o, "L/B", L / B, 5.56, 9.1);
	check_range(o, "Trim/L", in->trim_m / L, 0, 0.05);
	check_range(o, "Sp Ch / L T", spch, 0.01, 0.04);
	check_range(o, "A_B / L T", ab, -0.11, 0.04);
	check_range(o, "V/sqrt(L), kn m^-0.5", in->speed_kn / sqrt(L), 0.20, 1.0);
	check_range(o, "T_L/T", TL / T, 0.5, 1.0);

	o->std_L = 4.19 - 203 * cb / d + 47.4 * in->trim_m / L - 13.0 * B / L +
		   194 / d - 35.8 * spch * (st - 1) + 3.82 * spch * (st - 2) +
		   7.79 * ab + 0.7 * (T / TL - 1) * sgn * (st - 1); /* (A4.1) */
	o->td_L = 0.910 * o->std_L + 0.424 * in->speed_kn / sqrt(L) + 0.675;
	o->ad_L = 0.519 * o->td_L + 1.33;           /* (A4.3) */
	o->tr_L = 0.497 * o->td_L - 0.065;          /* (A4.4) */
	o->vt_kn = (0.074 * o->td_L + 0.149) * in->speed_kn; /* (A4.5) */

	int t = (int)in->type, e = in->steam_turbine ? 1 : 0;
	o->a_low = a_bounds[t][0];
	o->a_high = a_bounds[t][1];
	o->b_low = b_bounds[e][0];
	o->b_high = b_bounds[e][1];
	o->c_l = crit_a4_c_l(L);
	o->c = crit_a4_c(in->speed_kn, in->t_reverse_s, L);
	o->reach_low_L = o->a_low * log(1 + o->b_low) + o->c;   /* (A4.6) */
	o->reach_high_L = o->a_high * log(1 + o->b_high) + o->c; /* (A4.7) */
}
