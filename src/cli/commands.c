/*
 * commands.c - the subcommands: simulate, bench, help.
 *
 * Every command loads and checks all its input before it writes anything,
 * and writes all its files through one wh_out set, so a failed run leaves
 * the previous outputs as they were.
 */
#include "cli/cli.h"
#include "docs/docs.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

typedef struct cmd_help {
	const char *name, *usage, *text;
} cmd_help;

static const cmd_help helps[] = {
	{"run", "wheelhouse run SHIP.yaml -o DIR [--paper A2] [--landscape|--portrait]\n"
		"       [--template FILE] [--ballast CONDITION] [--dpi 150]",
	 "The main job: simulate every condition (as 'simulate'), assess it\n"
	 "(as 'assess', also into DIR/assessment.txt), draw the wheelhouse\n"
	 "poster (as 'poster') and the three blank pilot cards (as\n"
	 "'pilot-card') into DIR, all files together or none.\n"
	 "Exit 1 when a mandatory criterion fails (full load); the files are\n"
	 "written all the same.\n"},
	{"pilot-card", "wheelhouse pilot-card SHIP.yaml -o DIR [--layout imo|abs-one-sided|abs-double-sided|all]\n"
		       "       [--condition NOW.yaml] [--draft-fwd M] [--draft-aft M] [--draft-mid M]\n"
		       "       [--displacement T] [--air-draft M] [--gyro-error DEG] [--anchors-ready yes|no]\n"
		       "       [--agent TEXT] [--port TEXT] [--date TEXT] [--problems TEXT] [--remarks TEXT]\n"
		       "       [--paper A4|Letter] [--template FILE] [-r results.json] [--format pdf,png,svg]",
	 "Draw the pilot card: the IMO A.601(15) card (default), or the Guide's\n"
	 "one-sided or double-sided card (Appendix 7 Figures 2 and 3), into\n"
	 "DIR/pilot-card-LAYOUT.pdf and .png (-1.png, -2.png for two pages).\n"
	 "Blank, the fixed data printed; filled with the condition of the day\n"
	 "from --condition NOW.yaml and the options (which win).  A value out\n"
	 "of range for the vessel is refused (exit 65) and nothing is written.\n"},
	{"poster", "wheelhouse poster SHIP.yaml -o DIR [-r results.json] [--paper A2]\n"
		   "       [--landscape|--portrait] [--template FILE] [--ballast CONDITION]\n"
		   "       [--format pdf,png,svg] [--dpi 150]",
	 "Draw the wheelhouse poster (IMO A.601(15) Appendix 2, the Guide's\n"
	 "Appendix 7) into DIR/poster.pdf and .png, from a fresh simulation or\n"
	 "from the results.json of 'simulate' or 'run' and the CSVs beside it.\n"
	 "The layout and every word come from templates/poster.yaml (or\n"
	 "poster-portrait.yaml with --portrait, or --template FILE).  The\n"
	 "ballast parts draw the first condition with 'speeds: ballast', or\n"
	 "the one --ballast names.  What the vessel file lacks prints as a\n"
	 "blank field, with a warning naming it.\n"},
	{"simulate", "wheelhouse simulate SHIP.yaml -o DIR",
	 "Simulate every standard manoeuvre of every loading condition with the\n"
	 "Guide's model and write DIR/results.json and one CSV time history per\n"
	 "manoeuvre under DIR/<condition>/.  Files are replaced atomically.\n"
	 "Exit 65 on bad input (nothing is written), 70 on a solver failure.\n"},
	{"assess", "wheelhouse assess SHIP.yaml [-r results.json] [--side S] [--json]\n"
		   "       wheelhouse assess --form FORM.yaml [--json]",
	 "Evaluate every criterion of the Guide's Section 2 (Appendix 1 Table 11):\n"
	 "port and starboard averaged, the ratings Rtd, Rta10, Rta20, Rta, Rti,\n"
	 "Rts, the overall rating (1.1), the MAN / MAN-A notation and whether\n"
	 "the sister-vessel waiver is open.  The figures come from a fresh\n"
	 "simulation, from -r results.json, or from an Appendix 5 form.\n"
	 "--side starboard|port evaluates one side only (the Guide's Appendix 1\n"
	 "Table 11 is the starboard side of its Tables 5-10).\n"
	 "Exit 1 when a mandatory criterion fails (full load).\n"},
	{"check", "wheelhouse check SHIP.yaml [--json]",
	 "The early-design picture without simulation: the vessel file checked,\n"
	 "Appendix 4 turning elements (A4.1)-(A4.5) with a warning for every\n"
	 "parameter outside its Table 1, the stopping track-reach bounds\n"
	 "(A4.6)-(A4.9), and the linear straight-line stability analysis of\n"
	 "Appendix 3 ((A3.46), (A3.47), (A3.51), A3/2.9).\n"},
	{"plot", "wheelhouse plot SHIP.yaml --manoeuvre NAME -o DIR [--condition C]\n"
		 "       [--format png,pdf,svg] [--dpi 150] [--units cables|m]\n"
		 "       [--paper A5|A4|A3|...|Letter|Tabloid|WxHmm] [--portrait]",
	 "Draw one figure of one manoeuvre: turning_starboard, turning_port,\n"
	 "zigzag_10_starboard ... (results.json names), spiral, stopping,\n"
	 "stopping_envelope, williamson_starboard, williamson_port, crash_stop.\n"
	 "Writes DIR/NAME.png (at --dpi) and/or .pdf, .svg, on A5 landscape\n"
	 "unless --paper says otherwise.\n"},
	{"bench", "wheelhouse bench SHIP.yaml",
	 "Run the manoeuvre set of every condition and print, per manoeuvre,\n"
	 "wall time, CVODE steps, right-hand-side and root evaluations.\n"},
	{"help", "wheelhouse help [SUBCOMMAND]",
	 "Show the usage of wheelhouse or of one subcommand.\n"},
};
#define N_HELPS (int)(sizeof helps / sizeof helps[0])

void cli_usage(FILE *f)
{
	fprintf(f, "usage: wheelhouse [--version] [--help] SUBCOMMAND [ARGS]\n\n"
		   "Manoeuvring documents after IMO MSC.137(76), A.601(15) and the\n"
		   "ABS Guide for Vessel Maneuverability.\n\nsubcommands:\n");
	for (int i = 0; i < N_HELPS; i++)
		fprintf(f, "  %s\n", helps[i].usage);
	fprintf(f, "\n'wheelhouse help SUBCOMMAND' tells more.\n");
}

int cli_cmd_help(int argc, char **argv)
{
	if (argc < 2) {
		cli_usage(stdout);
		return WH_EXIT_OK;
	}
	for (int i = 0; i < N_HELPS; i++)
		if (!strcmp(argv[1], helps[i].name)) {
			printf("usage: %s\n\n%s", helps[i].usage, helps[i].text);
			return WH_EXIT_OK;
		}
	wh_error("no subcommand '%s' (see 'wheelhouse --help')", argv[1]);
	return WH_EXIT_USAGE;
}

int cli_load(const char *path, vsl_vessel **out)
{
	*out = NULL;
	struct stat st;
	if (stat(path, &st) != 0) {
		wh_error("cannot read '%s': %s", path, strerror(errno));
		return WH_EXIT_NOINPUT;
	}
	wh_diag d;
	wh_diag_init(&d);
	vsl_vessel *v = vsl_load(path, &d);
	if (v) {
		/* the model checks coefficient names and the mass matrix */
		for (int i = 0; i < v->n_conditions; i++) {
			hyd_model m;
			if (hyd_build(v, &v->conditions[i], &m, &d) == 0)
				hyd_free(&m);
		}
	}
	wh_diag_print(&d, stderr);
	int bad = d.errors > 0 || !v;
	wh_diag_free(&d);
	if (bad) {
		vsl_free(v);
		return WH_EXIT_DATA;
	}
	*out = v;
	return WH_EXIT_OK;
}

int cli_simulate_all(vsl_vessel *v, cli_sim *s)
{
	memset(s, 0, sizeof *s);
	s->v = v;
	s->models = wh_xcalloc((size_t)v->n_conditions, sizeof *s->models);
	s->results = wh_xcalloc((size_t)v->n_conditions, sizeof *s->results);
	wh_diag d;
	wh_diag_init(&d);
	int rc = WH_EXIT_OK;
	for (int i = 0; i < v->n_conditions && rc == WH_EXIT_OK; i++) {
		const vsl_condition *c = &v->conditions[i];
		if (hyd_build(v, c, &s->models[i], &d) < 0) {
			rc = WH_EXIT_DATA;
			break;
		}
		s->n = i + 1;
		sim_ctx x;
		if (sim_ctx_init(&x, v, c, &s->models[i], &d) < 0) {
			rc = WH_EXIT_SOFTWARE;
			break;
		}
		if (sim_condition(&x, &s->results[i]) < 0)
			rc = WH_EXIT_SOFTWARE;
		sim_ctx_free(&x);
	}
	wh_diag_print(&d, stderr);
	wh_diag_free(&d);
	return rc;
}

int cli_sim_get(vsl_vessel *v, const char *results_json, cli_sim *s)
{
	return results_json ? cli_sim_from_results(v, results_json, s)
			    : cli_simulate_all(v, s);
}

void cli_sim_free(cli_sim *s)
{
	for (int i = 0; i < s->n; i++) {
		sim_result_free(&s->results[i]);
		hyd_free(&s->models[i]);
	}
	free(s->results);
	free(s->models);
	memset(s, 0, sizeof *s);
}

/* Parse "SHIP.yaml -o DIR"; 0 or 64. */
static int parse_args(int argc, char **argv, const char **ship,
		      const char **dir, int need_dir)
{
	*ship = NULL;
	*dir = NULL;
	for (int i = 1; i < argc; i++) {
		if (!strcmp(argv[i], "-o") || !strcmp(argv[i], "--output")) {
			if (++i == argc) {
				wh_error("%s needs a directory", argv[i - 1]);
				return WH_EXIT_USAGE;
			}
			*dir = argv[i];
		} else if (argv[i][0] == '-' && argv[i][1]) {
			wh_error("%s: unknown option '%s'", argv[0], argv[i]);
			return WH_EXIT_USAGE;
		} else if (!*ship) {
			*ship = argv[i];
		} else {
			wh_error("%s: one vessel file only (got '%s' too)", argv[0],
				 argv[i]);
			return WH_EXIT_USAGE;
		}
	}
	if (!*ship || (need_dir && !*dir)) {
		for (int i = 0; i < N_HELPS; i++)
			if (!strcmp(argv[0], helps[i].name))
				fprintf(stderr, "usage: %s\n", helps[i].usage);
		return WH_EXIT_USAGE;
	}
	return 0;
}

static int queue(wh_out *o, const char *dir, const char *sub,
		 const char *file, char *text, wh_diag *d)
{
	char path[4096];
	if (sub)
		snprintf(path, sizeof path, "%s/%s", dir, sub);
	else
		snprintf(path, sizeof path, "%s", dir);
	if (wh_mkdirs(path, d) < 0) {
		free(text);
		return -1;
	}
	size_t n = strlen(path);
	snprintf(path + n, sizeof path - n, "/%s", file);
	for (size_t i = 0; i < o->n; i++)
		if (!strcmp(o->final_paths[i], path)) {
			/* two names that make one file name: refuse, don't clobber */
			wh_diag_error(d, NULL, 0, 0,
				      "two outputs would both be written to '%s': "
				      "give the conditions or engine orders names that "
				      "differ in letters or digits",
				      path);
			free(text);
			return -2;
		}
	int rc = wh_out_add(o, path, text, strlen(text), d);
	free(text);
	return rc;
}

int cli_queue_simulation(const cli_sim *s, const char *dir, wh_out *o,
			 wh_diag *d)
{
	int bad = 0;
	for (int i = 0; i < s->n && !bad; i++) {
		char sub[128];
		cli_slug(s->results[i].cond->name, sub, sizeof sub);
		for (int k = 0; k < s->results[i].n_runs && !bad; k++) {
			const sim_run *run = &s->results[i].runs[k];
			char file[160];
			cli_slug(run->name, file, sizeof file - 4);
			strcat(file, ".csv");
			bad = queue(o, dir, sub, file,
				    cli_run_csv(s->v, s->results[i].cond, run), d);
		}
	}
	/* results.json last: a reader that sees it sees the CSVs too */
	if (!bad)
		bad = queue(o, dir, NULL, "results.json", cli_results_json(s), d);
	return bad;
}

int cli_finish(wh_out *o, wh_diag *d, int rc)
{
	if (rc == WH_EXIT_OK && wh_out_commit(o, d) < 0)
		rc = WH_EXIT_CANTCREAT;
	wh_out_abort(o); /* nothing left after a commit; else all undone */
	wh_diag_print(d, stderr);
	wh_diag_free(d);
	return rc;
}

int cli_queue_text(wh_out *o, const char *dir, const char *file, char *text,
		   wh_diag *d)
{
	return queue(o, dir, NULL, file, text, d);
}

int cli_cmd_simulate(int argc, char **argv)
{
	const char *ship, *dir;
	int rc = parse_args(argc, argv, &ship, &dir, 1);
	if (rc)
		return rc;
	vsl_vessel *v;
	if ((rc = cli_load(ship, &v)))
		return rc;
	cli_sim s;
	rc = cli_simulate_all(v, &s);
	if (rc == WH_EXIT_OK) {
		wh_diag d;
		wh_diag_init(&d);
		wh_out o;
		wh_out_init(&o);
		int bad = cli_queue_simulation(&s, dir, &o, &d);
		if (bad || wh_out_commit(&o, &d) < 0) {
			wh_out_abort(&o);
			rc = bad == -2 ? WH_EXIT_DATA : WH_EXIT_CANTCREAT;
		}
		wh_diag_print(&d, stderr);
		wh_diag_free(&d);
	}
	cli_sim_free(&s);
	vsl_free(v);
	return rc;
}

static double wall_s(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The figure every document needs most: a turning circle, to PNG at
 * 150 dpi and to PDF (target: under 50 ms each). */
static void bench_render(const vsl_vessel *v, const sim_result *r)
{
	wh_diag d;
	wh_diag_init(&d);
	if (dl_fonts_init(NULL, &d) < 0) {
		wh_diag_print(&d, stderr);
		wh_diag_free(&d);
		return;
	}
	enum { N = 5 };
	doc_source src;
	cli_doc_source(v, r, &src);
	double t_list = 0, t_png = 0, t_pdf = 0;
	size_t png_n = 0, pdf_n = 0;
	for (int i = 0; i < N; i++) {
		dl_doc doc;
		dl_doc_init(&doc, 0);
		double t0 = wall_s();
		doc_plot(&doc, &src, "turning_starboard", WH_CABLE_M, &d);
		double t1 = wall_s();
		unsigned char *b;
		if (dl_render_png(&doc, 0, 150, &b, &png_n, &d) == 0)
			free(b);
		double t2 = wall_s();
		if (dl_render_vector(&doc, DL_PDF, &b, &pdf_n, &d) == 0)
			free(b);
		double t3 = wall_s();
		t_list += t1 - t0, t_png += t2 - t1, t_pdf += t3 - t2;
		dl_doc_free(&doc);
	}
	printf("rendering: turning circle chart (mean of %d)\n", N);
	printf("  %-32s %10.2f ms\n", "display list", 1e3 * t_list / N);
	printf("  %-32s %10.2f ms %8zu bytes   (target < 50 ms)\n", "PNG, 150 dpi",
	       1e3 * t_png / N, png_n);
	printf("  %-32s %10.2f ms %8zu bytes   (target < 50 ms)\n", "PDF",
	       1e3 * t_pdf / N, pdf_n);
	cli_doc_source_free(&src);
	wh_diag_free(&d);
}

/* The whole poster: layout, PNG at 150 dpi, PDF (target: under 0.5 s). */
static void bench_poster(const cli_sim *s)
{
	wh_diag d;
	wh_diag_init(&d);
	doc_template *t = cli_template(NULL, "poster.yaml", "poster",
				       doc_poster_blocks, 1, &d);
	enum { N = 3 };
	double t_list = 0, t_png = 0, t_pdf = 0;
	size_t png_n = 0, pdf_n = 0;
	int ops = 0;
	for (int i = 0; t && i < N; i++) {
		dl_doc doc;
		dl_doc_init(&doc, 0);
		double t0 = wall_s();
		int rc = cli_poster_doc(s, t, NULL, 0, 0, &doc, &d);
		double t1 = wall_s();
		unsigned char *b;
		if (rc == 0 && dl_render_png(&doc, 0, 150, &b, &png_n, &d) == 0)
			free(b);
		double t2 = wall_s();
		if (rc == 0 && dl_render_vector(&doc, DL_PDF, &b, &pdf_n, &d) == 0)
			free(b);
		double t3 = wall_s();
		ops = doc.n_pages ? doc.pages[0].n_ops : 0;
		t_list += t1 - t0, t_png += t2 - t1, t_pdf += t3 - t2;
		dl_doc_free(&doc);
	}
	if (t) {
		printf("rendering: wheelhouse poster, A2 (mean of %d)\n", N);
		printf("  %-32s %10.2f ms %8d operations\n", "layout (display list)",
		       1e3 * t_list / N, ops);
		printf("  %-32s %10.2f ms %8zu bytes\n", "PNG, 150 dpi", 1e3 * t_png / N,
		       png_n);
		printf("  %-32s %10.2f ms %8zu bytes\n", "PDF", 1e3 * t_pdf / N, pdf_n);
		printf("  %-32s %10.2f ms            (target < 500 ms)\n",
		       "poster, PDF and PNG", 1e3 * (t_list + t_png + t_pdf) / N);
	}
	/* warnings about blank fields were said by 'poster'; errors only */
	if (d.errors)
		wh_diag_print(&d, stderr);
	doc_template_free(t);
	wh_diag_free(&d);
}

/* The three blank pilot cards: layout, PNG at 150 dpi and PDF per card. */
static void bench_cards(const cli_sim *s)
{
	wh_diag d;
	wh_diag_init(&d);
	wh_out o;
	wh_out_init(&o);
	enum { N = 3 };
	char dir[] = "/tmp/wheelhouse-bench-XXXXXX";
	if (!mkdtemp(dir))
		return;
	double t0 = wall_s();
	int rc = 0;
	for (int i = 0; i < N && rc == 0; i++) {
		rc = cli_queue_cards(s, (1 << CLI_N_CARDS) - 1, NULL, NULL, NULL,
				     DL_PDF | DL_PNG, 150, dir, &o, &d);
		wh_out_abort(&o); /* written to temporary files, then dropped */
	}
	double t = (wall_s() - t0) / N;
	rmdir(dir);
	if (rc == 0)
		printf("rendering: the three pilot cards, A4, PDF and PNG at 150 dpi\n"
		       "  %-32s %10.2f ms\n", "all three (mean of 3)", 1e3 * t);
	if (d.errors)
		wh_diag_print(&d, stderr);
	wh_diag_free(&d);
}

int cli_cmd_bench(int argc, char **argv)
{
	const char *ship, *dir;
	int rc = parse_args(argc, argv, &ship, &dir, 0);
	if (rc)
		return rc;
	vsl_vessel *v;
	if ((rc = cli_load(ship, &v)))
		return rc;
	cli_sim s;
	rc = cli_simulate_all(v, &s);
	if (rc == WH_EXIT_OK) {
		printf("%-34s %10s %8s %9s %8s %7s\n", "manoeuvre", "wall_ms",
		       "steps", "rhs_evals", "g_evals", "reinit");
		for (int i = 0; i < s.n; i++) {
			const sim_result *r = &s.results[i];
			double total = 0;
			long steps = 0, rhs = 0;
			printf("condition \"%s\"\n", r->cond->name);
			for (int k = 0; k < r->n_runs; k++) {
				const sim_stats *st = &r->runs[k].stats;
				printf("  %-32s %10.2f %8ld %9ld %8ld %7ld\n",
				       r->runs[k].name, 1e3 * st->wall_s, st->steps,
				       st->rhs_evals, st->root_evals, st->reinits);
				total += st->wall_s;
				steps += st->steps;
				rhs += st->rhs_evals;
			}
			printf("  %-32s %10.2f %8ld %9ld   (target < 50 ms)\n",
			       "all manoeuvres", 1e3 * total, steps, rhs);
			printf("  %-32s %10d points\n", "steady-turn curve (KINSOL)",
			       r->curve.n);
		}
		bench_render(v, &s.results[0]);
		bench_poster(&s);
		bench_cards(&s);
		dl_fonts_done();
		struct rusage ru;
		if (getrusage(RUSAGE_SELF, &ru) == 0)
			printf("peak memory (max resident set): %.1f MiB\n",
			       (double)ru.ru_maxrss / 1024);
	}
	cli_sim_free(&s);
	vsl_free(v);
	return rc;
}
