/*
 * cards.c - `pilot-card`: the pilot cards of a vessel, blank (the fixed
 * data printed, as the yard ships them) or filled with the condition of
 * the day from a condition file and/or options (which win).  `run` writes
 * the three blank cards through app_queue_cards().
 */
#include "app/app.h"

#include <stdlib.h>
#include <string.h>
#include <time.h>

const char *const app_card_layouts[APP_N_CARDS + 1] = {
	"imo", "abs-one-sided", "abs-double-sided", NULL};

int app_batch_finish(dl_batch *b, int rc, wh_out *o, wh_diag *d)
{
	if (dl_batch_finish(b, rc == WH_EXIT_OK ? o : NULL, d) < 0)
		rc = WH_EXIT_CANTCREAT;
	return rc;
}

int app_queue_cards(const app_sim *s, int layouts, const char *template_path,
		    const vsl_now *now, const char *paper, int formats,
		    double dpi, const char *dir, wh_out *o, wh_diag *d)
{
	dl_batch *b = dl_batch_new(dl_jobs());
	int rc = app_batch_cards(s, layouts, template_path, now, paper, formats,
				 dpi, dir, b, d);
	return app_batch_finish(b, rc, o, d);
}

int app_card_doc(const app_sim *s, const doc_card_src *cs, int layout,
		 const char *template_path, const char *paper, dl_doc *doc,
		 wh_diag *d)
{
	char file[64];
	snprintf(file, sizeof file, "pilot-card-%s.yaml", app_card_layouts[layout]);
	doc_template *t = app_template(template_path, file, "pilot_card",
				       doc_card_blocks, 2, d);
	if (!t)
		return d->unreadable ? WH_EXIT_NOINPUT : WH_EXIT_DATA;
	int rc = WH_EXIT_OK;
	double w = 0, h = 0;
	if (paper)
		dl_paper(paper, t->landscape, &w, &h);
	snprintf(doc->title, sizeof doc->title, "%s: pilot card", s->v->name);
	snprintf(doc->subject, sizeof doc->subject, "Pilot card (%s)",
		 layout == 0 ? "IMO A.601(15) Appendix 1"
		 : layout == 1 ? "ABS Guide Appendix 7 Figure 2"
			       : "ABS Guide Appendix 7 Figure 3");
	if (dl_fonts_init(NULL, d) < 0)
		rc = WH_EXIT_SOFTWARE;
	else if (doc_pilot_card(doc, t, cs, w, h, d) < 0)
		rc = WH_EXIT_DATA; /* a part the layout cannot hold */
	if (rc == WH_EXIT_OK && s->caveat[0])
		doc_stamp(doc, s->caveat);
	doc_template_free(t);
	return rc;
}

int app_batch_cards(const app_sim *s, int layouts, const char *template_path,
		    const vsl_now *now, const char *paper, int formats,
		    double dpi, const char *dir, dl_batch *b, wh_diag *d)
{
	int rc = WH_EXIT_OK;
	doc_source src = {0};
	if (s->n > 0 && s->results[0].n_runs > 0)
		app_doc_source(s, 0, &src);
	wh_buf warned = {0}; /* one warning per missing value, not per card */
	doc_card_src cs = {s->v, src.v ? &src : NULL, now, &warned};
	for (int i = 0; i < APP_N_CARDS && rc == WH_EXIT_OK; i++) {
		if (!(layouts & (1 << i)))
			continue;
		char base[64];
		snprintf(base, sizeof base, "pilot-card-%s", app_card_layouts[i]);
		dl_doc doc;
		dl_doc_init(&doc, (long long)time(NULL));
		rc = app_card_doc(s, &cs, i, template_path, paper, &doc, d);
		if (rc == WH_EXIT_OK)
			dl_batch_add(b, &doc, dir, base, formats, dpi);
		dl_doc_free(&doc);
	}
	if (src.v)
		app_doc_source_free(&src);
	wh_buf_free(&warned);
	return rc;
}

/* The options' values over the file's. */
static void merge(vsl_now *n, const vsl_now *o)
{
	double *dn[] = {&n->draft_fwd_m, &n->draft_aft_m, &n->draft_mid_m,
			&n->displacement_kg, &n->air_draft_m, &n->gyro_error_rad};
	const double *dov[] = {&o->draft_fwd_m, &o->draft_aft_m, &o->draft_mid_m,
			       &o->displacement_kg, &o->air_draft_m, &o->gyro_error_rad};
	for (size_t i = 0; i < sizeof dn / sizeof dn[0]; i++)
		if (*dov[i] == *dov[i]) { /* not NAN */
			*dn[i] = *dov[i];
			n->mark[i] = (vsl_mark){0, 0}; /* an option's, not the file's */
		}
	char *tn[] = {n->agent, n->port, n->date, n->problems, n->remarks};
	const char *to[] = {o->agent, o->port, o->date, o->problems, o->remarks};
	size_t tz[] = {sizeof n->agent, sizeof n->port, sizeof n->date,
		       sizeof n->problems, sizeof n->remarks};
	for (size_t i = 0; i < 5; i++)
		if (to[i][0])
			snprintf(tn[i], tz[i], "%s", to[i]);
	if (o->anchors_ready >= 0)
		n->anchors_ready = o->anchors_ready;
}

/* Does --paper suit every layout asked for (dl_paper_fits)?  0, or an
 * exit code with the message said; before any work. */
static int check_paper(const app_card_opts *a, wh_diag *d)
{
	if (!a->paper)
		return 0;
	for (int i = 0; i < APP_N_CARDS; i++) {
		if (!(a->layouts & (1 << i)))
			continue;
		char file[64], why[300];
		snprintf(file, sizeof file, "pilot-card-%s.yaml", app_card_layouts[i]);
		doc_template *t = app_template(a->template_path, file, "pilot_card",
					       doc_card_blocks, 2, d);
		if (!t)
			return d->unreadable ? WH_EXIT_NOINPUT : WH_EXIT_DATA;
		double w, h;
		int bad = dl_paper(a->paper, t->landscape, &w, &h) == 0 &&
			  doc_paper_check(t, w, h, why, sizeof why) < 0;
		doc_template_free(t);
		if (bad) {
			wh_diag_error(d, NULL, 0, 0, "pilot-card: --paper %s %s",
				      a->paper, why);
			return WH_EXIT_USAGE;
		}
	}
	return 0;
}

int app_pilot_card_cmd(const app_card_opts *a)
{
	vsl_vessel *v;
	int rc = app_load(a->ship, &v);
	if (rc)
		return rc;
	wh_diag d;
	wh_diag_init(&d);
	rc = check_paper(a, &d);
	vsl_now now;
	vsl_now_init(&now);
	/* opened once, by the loader: a FIFO or a pipe works */
	if (rc == 0 && a->condition && vsl_now_read(a->condition, &now, &d) < 0)
		rc = d.unreadable ? WH_EXIT_NOINPUT : WH_EXIT_DATA;
	/* the options over the file, then one check: a message names the
	 * file's line or the option a value came from */
	if (rc == 0) {
		merge(&now, &a->opt);
		if (vsl_now_check(v, &now, &d) < 0)
			rc = WH_EXIT_DATA;
	}
	if (rc) {
		wh_diag_print(&d, stderr);
		wh_diag_free(&d);
		vsl_free(v);
		return rc;
	}
	app_sim s;
	rc = app_sim_get(v, a->results, a->force, a->quiet, &s);
	wh_out o;
	wh_out_init(&o, a->dir, 0);
	if (rc == WH_EXIT_OK)
		rc = app_queue_cards(&s, a->layouts, a->template_path,
				     vsl_now_given(&now) ? &now : NULL, a->paper, a->formats,
				     a->dpi, a->dir, &o, &d);
	rc = app_finish(&o, &d, rc, a->quiet);
	dl_fonts_done();
	app_sim_free(&s);
	vsl_free(v);
	return rc;
}
