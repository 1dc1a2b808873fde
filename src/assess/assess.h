/*
 * assess.h - the Guide's Section 2 criteria, the ratings Rtd, Rta, Rti, Rts,
 * the overall rating (1.1) and the MAN / MAN-A notation (Section 1 Table 1);
 * and the Appendix 4 early-design predictions (A4.1)-(A4.9).
 *
 * Inputs are measured figures (from a simulation or a form), never files.
 * Band edges follow the Guide's "<" and "<=" exactly; where the Guide's
 * formulas have gaps or misprints, docs/model.md section 5 says how they are resolved and
 * the function that applies it names the note.  A criterion that fails
 * rates 0; one that was not measured rates 0 too, with a note saying so.
 * Section 2 Table 1 prints "TD < 5L" and "Ad < 4.5L"; the formulas
 * (2.1) and (2.2) use "<=", and those are followed.
 */
#ifndef CRIT_ASSESS_H
#define CRIT_ASSESS_H

#include "core/core.h"
#include "measure/measure.h"
#include "vessel/vessel.h"

enum { CRIT_STBD = 0, CRIT_PORT = 1 };

/* The ship as the criteria see it. */
typedef struct crit_ship {
	double lpp_m;
	double displacement_t;   /* Delta, metric tons (2.2), (2.15) */
	double cb;
	double test_speed_mps;   /* V */
	int low_powered_large;   /* Section 2/4.2: TR < 20 L allowed */
	int from_trials;         /* figures measured in full-scale trials */
} crit_ship;

/* Measured figures; [CRIT_STBD] and [CRIT_PORT]; NAN where not measured. */
typedef struct crit_figures {
	double td_m[2], ad_m[2];            /* turning circle */
	double os10_1_deg[2], os10_2_deg[2]; /* 10/10 overshoots */
	double l10_m[2];                    /* 10/10: distance to 10 deg */
	double os20_1_deg[2];               /* 20/20 first overshoot */
	double hr_m, tr_m;                  /* crash stop (not averaged) */
	int stable;                         /* pull-out: 1 stable, 0 unstable, -1 n/a */
	double residual_rad_s[2];           /* pull-out residual yaw rates */
	double loop_width_deg;              /* spiral; NAN when not measured */
} crit_figures;

/*
 * Exact decimal comparisons (exact.c): every double is taken as the
 * decimal of 15 significant digits it reads as, and the edge
 * (a + b y) l, a and b the Guide's constants as printed ("4.26",
 * "-1.62e-6"), is computed and compared without rounding.  NAN is never
 * below anything; INFINITY is above every edge.
 */
int crit_exact_lt(double x, const char *a, const char *b, double y, double l);
int crit_exact_le(double x, const char *a, const char *b, double y, double l);
/* x < y, both taken as decimals. */
int crit_exact_lt_x(double x, double y);
/* The mean of two decimals, exactly, as the nearest double (the sides of
 * a criterion are averaged in the quantity it is stated in). */
double crit_exact_mean(double a, double b);

/* Which sides a criterion averages (Section 2/1: both). */
enum { CRIT_SIDE_STBD = 1, CRIT_SIDE_PORT = 2, CRIT_SIDES_BOTH = 3 };
/*
 * The criteria's figures of a condition's Figures, the sides in `sides`
 * (a side left out is NAN, except the pull-out's residual yaw rates,
 * which are reported whatever the side).  Measured figures (f->exact 0)
 * are taken at their printed precision (MEAS_DEC_*): what results.json
 * and the documents say is what is rated.  An unbounded overshoot is the
 * Figures' INFINITY (measure.h).
 */
void crit_figures_of(const meas_figures *f, int sides, crit_figures *out);

typedef enum crit_kind {
	CRIT_RATED,     /* rating 0..5 */
	CRIT_PASSFAIL,  /* passed 0/1 */
	CRIT_INFO       /* reported, not judged */
} crit_kind;

typedef struct crit_row {
	const char *id;        /* "advance", "tactical_diameter", ... */
	const char *label;     /* as Table 11 words it */
	const char *equation;  /* "(2.1)" */
	crit_kind kind;
	int mandatory;         /* needed for MAN / MAN-A */
	double value;          /* in `unit` */
	const char *unit;      /* "m", "deg", "rad/s", "" */
	double value_L;        /* in ship lengths, or NAN */
	char required[96];     /* the band it fell in, or the limit */
	int rating;            /* CRIT_RATED: 0..5 */
	int passed;            /* CRIT_PASSFAIL: 0/1; -1 not applicable */
	char note[160];
} crit_row;

#define CRIT_MAX_ROWS 16

typedef struct crit_result {
	crit_row rows[CRIT_MAX_ROWS];
	int n_rows;
	int rtd, rta10, rta20, rti, rts;
	double rta, overall;       /* (2.12), (1.1) */
	const char *notation;      /* "MAN-A", "MAN" or "none" */
	int mandatory_failed;      /* a mandatory criterion failed */
	int waiver_open;           /* Section 1/5: MAN with overall >= 3.0 */
	const char *waiver;        /* "open", "open if trials confirm", "closed" */
	double residual_rad_s[2];  /* pull-out, starboard and port */
	double l_over_v_s, froude;
	double f101_deg, f102_deg, fu_deg;
} crit_result;

/* A row as the documents print it (assessment.txt, the report): the
 * value with its unit ("927.42 m", 5 decimals for rad/s, "unbounded",
 * "n/a", "-" for the overshoot rating), in ship lengths ("2.651", "-")
 * and the result ("rating 3", "passed", "FAILED", "Rta = 2", a note). */
#define CRIT_TEXT_VALUE 32
#define CRIT_TEXT_L 16
#define CRIT_TEXT_RESULT 160
void crit_row_text(const crit_row *w, char val[CRIT_TEXT_VALUE],
		   char inl[CRIT_TEXT_L], char res[CRIT_TEXT_RESULT]);

/* The whole evaluation (Appendix 1 Table 11). */
void crit_evaluate(const crit_ship *s, const crit_figures *f, crit_result *r);

/* The auxiliary functions, L/V in seconds, results in degrees. */
double crit_f101(double l_over_v_s); /* (2.3) */
double crit_f102(double l_over_v_s); /* (2.9) */
double crit_fu(double l_over_v_s);   /* (2.18) */
double crit_froude(double v_mps, double l_m); /* (2.16) */

/* Single ratings (0 = fails the IMO limit). */
int crit_rating_td(double td_m, double ad_m, double l_m, double disp_t);
int crit_rating_os10(double os_deg, double cb, double f101_deg);
int crit_rating_os20(double os_deg, double cb);
double crit_rating_os(int rta10, int rta20);
int crit_rating_l10(double l10_m, double l_m);
int crit_rating_hr(double hr_m, double tr_m, double l_m, double disp_t,
		   double froude, int low_powered_large);
double crit_overall(int rtd, double rta, int rti, int rts);
const char *crit_notation(int rtd, double rta, int rti, int rts,
			  double overall, int nonrated_ok);

/* ---- Appendix 4: early design ------------------------------------------ */

typedef enum crit_vessel_type {
	CRIT_CARGO, CRIT_FERRY, CRIT_GAS_CARRIER, CRIT_PRODUCT_TANKER, CRIT_VLCC
} crit_vessel_type;

typedef struct crit_a4_input {
	double lpp_m, breadth_m, draft_design_m, draft_m; /* T and T_L */
	double trim_m, cb;
	double rudder_deg;            /* delta_R, + starboard */
	double span_m, chord_m;       /* rudder */
	double bow_area_m2;           /* A_B */
	int stern_type;               /* ST: 1 closed, 2 open */
	double speed_kn;              /* V_s */
	crit_vessel_type type;
	int steam_turbine;
	double t_reverse_s;           /* T_Rv: time to steady reverse thrust */
} crit_a4_input;

typedef struct crit_a4_warning {
	const char *parameter;    /* as Appendix 4 Table 1 names it */
	double value, min, max;
} crit_a4_warning;

typedef struct crit_a4_result {
	double std_L, td_L, ad_L, tr_L;   /* (A4.1)-(A4.4) */
	double vt_kn;                     /* (A4.5) */
	double a_low, a_high, b_low, b_high, c, c_l; /* Tables 2, 3, (A4.8-9) */
	double reach_low_L, reach_high_L; /* (A4.6), (A4.7) */
	crit_a4_warning warn[12];
	int n_warn;                       /* Table 1 ranges not met */
} crit_a4_result;

void crit_appendix4(const crit_a4_input *in, crit_a4_result *out);
/* (A4.8), (A4.9) on their own. */
double crit_a4_c_l(double lpp_m);
double crit_a4_c(double speed_kn, double t_reverse_s, double lpp_m);

/* ---- what the poster prints beside the manoeuvres ----------------------- */

/*
 * Squat, the sinkage of the midship section moving in shallow water, by
 * the ICORELS formula (PIANC, "Approach Channels - A Guide for Design",
 * 1997; after Huuska 1976), unrestricted water (K_s = 1):
 *     S = 2.4 (V_disp / L^2) Fnh^2 / sqrt(1 - Fnh^2),  Fnh = V / sqrt(g h)
 * with h = T + UKC the water depth.  NAN outside the formula's range
 * (Fnh >= 0.7, or no depth).
 */
double crit_squat_m(double disp_volume_m3, double lpp_m, double draft_m,
		    double ukc_m, double speed_mps);
#define CRIT_SQUAT_FNH_MAX 0.7

/* Draft increase of a heeled ship at the bilge, rectangular midship
 * section with the bilge radius neglected (so on the safe side):
 *     dT = (B / 2) sin(heel) - T (1 - cos(heel)) */
double crit_heel_draft_increase_m(double breadth_m, double draft_m,
				  double heel_rad);

/* The view of the sea ahead from the conning position (SOLAS V/22.1.1). */
typedef struct crit_sight {
	double eye_x_m, eye_height_m; /* forward of midships, above the keel */
	double bow_x_m;               /* the stem, forward of midships */
	double lpp_m, draft_fwd_m, draft_aft_m;
	const double *obs_x_m, *obs_height_m; /* obstructions ahead */
	int n_obs;
} crit_sight;

/* Distance ahead of the bow at which the sea surface becomes visible over
 * every obstruction ahead of the eye (the waterline follows the trim).
 * 0 when nothing hides the sea beyond the stem; INFINITY when an
 * obstruction is as high as the eye.  *blocking: the obstruction that
 * decides it, or -1. */
double crit_blind_distance_m(const crit_sight *s, int *blocking);
/* SOLAS V/22.1.1: two ship lengths or 500 m, whichever is less. */
double crit_blind_limit_m(double loa_m);

/* The same for a vessel at drafts fwd/aft: the blind distance (NAN when
 * the file has no bridge), the SOLAS limit for its length overall (Lpp
 * without one), and the obstruction that decides it (-1: none). */
double crit_vessel_blind_m(const vsl_vessel *v, double draft_fwd_m,
			   double draft_aft_m, double *limit_m, int *by);
/* Squat of condition c at its mean draft, displacement volume at sea
 * water density. */
double crit_condition_squat_m(const vsl_vessel *v, const vsl_condition *c,
			      double ukc_m, double speed_mps);

#endif
