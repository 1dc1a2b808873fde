/*
 * trials.h - sea-trial data: the Appendix 5 reporting forms (and, later,
 * recordings in CSV and NMEA 0183 with the Appendix 6 current correction).
 *
 * A form holds the measured values a surveyor or a shipyard reports (Guide
 * Appendix 5, forms 1 and 2): ship data and, per manoeuvre, the port and
 * starboard results in ship lengths or degrees.  Values not reported are
 * NAN.  The loader checks every value and reports problems with
 * file:line:col like the vessel file.
 */
#ifndef TRL_TRIALS_H
#define TRL_TRIALS_H

#include "core/core.h"
#include "measure/measure.h"

enum { TRL_STBD = 0, TRL_PORT = 1 };

typedef struct trl_form {
	char *path;
	int by_shipyard;          /* 0: form 1 (surveyor), 1: form 2 (shipyard) */
	char surveyor[64];        /* form 1 */
	char shipyard[64];        /* form 2 */
	char representative[64];  /* form 2 */
	char trial_date[32];      /* as written, ISO 8601 checked */
	char signature[128];      /* the signature line text */

	/* ship data */
	char ship_name[64];
	char ship_type[32];       /* as vessel files spell it (vlcc ...) */
	double lpp_m, breadth_m, draft_m, cb, displacement_kg;
	double approach_speed_mps;
	double trim_m;            /* NAN when not given */
	char rudder_type[48], propeller_type[48], engine_type[32];
	int n_rudders, n_propellers; /* 0 when not given */
	double rudder_area_m2;    /* total; NAN when not given */
	int low_powered_large;    /* (2.14): TR < 20 L allowed */

	/* measured values, [TRL_STBD] and [TRL_PORT]; NAN = not reported */
	double td_L[2], ad_L[2];                 /* turning circle, in L */
	double os10_1_deg[2], os10_2_deg[2];     /* 10/10 zig-zag */
	double l10_L[2];                         /* distance to 10 deg, in L */
	double os20_1_deg[2];                    /* 20/20 zig-zag */
	int pullout_stable;                      /* 1 stable, 0 unstable, -1 n/a */
	double residual_rad_s[2];                /* pull-out, if reported */
	double hr_L, tr_L;                       /* crash stop */
	double loop_width_deg;                   /* NAN when no spiral */
	char spiral_type[16];                    /* inverse|simplified|direct|"" */
} trl_form;

/* Load and validate a form; NULL with every problem in *d. */
trl_form *trl_form_load(const char *path, wh_diag *d);
trl_form *trl_form_load_text(const char *path, const char *text, size_t len,
			     wh_diag *d);
void trl_form_free(trl_form *f);
/* The form's reported values as Figures (exact: as written), for the
 * criteria: turning, zig-zags, pull-out, crash stop, and the spiral's
 * stability and loop width.  Free with meas_figures_free. */
void trl_form_figures(const trl_form *f, meas_figures *out);

#endif
