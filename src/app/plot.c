/*
 * plot.c - `plot`: one figure of one manoeuvre, as PNG, PDF and/or SVG,
 * for a user's own report (and the look of every figure the documents
 * use).  The names are the manoeuvre table's (meas_plot_name).
 */
#include "app/app.h"

#include <stdlib.h>
#include <string.h>
#include <time.h>

int app_plot_known(const char *name)
{
	char n[64];
	for (int i = 0; meas_plot_name(i, n, sizeof n) == 0; i++)
		if (!strcmp(n, name))
			return 1;
	return 0;
}

int app_plot_cmd(const app_plot_opts *a)
{
	if (!app_plot_known(a->manoeuvre)) { /* a usage error: before any work */
		wh_error("plot: no manoeuvre '%s'; one of:", a->manoeuvre);
		char name[64];
		for (int i = 0; meas_plot_name(i, name, sizeof name) == 0; i++)
			fprintf(stderr, "  %s\n", name);
		return WH_EXIT_USAGE;
	}
	vsl_vessel *v;
	int rc = app_load(a->ship, &v);
	if (rc)
		return rc;
	const vsl_condition *c = a->condition ? vsl_condition_by_name(v, a->condition)
					      : &v->conditions[0];
	if (!c) {
		char names[400];
		vsl_condition_names(v, names, sizeof names);
		wh_error("plot: no condition \"%s\" in '%s' (its conditions are %s)",
			 a->condition, a->ship, names);
		vsl_free(v);
		return WH_EXIT_USAGE;
	}
	app_sim s;
	rc = app_simulate_one(v, c, &s);
	wh_diag d;
	wh_diag_init(&d);
	dl_doc doc;
	dl_doc_init(&doc, (long long)time(NULL));
	snprintf(doc.title, sizeof doc.title, "%s: %s", v->name, a->manoeuvre);
	wh_out o;
	wh_out_init(&o);
	if (rc == WH_EXIT_OK) {
		rc = WH_EXIT_SOFTWARE;
		doc_source src;
		app_doc_source(&s, 0, &src);
		if (a->paper)
			dl_paper(a->paper, !a->portrait, &src.page_w_pt, &src.page_h_pt);
		if (dl_fonts_init(NULL, &d) == 0 &&
		    doc_plot(&doc, &src, a->manoeuvre, a->unit_m, &d) == 0)
			rc = dl_render_files(&doc, a->dir, a->manoeuvre, a->formats, a->dpi,
					     &o, &d) == 0
				     ? WH_EXIT_OK
				     : WH_EXIT_CANTCREAT;
		app_doc_source_free(&src);
	}
	rc = app_finish(&o, &d, rc);
	dl_doc_free(&doc);
	app_sim_free(&s);
	dl_fonts_done();
	vsl_free(v);
	return rc;
}
