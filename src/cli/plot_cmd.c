/*
 * plot_cmd.c - `plot`: one figure of one manoeuvre, as PNG, PDF and/or SVG,
 * for a user's own report (and the look of every figure the documents
 * use).
 */
#include "cli/cli.h"
#include "docs/docs.h"

#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef struct plot_args {
	const char *ship, *dir, *manoeuvre, *condition, *paper;
	int formats, portrait;
	double dpi, unit_m;
} plot_args;

int cli_parse_formats(const char *s, int *out)
{
	*out = 0;
	char buf[64];
	snprintf(buf, sizeof buf, "%s", s);
	for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
		if (!strcmp(tok, "png"))
			*out |= DL_PNG;
		else if (!strcmp(tok, "pdf"))
			*out |= DL_PDF;
		else if (!strcmp(tok, "svg"))
			*out |= DL_SVG;
		else
			return -1;
	}
	return *out ? 0 : -1;
}

static int known(const char *name)
{
	for (int i = 0; doc_plot_names[i]; i++)
		if (!strcmp(doc_plot_names[i], name))
			return 1;
	return 0;
}

static int parse_plot(int argc, char **argv, plot_args *a)
{
	*a = (plot_args){.formats = DL_PNG | DL_PDF, .dpi = 150, .unit_m = WH_CABLE_M};
	for (int i = 1; i < argc; i++) {
		const char *o = argv[i], *val = i + 1 < argc ? argv[i + 1] : NULL;
		if (!strcmp(o, "-o") && val)
			a->dir = argv[++i];
		else if (!strcmp(o, "--manoeuvre") && val)
			a->manoeuvre = argv[++i];
		else if (!strcmp(o, "--condition") && val)
			a->condition = argv[++i];
		else if (!strcmp(o, "--format") && val) {
			if (cli_parse_formats(argv[++i], &a->formats) < 0) {
				wh_error("plot: --format takes png, pdf, svg, comma-separated "
					 "(got '%s')",
					 val);
				return WH_EXIT_USAGE;
			}
		} else if (!strcmp(o, "--dpi") && val) {
			a->dpi = atof(argv[++i]);
			if (!(a->dpi >= 36 && a->dpi <= 1200)) {
				wh_error("plot: --dpi must be 36 to 1200 (got '%s')", val);
				return WH_EXIT_USAGE;
			}
		} else if (!strcmp(o, "--units") && val) {
			const char *u = argv[++i];
			if (strcmp(u, "cables") && strcmp(u, "m")) {
				wh_error("plot: --units takes cables or m (got '%s')", u);
				return WH_EXIT_USAGE;
			}
			a->unit_m = strcmp(u, "m") ? WH_CABLE_M : 1;
		} else if (!strcmp(o, "--paper") && val) {
			a->paper = argv[++i];
		} else if (!strcmp(o, "--portrait")) {
			a->portrait = 1;
		} else if (o[0] == '-' && o[1]) {
			wh_error("plot: unknown option or missing value '%s'", o);
			return WH_EXIT_USAGE;
		} else if (!a->ship) {
			a->ship = o;
		} else {
			wh_error("plot: one vessel file only (got '%s' too)", o);
			return WH_EXIT_USAGE;
		}
	}
	if (!a->ship || !a->dir || !a->manoeuvre) {
		fprintf(stderr, "usage: wheelhouse plot SHIP.yaml --manoeuvre NAME -o DIR "
				"[--condition NAME] [--format png,pdf,svg] [--dpi N] "
				"[--units cables|m] [--paper A4] [--portrait]\n");
		return WH_EXIT_USAGE;
	}
	double w, h;
	if (a->paper && dl_paper(a->paper, !a->portrait, &w, &h) < 0) {
		wh_error("plot: unknown paper '%s' (A0 to A5, Letter, Tabloid, or "
			 "WxHmm)",
			 a->paper);
		return WH_EXIT_USAGE;
	}
	if (!known(a->manoeuvre)) {
		wh_error("plot: no manoeuvre '%s'; one of:", a->manoeuvre);
		for (int i = 0; doc_plot_names[i]; i++)
			fprintf(stderr, "  %s\n", doc_plot_names[i]);
		return WH_EXIT_USAGE;
	}
	return 0;
}

static doc_kind kind_of(sim_kind k)
{
	switch (k) {
	case SIM_TURNING: return DOC_TURNING;
	case SIM_ZIGZAG: return DOC_ZIGZAG;
	case SIM_PULLOUT: return DOC_PULLOUT;
	case SIM_SPIRAL: return DOC_SPIRAL_RUN;
	case SIM_CRASH_STOP: return DOC_CRASH_STOP;
	case SIM_STOPPING: return DOC_STOPPING;
	case SIM_ENVELOPE: return DOC_ENVELOPE;
	default: return DOC_WILLIAMSON;
	}
}

void cli_doc_source(const vsl_vessel *v, const sim_result *r, doc_source *src)
{
	doc_run *runs = wh_xcalloc((size_t)(r->n_runs ? r->n_runs : 1), sizeof *runs);
	for (int i = 0; i < r->n_runs; i++)
		runs[i] = (doc_run){r->runs[i].name, kind_of(r->runs[i].kind),
				    &r->runs[i].traj};
	doc_curve_point *curve =
		wh_xcalloc((size_t)(r->curve.n ? r->curve.n : 1), sizeof *curve);
	for (int i = 0; i < r->curve.n; i++)
		curve[i] = (doc_curve_point){r->curve.p[i].helm_rad,
					     r->curve.p[i].r_rad_s,
					     r->curve.p[i].stable};
	*src = (doc_source){.v = v, .c = r->cond, .runs = runs,
			    .n_runs = r->n_runs, .curve = curve,
			    .n_curve = r->curve.n,
			    .neutral_helm_rad = r->neutral_helm_rad,
			    .provenance = "Simulation with the 3-DOF model of the ABS "
					  "Guide, Appendices 1 and 3 (wheelhouse " WH_VERSION ")."};
}

void cli_doc_source_free(doc_source *src)
{
	free((void *)src->runs);
	free((void *)src->curve);
	memset(src, 0, sizeof *src);
}

/* Render doc's first page in every format asked for into the output set. */
int cli_render_outputs(const dl_doc *doc, const char *dir, const char *base,
		       int formats, double dpi, wh_out *o, wh_diag *d)
{
	static const struct {
		int f;
		const char *ext;
	} kinds[] = {{DL_PNG, "png"}, {DL_PDF, "pdf"}, {DL_SVG, "svg"}};
	if (wh_mkdirs(dir, d) < 0)
		return -1;
	for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
		if (!(formats & kinds[k].f))
			continue;
		/* a PNG and an SVG per page: BASE.png, or BASE-1.png,
		 * BASE-2.png ...; one PDF of all pages */
		int pages = kinds[k].f == DL_PDF ? 1 : doc->n_pages;
		for (int pg = 0; pg < pages; pg++) {
			unsigned char *bytes;
			size_t n;
			dl_doc one = *doc; /* page pg alone, for the SVG */
			one.pages = doc->pages + pg;
			one.n_pages = 1;
			int rc = kinds[k].f == DL_PNG
					 ? dl_render_png(doc, pg, dpi, &bytes, &n, d)
				 : kinds[k].f == DL_SVG
					 ? dl_render_vector(&one, DL_SVG, &bytes, &n, d)
					 : dl_render_vector(doc, DL_PDF, &bytes, &n, d);
			if (rc < 0)
				return -1;
			char path[4096];
			if (pages > 1)
				snprintf(path, sizeof path, "%s/%s-%d.%s", dir, base, pg + 1,
					 kinds[k].ext);
			else
				snprintf(path, sizeof path, "%s/%s.%s", dir, base, kinds[k].ext);
			rc = wh_out_add(o, path, bytes, n, d);
			free(bytes);
			if (rc < 0)
				return -1;
		}
	}
	return 0;
}

int cli_cmd_plot(int argc, char **argv)
{
	plot_args a;
	int rc = parse_plot(argc, argv, &a);
	if (rc)
		return rc;
	vsl_vessel *v;
	if ((rc = cli_load(a.ship, &v)))
		return rc;
	const vsl_condition *c = a.condition ? vsl_condition_by_name(v, a.condition)
					     : &v->conditions[0];
	if (!c) {
		wh_error("plot: no condition \"%s\" in '%s'", a.condition, a.ship);
		vsl_free(v);
		return WH_EXIT_USAGE;
	}
	wh_diag d;
	wh_diag_init(&d);
	hyd_model m;
	sim_ctx x;
	sim_result r = {0};
	dl_doc doc;
	dl_doc_init(&doc, (long long)time(NULL));
	snprintf(doc.title, sizeof doc.title, "%s: %s", v->name, a.manoeuvre);
	wh_out o;
	wh_out_init(&o);
	rc = WH_EXIT_SOFTWARE;
	if (hyd_build(v, c, &m, &d) == 0) {
		if (sim_ctx_init(&x, v, c, &m, &d) == 0) {
			doc_source src = {0};
			if (sim_condition(&x, &r) == 0)
				cli_doc_source(v, &r, &src);
			if (a.paper)
				dl_paper(a.paper, !a.portrait, &src.page_w_pt,
					 &src.page_h_pt);
			if (src.v && dl_fonts_init(NULL, &d) == 0 &&
			    doc_plot(&doc, &src, a.manoeuvre, a.unit_m, &d) == 0) {
				rc = cli_render_outputs(&doc, a.dir, a.manoeuvre, a.formats,
							a.dpi, &o, &d) == 0 &&
						     wh_out_commit(&o, &d) == 0
					     ? WH_EXIT_OK
					     : WH_EXIT_CANTCREAT;
			}
			cli_doc_source_free(&src);
			sim_ctx_free(&x);
		}
		hyd_free(&m);
	}
	wh_out_abort(&o);
	wh_diag_print(&d, stderr);
	wh_diag_free(&d);
	dl_doc_free(&doc);
	sim_result_free(&r);
	dl_fonts_done();
	vsl_free(v);
	return rc;
}
