/*
 * docs.h - the documents: figures of single manoeuvres (today), the
 * poster, pilot cards and report (later), all drawn into a display list.
 *
 * Documents compute no physics: they take trajectories and figures from
 * sim/ and measure/ and decide only how they look.
 */
#ifndef DOC_DOCS_H
#define DOC_DOCS_H

#include "render/render.h"
#include "sim/sim.h"

/* The manoeuvres `plot` knows, as results.json names them. */
extern const char *const doc_plot_names[];

/*
 * One figure of manoeuvre `name` of condition r (turning_*, zigzag_*,
 * pullout_*, williamson_*, crash_stop: trajectories and time histories;
 * spiral: the steady-turn curve with the direct spiral; stopping: reaches
 * against approach speed; stopping_envelope: the crash stops and the
 * envelope of dead-in-water positions) on one page of `doc`.
 * unit_m: 185.2 (cables) or 1 (metres).  0, or -1 with a message in d.
 */
int doc_plot(dl_doc *doc, const vsl_vessel *v, const sim_result *r,
	     const char *name, double unit_m, wh_diag *d);

#endif
