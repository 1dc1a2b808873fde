/*
 * docs.h - the documents: figures of single manoeuvres (today), the
 * poster, pilot cards and report (later), all drawn into a display list.
 *
 * Documents compute no physics: they take trajectories and figures from
 * sim/ and measure/ and decide only how they look.
 */
#ifndef DOC_DOCS_H
#define DOC_DOCS_H

#include "measure/measure.h"
#include "render/render.h"
#include "vessel/vessel.h"

/* What a figure is of; documents never ask where a trajectory came from
 * (a simulation or a sea trial: DESIGN.md). */
typedef enum doc_kind {
	DOC_TURNING, DOC_ZIGZAG, DOC_PULLOUT, DOC_SPIRAL_RUN, DOC_CRASH_STOP,
	DOC_STOPPING, DOC_ENVELOPE, DOC_WILLIAMSON
} doc_kind;

typedef struct doc_run {
	const char *name;      /* results.json name: "turning_starboard" ... */
	doc_kind kind;
	const meas_traj *traj;
} doc_run;

/* A point of the steady-turn curve (yaw rate against rudder angle). */
typedef struct doc_curve_point {
	double helm_rad, r_rad_s;
	int stable;
} doc_curve_point;

/* Everything a document draws from, for one loading condition. */
typedef struct doc_source {
	const vsl_vessel *v;
	const vsl_condition *c;
	const doc_run *runs;
	int n_runs;
	const doc_curve_point *curve;  /* may be NULL */
	int n_curve;
	const char *provenance;        /* the caption's source line (markup) */
	double page_w_pt, page_h_pt;   /* a figure's page; 0: A5 landscape */
} doc_source;

/* The manoeuvres `plot` knows, as results.json names them. */
extern const char *const doc_plot_names[];

/*
 * One figure of manoeuvre `name` (turning_*, zigzag_*, pullout_*,
 * williamson_*, crash_stop: trajectories and time histories; spiral: the
 * steady-turn curve with the direct spiral; stopping: reaches against
 * approach speed; stopping_envelope: the crash stops and the envelope of
 * dead-in-water positions) on one page of `doc`.  unit_m: 185.2 (cables)
 * or 1 (metres).  0, or -1 with a message in d.
 */
int doc_plot(dl_doc *doc, const doc_source *src, const char *name,
	     double unit_m, wh_diag *d);

#endif
