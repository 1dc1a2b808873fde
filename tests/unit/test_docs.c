/*
 * test_docs.c - the documents' building blocks: number formats, the grid
 * of a template, shrinking a part until it fits, blank fields, and the
 * poster's handling of what a vessel file lacks.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "docs/internal.h"
#include "edit.h"

static int setup(void **state)
{
	setenv("FONTCONFIG_FILE", "/nonexistent/fonts.conf", 1);
	wh_diag d;
	wh_diag_init(&d);
	int rc = dl_fonts_init("fonts", &d);
	wh_diag_print(&d, stderr);
	wh_diag_free(&d);
	return rc;
}

static int teardown(void **state)
{
	dl_fonts_done();
	return 0;
}

static void test_numbers(void **state)
{
	char b[64];
	assert_string_equal(dx_num(b, sizeof b, 355600, 0), "355\u202f600");
	assert_string_equal(dx_num(b, sizeof b, 1800, 0), "1800"); /* 4 digits: not grouped */
	assert_string_equal(dx_num(b, sizeof b, 12345.678, 2), "12\u202f345.68");
	assert_string_equal(dx_num(b, sizeof b, -7.85, 1), "-7.8");  /* as printf rounds */
	assert_string_equal(dx_num(b, sizeof b, -0.04, 1), "0.0");   /* no "-0.0" */
	assert_string_equal(dx_num(b, sizeof b, 1234567, 0), "1\u202f234\u202f567");
	assert_null(dx_num(b, sizeof b, NAN, 1));
	assert_null(dx_num(b, sizeof b, INFINITY, 1));
	assert_string_equal(dx_mmss(b, sizeof b, 45), "45 s");
	assert_string_equal(dx_mmss(b, sizeof b, 59.6), "1 min 00 s");
	assert_string_equal(dx_mmss(b, sizeof b, 540), "9 min 00 s");
	assert_string_equal(dx_mmss(b, sizeof b, 678.1), "11 min 18 s");
	assert_null(dx_mmss(b, sizeof b, NAN));
}

/* A template written to a file. */
static doc_template *template_of(const char *text, wh_diag *d)
{
	char path[] = "build/test-template-XXXXXX";
	int fd = mkstemp(path);
	assert_true(fd >= 0);
	FILE *f = fdopen(fd, "w");
	fputs(text, f);
	fclose(f);
	doc_template *t = doc_template_load(path, "poster", doc_poster_blocks, 1, d);
	remove(path);
	return t;
}

static const char grid_text[] =
	"template: poster\n"
	"paper: 100x60mm\n"
	"margin: 0 mm\n"
	"gap: 0 mm\n"
	"columns: [1, 3]\n"
	"rows: [1, 1]\n"
	"parts:\n"
	"  - block: anchors\n"
	"    cell: [0, 0]\n"
	"    span: [1, 2]\n"
	"    title: A\n"
	"    labels: {anchor: a, shackles: s, heaving_rate: h, port: p,\n"
	"             starboard: sb, stern: st, not_fitted: nf, shackle: sh,\n"
	"             fathoms: f, no_anchors: na}\n"
	"  - block: anchors\n"
	"    cell: [1, 1]\n"
	"    title: B\n"
	"    labels: {anchor: a, shackles: s, heaving_rate: h, port: p,\n"
	"             starboard: sb, stern: st, not_fitted: nf, shackle: sh,\n"
	"             fathoms: f, no_anchors: na}\n";

static void test_grid(void **state)
{
	wh_diag d;
	wh_diag_init(&d);
	doc_template *t = template_of(grid_text, &d);
	wh_diag_print(&d, stderr);
	assert_non_null(t);
	assert_int_equal(t->n_cols, 2);
	assert_int_equal(t->n_parts, 2);
	assert_true(t->landscape);
	double r[4];
	/* 100 x 60 mm landscape = 100 mm wide: columns of 25 and 75 mm */
	double w, h, mm = 72 / 25.4;
	assert_int_equal(dl_paper(t->paper, 1, &w, &h), 0);
	doc_part_rect(t, &t->parts[0], w, h, 1, r);
	assert_true(fabs(r[0]) < 1e-9 && fabs(r[1]) < 1e-9);
	assert_true(fabs(r[2] - 25 * mm) < 1e-6 && fabs(r[3] - 60 * mm) < 1e-6);
	doc_part_rect(t, &t->parts[1], w, h, 1, r);
	assert_true(fabs(r[0] - 25 * mm) < 1e-6 && fabs(r[1] - 30 * mm) < 1e-6);
	assert_true(fabs(r[2] - 75 * mm) < 1e-6 && fabs(r[3] - 30 * mm) < 1e-6);
	assert_string_equal(doc_label(&t->parts[1], "stern"), "st");
	doc_template_free(t);

	/* with margin and gaps: the cells and gaps fill the page exactly */
	char *g = replaced(grid_text, "margin: 0 mm\ngap: 0 mm", "margin: 10 mm\ngap: 4 mm");
	t = template_of(g, &d);
	assert_non_null(t);
	doc_part_rect(t, &t->parts[1], w, h, 1, r);
	assert_true(fabs(r[0] + r[2] - (100 - 10) * mm) < 1e-6);
	assert_true(fabs(r[1] + r[3] - (60 - 10) * mm) < 1e-6);
	assert_true(fabs(r[2] - 0.75 * (100 - 20 - 4) * mm) < 1e-6);
	/* a smaller page scales margin and gap too */
	doc_part_rect(t, &t->parts[0], w / 2, h / 2, 0.5, r);
	assert_true(fabs(r[0] - 5 * mm) < 1e-6 && fabs(r[1] - 5 * mm) < 1e-6);
	doc_template_free(t);
	free(g);
	wh_diag_free(&d);
}

/* ---- fitting ------------------------------------------------------------- */

typedef struct lines_ctx {
	int n;
	double last_k, bottom;
} lines_ctx;

static void many_lines(dbox *b, void *ctx)
{
	lines_ctx *c = ctx;
	for (int i = 0; i < c->n; i++)
		dx_para(b, "a line of text", 1, DL_REGULAR);
	c->last_k = b->k;
	c->bottom = b->cy;
}

static void test_fit_shrinks(void **state)
{
	dl_doc doc;
	dl_doc_init(&doc, 0);
	dl_page *pg = dl_page_add(&doc, 200, 200, NULL);
	double r[4] = {10, 10, 180, 100};
	lines_ctx c = {4, 0, 0};
	/* fits at full size: k = 1, drawn once */
	assert_true(dx_fit(pg, r, 10, 0.3, many_lines, &c) == 1);
	int ops = pg->n_ops;
	assert_int_equal(ops, 4);
	/* 20 lines of 10 pt need more than 100 pt: shrunk until they fit,
	 * and the page holds only the last, fitting, try */
	c.n = 20;
	double k = dx_fit(pg, r, 10, 0.3, many_lines, &c);
	assert_true(k < 1 && k > 0.3);
	assert_true(c.bottom <= r[1] + r[3] + 1e-6);
	assert_int_equal(pg->n_ops, ops + 20);
	/* never below min_k, even if it then overflows */
	c.n = 500;
	assert_true(dx_fit(pg, r, 10, 0.3, many_lines, &c) == 0.3);
	dl_doc_free(&doc);
}

/* A blank field is a rule, not text. */
static void test_blank_field(void **state)
{
	dl_doc doc;
	dl_doc_init(&doc, 0);
	dl_page *pg = dl_page_add(&doc, 300, 100, NULL);
	dbox b = {.pg = pg, .x = 0, .y = 0, .w = 300, .h = 100, .base_pt = 10, .k = 1};
	const char *cells[] = {"Label", NULL, "Other", "42"};
	static const double w[] = {0.5, 0.5};
	static const dl_align al[] = {DL_LEFT, DL_RIGHT};
	dx_table t = {2, 2, 0, w, al, cells, 0};
	dx_table_draw(&b, &t);
	int texts = 0, rules_in_cell = 0;
	for (int i = 0; i < pg->n_ops; i++) {
		const dl_op *o = &pg->ops[i];
		if (o->kind == DL_OP_TEXT)
			texts++;
		/* a horizontal rule inside the right-hand cell of row 1 */
		if (o->kind == DL_OP_PATH && o->n_pts == 2 && o->pts[1] == o->pts[3] &&
		    o->pts[0] > 150 && o->pts[2] < 300 && o->pts[1] > 0 && o->pts[1] < b.cy)
			rules_in_cell++;
	}
	assert_int_equal(texts, 3);
	assert_int_equal(rules_in_cell, 1);
	dl_doc_free(&doc);
}

/* ---- the poster and a vessel file that lacks things --------------------- */

static void test_poster_blank_fields(void **state)
{
	size_t n = 0;
	FILE *f = fopen("samples/abs-vlcc.yaml", "rb");
	assert_non_null(f);
	char *text = calloc(1, 1 << 16);
	n = fread(text, 1, (1 << 16) - 1, f);
	fclose(f);
	assert_true(n > 0);
	/* no anchors, no call sign, no bridge */
	char *a = replaced(text, "  call_sign: ABSV1", "  # no call sign");
	char *b = replaced(a, "anchors:\n", "former_anchors:\n");
	char *c = replaced(b, "bridge:\n", "former_bridge:\n");
	/* the renamed sections are unknown keys: drop them as YAML comments */
	char *s = c;
	for (const char *k = "former_"; strstr(s, k);) {
		char *at = strstr(s, k), *end = strstr(at, "\n\n");
		assert_non_null(end);
		memmove(at, end + 1, strlen(end + 1) + 1);
	}
	wh_diag d;
	wh_diag_init(&d);
	vsl_vessel *v = vsl_load_text("lacking.yaml", s, strlen(s), &d);
	wh_diag_print(&d, stderr);
	assert_non_null(v);
	assert_int_equal(v->n_anchors, 0);
	assert_false(v->bridge.given);
	cli_sim sim;
	assert_int_equal(cli_simulate_all(v, &sim), 0);
	doc_template *t = doc_template_load("templates/poster.yaml", "poster",
					    doc_poster_blocks, 1, &d);
	assert_non_null(t);
	dl_doc doc;
	dl_doc_init(&doc, 0);
	assert_int_equal(cli_poster_doc(&sim, t, NULL, 0, 0, &doc, &d), 0);
	const char *msg = text_of(&d);
	assert_non_null(strstr(msg, "no call sign; the poster prints a blank field"));
	assert_non_null(strstr(msg, "no anchor data (anchors)"));
	assert_non_null(strstr(msg, "no conning position and obstructions (bridge)"));
	assert_non_null(strstr(msg, "no ballast condition"));
	/* each once, although parts are drawn again when they shrink */
	assert_null(strstr(strstr(msg, "no anchor data") + 1, "no anchor data"));
	/* and the poster prints no made-up value: no shackle count, no
	 * blind distance */
	char *dump = dl_dump(&doc);
	assert_null(strstr(dump, "\"13\""));
	assert_null(strstr(dump, "behind the"));
	assert_non_null(strstr(dump, "no visibility data"));
	free(dump);
	dl_doc_free(&doc);
	doc_template_free(t);
	cli_sim_free(&sim);
	vsl_free(v);
	wh_diag_free(&d);
	free(text), free(a), free(b), free(c);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_numbers),
		cmocka_unit_test(test_grid),
		cmocka_unit_test(test_fit_shrinks),
		cmocka_unit_test(test_blank_field),
		cmocka_unit_test(test_poster_blank_fields),
	};
	return cmocka_run_group_tests_name("docs", tests, setup, teardown);
}
