/*
 * card_cmd.c - `pilot-card`: the pilot cards of a vessel, blank (the fixed
 * data printed, as the yard ships them) or filled with the condition of
 * the day from --condition NOW.yaml and/or options.  `run` writes the
 * three blank cards through cli_queue_cards().
 */
#include "cli/cli.h"
#include "docs/docs.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

const char *const cli_card_layouts[CLI_N_CARDS + 1] = {
	"imo", "abs-one-sided", "abs-double-sided", NULL};

int cli_queue_cards(const cli_sim *s, int layouts, const char *template_path,
		    const vsl_now *now, const char *paper, int formats,
		    double dpi, const char *dir, wh_out *o, wh_diag *d)
{
	int rc = WH_EXIT_OK;
	doc_source src = {0};
	if (s->n > 0 && s->results[0].n_runs > 0)
		cli_doc_source(s->v, &s->results[0], &src);
	wh_buf warned = {0}; /* one warning per missing value, not per card */
	doc_card_src cs = {s->v, src.v ? &src : NULL, now, &warned};
	for (int i = 0; i < CLI_N_CARDS && rc == WH_EXIT_OK; i++) {
		if (!(layouts & (1 << i)))
			continue;
		char file[64], base[64];
		snprintf(file, sizeof file, "pilot-card-%s.yaml", cli_card_layouts[i]);
		snprintf(base, sizeof base, "pilot-card-%s", cli_card_layouts[i]);
		doc_template *t = cli_template(template_path, file, "pilot_card",
					       doc_card_blocks, 2, d);
		if (!t) {
			rc = WH_EXIT_DATA;
			break;
		}
		double w = 0, h = 0;
		if (paper)
			dl_paper(paper, t->landscape, &w, &h);
		dl_doc doc;
		dl_doc_init(&doc, (long long)time(NULL));
		snprintf(doc.title, sizeof doc.title, "%s: pilot card", s->v->name);
		snprintf(doc.subject, sizeof doc.subject, "Pilot card (%s)",
			 i == 0 ? "IMO A.601(15) Appendix 1"
			 : i == 1 ? "ABS Guide Appendix 7 Figure 2"
				  : "ABS Guide Appendix 7 Figure 3");
		if (dl_fonts_init(NULL, d) < 0)
			rc = WH_EXIT_SOFTWARE;
		else if (doc_pilot_card(&doc, t, &cs, w, h, d) < 0)
			rc = WH_EXIT_DATA; /* a part the layout cannot hold */
		else if (cli_render_outputs(&doc, dir, base, formats, dpi, o, d) < 0)
			rc = WH_EXIT_CANTCREAT;
		dl_doc_free(&doc);
		doc_template_free(t);
	}
	if (src.v)
		cli_doc_source_free(&src);
	wh_buf_free(&warned);
	return rc;
}

/* ---- options ------------------------------------------------------------ */

typedef struct card_args {
	const char *ship, *dir, *paper, *template_path, *condition, *results;
	int layouts, formats;
	double dpi;
	vsl_now opt;  /* values given as options (they win over the file) */
} card_args;

/* A quantity option: 0, or 64 with a message. */
static int quantity(const char *opt, const char *val, wh_dim dim,
		    const char *unit, double *out)
{
	char why[128];
	if (wh_parse_quantity(val, dim, unit, out, why, sizeof why) < 0) {
		wh_error("pilot-card: %s: %s (got '%s')", opt, why, val);
		return WH_EXIT_USAGE;
	}
	return 0;
}

/* A text option, refused when longer than the field holds (a condition
 * file says the same), never cut short mid-character. */
static int text_opt(const char *opt, const char *val, char *out, size_t n)
{
	if (strlen(val) >= n) {
		wh_error("pilot-card: %s is too long (%zu bytes, at most %zu)", opt,
			 strlen(val), n - 1);
		return WH_EXIT_USAGE;
	}
	snprintf(out, n, "%s", val);
	return 0;
}

static int parse_card(int argc, char **argv, card_args *a)
{
	*a = (card_args){.layouts = 1, .formats = DL_PDF | DL_PNG, .dpi = 150};
	vsl_now_init(&a->opt);
	for (int i = 1; i < argc; i++) {
		const char *o = argv[i], *val = i + 1 < argc ? argv[i + 1] : NULL;
		int rc = -1;
		if (val) {
			rc = 0;
			if (!strcmp(o, "-o"))
				a->dir = val;
			else if (!strcmp(o, "--paper"))
				a->paper = val;
			else if (!strcmp(o, "--template"))
				a->template_path = val;
			else if (!strcmp(o, "--condition"))
				a->condition = val;
			else if (!strcmp(o, "-r"))
				a->results = val;
			else if (!strcmp(o, "--layout")) {
				a->layouts = 0;
				for (int k = 0; k < CLI_N_CARDS; k++)
					if (!strcmp(val, cli_card_layouts[k]))
						a->layouts = 1 << k;
				if (!strcmp(val, "all"))
					a->layouts = (1 << CLI_N_CARDS) - 1;
				if (!a->layouts) {
					wh_error("pilot-card: --layout takes imo, abs-one-sided, "
						 "abs-double-sided or all (got '%s')", val);
					return WH_EXIT_USAGE;
				}
			} else if (!strcmp(o, "--format")) {
				if (cli_parse_formats(val, &a->formats) < 0) {
					wh_error("pilot-card: --format takes png, pdf, svg, "
						 "comma-separated (got '%s')", val);
					return WH_EXIT_USAGE;
				}
			} else if (!strcmp(o, "--dpi")) {
				a->dpi = atof(val);
				if (!(a->dpi >= 36 && a->dpi <= 600)) {
					wh_error("pilot-card: --dpi must be 36 to 600 (got '%s')", val);
					return WH_EXIT_USAGE;
				}
			} else if (!strcmp(o, "--draft-fwd"))
				rc = quantity(o, val, WH_DIM_LENGTH, "m", &a->opt.draft_fwd_m);
			else if (!strcmp(o, "--draft-aft"))
				rc = quantity(o, val, WH_DIM_LENGTH, "m", &a->opt.draft_aft_m);
			else if (!strcmp(o, "--draft-mid"))
				rc = quantity(o, val, WH_DIM_LENGTH, "m", &a->opt.draft_mid_m);
			else if (!strcmp(o, "--displacement"))
				rc = quantity(o, val, WH_DIM_MASS, "t", &a->opt.displacement_kg);
			else if (!strcmp(o, "--air-draft"))
				rc = quantity(o, val, WH_DIM_LENGTH, "m", &a->opt.air_draft_m);
			else if (!strcmp(o, "--gyro-error"))
				rc = quantity(o, val, WH_DIM_ANGLE, "deg", &a->opt.gyro_error_rad);
			else if (!strcmp(o, "--agent"))
				rc = text_opt(o, val, a->opt.agent, sizeof a->opt.agent);
			else if (!strcmp(o, "--port"))
				rc = text_opt(o, val, a->opt.port, sizeof a->opt.port);
			else if (!strcmp(o, "--date"))
				rc = text_opt(o, val, a->opt.date, sizeof a->opt.date);
			else if (!strcmp(o, "--problems"))
				rc = text_opt(o, val, a->opt.problems, sizeof a->opt.problems);
			else if (!strcmp(o, "--remarks"))
				rc = text_opt(o, val, a->opt.remarks, sizeof a->opt.remarks);
			else if (!strcmp(o, "--anchors-ready")) {
				if (strcmp(val, "yes") && strcmp(val, "no")) {
					wh_error("pilot-card: --anchors-ready takes yes or no "
						 "(got '%s')", val);
					return WH_EXIT_USAGE;
				}
				a->opt.anchors_ready = !strcmp(val, "yes");
			} else
				rc = -1;
			if (rc > 0)
				return rc;
			if (rc == 0) {
				i++;
				continue;
			}
		}
		if (o[0] == '-' && o[1]) {
			wh_error("pilot-card: unknown option or missing value '%s'", o);
			return WH_EXIT_USAGE;
		} else if (!a->ship) {
			a->ship = o;
		} else {
			wh_error("pilot-card: one vessel file only (got '%s' too)", o);
			return WH_EXIT_USAGE;
		}
	}
	if (!a->ship || !a->dir) {
		fprintf(stderr, "usage: wheelhouse pilot-card SHIP.yaml -o DIR "
			"[--layout imo|abs-one-sided|abs-double-sided|all]\n"
			"       [--condition NOW.yaml] [--draft-fwd M] [--draft-aft M] "
			"[--draft-mid M]\n       [--displacement T] [--air-draft M] "
			"[--gyro-error DEG] [--anchors-ready yes|no]\n       [--agent TEXT] "
			"[--port TEXT] [--date TEXT] [--problems TEXT] [--remarks TEXT]\n"
			"       [--paper A4|Letter] [--template FILE] [-r results.json] "
			"[--format pdf,png,svg] [--dpi 150]\n");
		return WH_EXIT_USAGE;
	}
	double w, h;
	if (a->paper && dl_paper(a->paper, 0, &w, &h) < 0) {
		wh_error("pilot-card: unknown paper '%s' (A4, Letter, ... or WxHmm)",
			 a->paper);
		return WH_EXIT_USAGE;
	}
	if (a->template_path && (a->layouts & (a->layouts - 1))) {
		wh_error("pilot-card: --template draws one layout; drop --layout all");
		return WH_EXIT_USAGE;
	}
	return 0;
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

int cli_cmd_pilot_card(int argc, char **argv)
{
	card_args a;
	int rc = parse_card(argc, argv, &a);
	if (rc)
		return rc;
	vsl_vessel *v;
	if ((rc = cli_load(a.ship, &v)))
		return rc;
	wh_diag d;
	wh_diag_init(&d);
	vsl_now now;
	vsl_now_init(&now);
	FILE *cf = a.condition ? fopen(a.condition, "r") : NULL;
	if (a.condition && !cf) {
		wh_diag_error(&d, NULL, 0, 0, "cannot read the condition file '%s': %s",
			      a.condition, strerror(errno));
		rc = WH_EXIT_NOINPUT;
	} else if (cf) {
		fclose(cf);
		if (vsl_now_read(a.condition, &now, &d) < 0)
			rc = WH_EXIT_DATA;
	}
	/* the options over the file, then one check: a message names the
	 * file's line or the option a value came from */
	if (rc == 0) {
		merge(&now, &a.opt);
		if (vsl_now_check(v, &now, &d) < 0)
			rc = WH_EXIT_DATA;
	}
	if (rc) {
		wh_diag_print(&d, stderr);
		wh_diag_free(&d);
		vsl_free(v);
		return rc;
	}
	cli_sim s;
	rc = cli_sim_get(v, a.results, &s);
	wh_out o;
	wh_out_init(&o);
	if (rc == WH_EXIT_OK)
		rc = cli_queue_cards(&s, a.layouts, a.template_path,
				     vsl_now_given(&now) ? &now : NULL, a.paper, a.formats,
				     a.dpi, a.dir, &o, &d);
	rc = cli_finish(&o, &d, rc);
	dl_fonts_done();
	cli_sim_free(&s);
	vsl_free(v);
	return rc;
}
