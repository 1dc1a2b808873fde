/*
 * bench.c - `bench`: per manoeuvre of every condition, wall time, CVODE
 * steps, right-hand-side and root evaluations; then the rendering of a
 * figure, the poster and the pilot cards; peak memory.  `make bench` runs
 * it on the sample.
 */
#include "app/app.h"

#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

static double wall_s(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The figure every document needs most: a turning circle, to PNG at
 * 150 dpi and to PDF (target: under 50 ms each). */
static void bench_render(FILE *out, const app_sim *s)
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
	app_doc_source(s, 0, &src);
	double t_list = 0, t_png = 0, t_pdf = 0;
	size_t png_n = 0, pdf_n = 0;
	for (int i = 0; i < N; i++) {
		dl_doc doc;
		dl_doc_init(&doc, 0);
		double t0 = wall_s();
		char first[64]; /* the table's first figure: a turning circle */
		meas_plot_name(0, first, sizeof first);
		doc_plot(&doc, &src, first, WH_CABLE_M, &d);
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
	fprintf(out, "rendering: turning circle chart (mean of %d)\n", N);
	fprintf(out, "  %-32s %10.2f ms\n", "display list", 1e3 * t_list / N);
	fprintf(out, "  %-32s %10.2f ms %8zu bytes   (target < 50 ms)\n", "PNG, 150 dpi",
	       1e3 * t_png / N, png_n);
	fprintf(out, "  %-32s %10.2f ms %8zu bytes   (target < 50 ms)\n", "PDF",
	       1e3 * t_pdf / N, pdf_n);
	app_doc_source_free(&src);
	wh_diag_free(&d);
}

/* The whole poster: layout, PNG at 150 dpi, PDF (target: under 0.5 s). */
static void bench_poster(FILE *out, const app_sim *s)
{
	wh_diag d;
	wh_diag_init(&d);
	doc_template *t = app_template(NULL, "poster.yaml", "poster",
				       doc_poster_blocks, 1, &d);
	enum { N = 3 };
	double t_list = 0, t_png = 0, t_pdf = 0;
	size_t png_n = 0, pdf_n = 0;
	int ops = 0;
	for (int i = 0; t && i < N; i++) {
		dl_doc doc;
		dl_doc_init(&doc, 0);
		double t0 = wall_s();
		int rc = app_poster_doc(s, t, NULL, 0, 0, &doc, &d);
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
		fprintf(out, "rendering: wheelhouse poster, A2 (mean of %d)\n", N);
		fprintf(out, "  %-32s %10.2f ms %8d operations\n", "layout (display list)",
		       1e3 * t_list / N, ops);
		fprintf(out, "  %-32s %10.2f ms %8zu bytes\n", "PNG, 150 dpi", 1e3 * t_png / N,
		       png_n);
		fprintf(out, "  %-32s %10.2f ms %8zu bytes\n", "PDF", 1e3 * t_pdf / N, pdf_n);
		fprintf(out, "  %-32s %10.2f ms            (target < 500 ms)\n",
		       "poster, PDF and PNG", 1e3 * (t_list + t_png + t_pdf) / N);
	}
	/* warnings about blank fields were said by 'poster'; errors only */
	if (d.errors)
		wh_diag_print(&d, stderr);
	doc_template_free(t);
	wh_diag_free(&d);
}

/* The three blank pilot cards: layout, PNG at 150 dpi and PDF per card. */
static void bench_cards(FILE *out, const app_sim *s)
{
	wh_diag d;
	wh_diag_init(&d);
	enum { N = 3 };
	double t0 = wall_s();
	int rc = 0;
	for (int i = 0; i < N && rc == 0; i++) {
		wh_out o; /* queued in memory, then dropped: nothing is written */
		wh_out_init(&o, "bench", 0);
		rc = app_queue_cards(s, (1 << APP_N_CARDS) - 1, NULL, NULL, NULL,
				     DL_PDF | DL_PNG, 150, "bench", &o, &d);
		wh_out_abort(&o);
	}
	double t = (wall_s() - t0) / N;
	if (rc == 0)
		fprintf(out, "rendering: the three pilot cards, A4, PDF and PNG at 150 dpi\n"
		       "  %-32s %10.2f ms\n", "all three (mean of 3)", 1e3 * t);
	if (d.errors)
		wh_diag_print(&d, stderr);
	wh_diag_free(&d);
}

/* The runs the Guide's Tables 5 to 11 check, whose in-process time has a
 * target of its own (issue 13). */
static int guide_run(const char *name)
{
	static const char *const four[] = {"turning_starboard",
					   "zigzag_10_starboard",
					   "zigzag_20_starboard", "crash_stop"};
	for (size_t i = 0; i < sizeof four / sizeof four[0]; i++)
		if (!strcmp(name, four[i]))
			return 1;
	return 0;
}

/* Each run's wall time the least of BENCH_REPEATS simulations of the
 * whole set (the counts are the same every time): the first run of a
 * process pays for its cold caches and page faults, and a loaded machine
 * preempts some. */
#define BENCH_REPEATS 3
static void best_wall(vsl_vessel *v, app_sim *s)
{
	for (int rep = 1; rep < BENCH_REPEATS; rep++) {
		app_sim again;
		if (app_simulate(v, &again) != WH_EXIT_OK) {
			app_sim_free(&again);
			return;
		}
		for (int i = 0; i < s->n && i < again.n; i++)
			for (int k = 0; k < s->results[i].n_runs &&
					k < again.results[i].n_runs; k++) {
				sim_stats *st = &s->results[i].runs[k].stats;
				double w = again.results[i].runs[k].stats.wall_s;
				if (w < st->wall_s)
					st->wall_s = w;
			}
		app_sim_free(&again);
	}
}

int app_bench_cmd(const char *ship, FILE *out)
{
	vsl_vessel *v;
	int rc = app_load(ship, &v);
	if (rc)
		return rc;
	app_sim s;
	rc = app_simulate(v, &s);
	if (rc == WH_EXIT_OK)
		best_wall(v, &s);
	if (rc == WH_EXIT_OK) {
		fprintf(out, "wall time: the least of %d simulations\n", BENCH_REPEATS);
		fprintf(out, "%-34s %10s %8s %9s %8s %7s\n", "manoeuvre", "wall_ms",
		       "steps", "rhs_evals", "g_evals", "reinit");
		for (int i = 0; i < s.n; i++) {
			const sim_result *r = &s.results[i];
			double total = 0, guide = 0;
			long steps = 0, rhs = 0;
			fprintf(out, "condition \"%s\"\n", r->cond->name);
			for (int k = 0; k < r->n_runs; k++) {
				const sim_stats *st = &r->runs[k].stats;
				fprintf(out, "  %-32s %10.2f %8ld %9ld %8ld %7ld\n",
				       r->runs[k].name, 1e3 * st->wall_s, st->steps,
				       st->rhs_evals, st->root_evals, st->reinits);
				total += st->wall_s;
				steps += st->steps;
				rhs += st->rhs_evals;
				if (guide_run(r->runs[k].name))
					guide += st->wall_s;
			}
			fprintf(out, "  %-32s %10.2f %8ld %9ld   (target < 50 ms)\n",
			       "all manoeuvres", 1e3 * total, steps, rhs);
			fprintf(out, "  %-32s %10.2f            (target < 3.2 ms)\n",
			       "Guide's turning, zig-zags, stop", 1e3 * guide);
			fprintf(out, "  %-32s %10d points\n", "steady-turn curve (KINSOL)",
			       r->curve.n);
		}
		bench_render(out, &s);
		bench_poster(out, &s);
		bench_cards(out, &s);
		dl_fonts_done();
		struct rusage ru;
		if (getrusage(RUSAGE_SELF, &ru) == 0)
			fprintf(out, "peak memory (max resident set): %.1f MiB\n",
			       (double)ru.ru_maxrss / 1024);
	}
	app_sim_free(&s);
	vsl_free(v);
	return rc;
}
