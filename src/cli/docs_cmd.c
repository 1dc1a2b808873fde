/*
 * docs_cmd.c - `poster` (the wheelhouse poster of a vessel) and `run` (the
 * main job: simulate, assess, and write the poster beside the results).
 *
 * Both simulate every condition of the vessel file, then draw the poster
 * from the loaded condition (the file's first, "full load") and, when the
 * file has one, a ballast condition (the first that reads the engine
 * orders' ballast speeds, or the one --ballast names).  All files of one
 * command are written together or not at all (wh_out).
 */
#include "cli/cli.h"
#include "docs/docs.h"

#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef struct doc_args {
	const char *ship, *dir, *paper, *template_path, *ballast, *results;
	int formats, orientation; /* 0 the template's, 1 landscape, 2 portrait */
	double dpi;
} doc_args;

static const char *cmd_usage[2] = {
	"usage: wheelhouse poster SHIP.yaml -o DIR [-r results.json] [--paper A2]\n"
	"                         [--landscape|--portrait] [--template FILE] [--ballast CONDITION]\n"
	"                         [--format pdf,png,svg] [--dpi 150]\n",
	"usage: wheelhouse run SHIP.yaml -o DIR [--paper A2] [--landscape|--portrait]\n"
	"                      [--template FILE] [--ballast CONDITION] [--dpi 150]\n"};

static int parse_doc_args(int argc, char **argv, int is_run, doc_args *a)
{
	const char *cmd = is_run ? "run" : "poster";
	*a = (doc_args){.formats = DL_PDF | DL_PNG, .dpi = 150};
	for (int i = 1; i < argc; i++) {
		const char *o = argv[i], *val = i + 1 < argc ? argv[i + 1] : NULL;
		if (!strcmp(o, "-o") && val)
			a->dir = argv[++i];
		else if (!strcmp(o, "--paper") && val)
			a->paper = argv[++i];
		else if (!strcmp(o, "--template") && val)
			a->template_path = argv[++i];
		else if (!strcmp(o, "--ballast") && val)
			a->ballast = argv[++i];
		else if (!strcmp(o, "-r") && val && !is_run)
			a->results = argv[++i];
		else if (!strcmp(o, "--landscape"))
			a->orientation = 1;
		else if (!strcmp(o, "--portrait"))
			a->orientation = 2;
		else if (!strcmp(o, "--format") && val && !is_run) {
			if (cli_parse_formats(argv[++i], &a->formats) < 0) {
				wh_error("%s: --format takes png, pdf, svg, comma-separated "
					 "(got '%s')", cmd, val);
				return WH_EXIT_USAGE;
			}
		} else if (!strcmp(o, "--dpi") && val) {
			a->dpi = atof(argv[++i]);
			if (!(a->dpi >= 36 && a->dpi <= 600)) {
				wh_error("%s: --dpi must be 36 to 600 (got '%s')", cmd, val);
				return WH_EXIT_USAGE;
			}
		} else if (o[0] == '-' && o[1]) {
			wh_error("%s: unknown option or missing value '%s'", cmd, o);
			return WH_EXIT_USAGE;
		} else if (!a->ship) {
			a->ship = o;
		} else {
			wh_error("%s: one vessel file only (got '%s' too)", cmd, o);
			return WH_EXIT_USAGE;
		}
	}
	if (!a->ship || !a->dir) {
		fputs(cmd_usage[is_run], stderr);
		return WH_EXIT_USAGE;
	}
	double w, h;
	if (a->paper && dl_paper(a->paper, 1, &w, &h) < 0) {
		wh_error("%s: unknown paper '%s' (A0 to A5, Letter, Tabloid, or WxHmm)",
			 cmd, a->paper);
		return WH_EXIT_USAGE;
	}
	return 0;
}

doc_template *cli_template(const char *path, const char *bundled,
			   const char *kind, const doc_block_spec *specs,
			   int max_pages, wh_diag *d)
{
	char dir[4096], buf[4200];
	if (!path) {
		if (wh_data_dir("WHEELHOUSE_TEMPLATES", "templates", bundled, dir,
				sizeof dir, NULL, 0) < 0) {
			wh_diag_error(d, NULL, 0, 0, "cannot find the bundled template "
				      "'%s'; set WHEELHOUSE_TEMPLATES to the templates/ "
				      "folder", bundled);
			return NULL;
		}
		snprintf(buf, sizeof buf, "%s/%s", dir, bundled);
		path = buf;
	}
	return doc_template_load(path, kind, specs, max_pages, d);
}

/* The template: --template, else the bundled one for the orientation. */
static doc_template *load_template(const doc_args *a, wh_diag *d)
{
	return cli_template(a->template_path,
			    a->orientation == 2 ? "poster-portrait.yaml" : "poster.yaml",
			    "poster", doc_poster_blocks, 1, d);
}

/* Which simulated condition is the ballast one (-1: none). */
static int ballast_index(const cli_sim *s, const char *name, wh_diag *d)
{
	for (int i = 1; i < s->n; i++) {
		const vsl_condition *c = s->results[i].cond;
		if (name ? !strcmp(c->name, name) : c->speeds == VSL_SPEEDS_BALLAST)
			return i;
	}
	if (name)
		wh_diag_error(d, NULL, 0, 0, "no condition \"%s\" to draw as the ballast "
			      "condition (the loaded one is \"%s\")", name,
			      s->results[0].cond->name);
	return -1;
}

int cli_poster_doc(const cli_sim *s, const doc_template *t,
		   const char *ballast, double w_pt, double h_pt, dl_doc *doc,
		   wh_diag *d)
{
	int bi = ballast_index(s, ballast, d);
	if (ballast && bi < 0)
		return WH_EXIT_USAGE;
	doc_source src[2] = {{0}};
	cli_doc_source(s->v, &s->results[0], &src[0]);
	if (bi >= 0)
		cli_doc_source(s->v, &s->results[bi], &src[1]);
	doc_poster_src ps = {s->v, &src[0], bi >= 0 ? &src[1] : NULL};
	snprintf(doc->title, sizeof doc->title, "%s: wheelhouse poster", s->v->name);
	snprintf(doc->subject, sizeof doc->subject, "Manoeuvring characteristics "
		 "(IMO A.601(15) Appendix 2; ABS Guide for Vessel Maneuverability, "
		 "Appendix 7)");
	int rc = dl_fonts_init(NULL, d) < 0			 ? WH_EXIT_SOFTWARE
		 : doc_poster(doc, t, &ps, w_pt, h_pt, d) < 0 ? WH_EXIT_DATA /* the layout */
							       : WH_EXIT_OK;
	for (int i = 0; i < 2; i++)
		if (src[i].v)
			cli_doc_source_free(&src[i]);
	return rc;
}

/* Draw the poster of a simulated vessel into the output set. */
static int queue_poster(const doc_args *a, const doc_template *t,
			const cli_sim *s, int formats, wh_out *o, wh_diag *d)
{
	double w = 0, h = 0;
	int landscape = a->orientation ? a->orientation == 1 : t->landscape;
	if (a->paper || a->orientation)
		dl_paper(a->paper ? a->paper : t->paper, landscape, &w, &h);
	dl_doc doc;
	dl_doc_init(&doc, (long long)time(NULL));
	int rc = cli_poster_doc(s, t, a->ballast, w, h, &doc, d);
	if (rc == WH_EXIT_OK)
		rc = cli_render_outputs(&doc, a->dir, "poster", formats, a->dpi, o, d) == 0
			     ? WH_EXIT_OK
			     : WH_EXIT_CANTCREAT;
	dl_doc_free(&doc);
	return rc;
}

static int doc_command(int argc, char **argv, int is_run)
{
	doc_args a;
	int rc = parse_doc_args(argc, argv, is_run, &a);
	if (rc)
		return rc;
	vsl_vessel *v;
	if ((rc = cli_load(a.ship, &v)))
		return rc;
	/* the template before the simulation: a typo costs no time */
	wh_diag d;
	wh_diag_init(&d);
	doc_template *t = load_template(&a, &d);
	if (!t) {
		wh_diag_print(&d, stderr);
		wh_diag_free(&d);
		vsl_free(v);
		return WH_EXIT_DATA;
	}
	cli_sim s;
	rc = cli_sim_get(v, a.results, &s);
	wh_out o;
	wh_out_init(&o);
	int criterion = 0;
	if (rc == WH_EXIT_OK && is_run) {
		/* simulate's files, and the assessment as text */
		int bad = cli_queue_simulation(&s, a.dir, &o, &d);
		char *text = NULL;
		size_t n = 0;
		FILE *f = open_memstream(&text, &n);
		for (int i = 0; f && i < s.n; i++) {
			crit_result res;
			crit_ship ship;
			char title[512];
			snprintf(title, sizeof title, "%sassessment of \"%s\", condition "
				 "\"%s\" (simulation; port and starboard averaged, "
				 "Section 2/1)", i ? "\n" : "", v->name,
				 s.results[i].cond->name);
			cli_assess_result(&s, i, &ship, &res);
			cli_assessment_text(f, title, &ship, &res);
			if (i == 0 && res.mandatory_failed)
				criterion = 1;
		}
		if (f)
			fclose(f);
		if (!bad && text) {
			fputs(text, stdout);
			bad = cli_queue_text(&o, a.dir, "assessment.txt", text, &d);
		} else
			free(text);
		if (bad)
			rc = bad == -2 ? WH_EXIT_DATA : WH_EXIT_CANTCREAT;
	}
	if (rc == WH_EXIT_OK)
		rc = queue_poster(&a, t, &s, is_run ? DL_PDF | DL_PNG : a.formats, &o, &d);
	/* the main job: the three pilot cards, blank, on A4 */
	if (rc == WH_EXIT_OK && is_run)
		rc = cli_queue_cards(&s, (1 << CLI_N_CARDS) - 1, NULL, NULL, NULL,
				     DL_PDF | DL_PNG, a.dpi, a.dir, &o, &d);
	rc = cli_finish(&o, &d, rc);
	dl_fonts_done();
	cli_sim_free(&s);
	doc_template_free(t);
	vsl_free(v);
	if (rc == WH_EXIT_OK && criterion)
		rc = WH_EXIT_CRITERION;
	return rc;
}

int cli_cmd_poster(int argc, char **argv)
{
	return doc_command(argc, argv, 0);
}

int cli_cmd_run(int argc, char **argv)
{
	return doc_command(argc, argv, 1);
}
