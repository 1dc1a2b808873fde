/*
 * test_template.c - template inheritance: a template that names a base
 * with `inherit:` takes everything it does not change from it, and what
 * goes wrong is said at the right line of the right file.
 *
 * Each test writes a small base and an inheriting template into a fresh
 * folder under build/, changes them with replaced() and checks what the
 * loader makes of them, messages word for word ("@" in an expected
 * message stands for the folder).
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "docs/docs.h"
#include "edit.h"

static char dir[64];
static const char *written[8];
static int n_written;

static int setup(void **state)
{
	snprintf(dir, sizeof dir, "build/test-template-XXXXXX");
	n_written = 0;
	return mkdtemp(dir) ? 0 : -1;
}

static int teardown(void **state)
{
	char path[128];
	for (int i = 0; i < n_written; i++) {
		snprintf(path, sizeof path, "%s/%s", dir, written[i]);
		remove(path);
	}
	return rmdir(dir);
}

/* text as dir/name (name a string constant). */
static void put(const char *name, const char *text)
{
	char path[128];
	snprintf(path, sizeof path, "%s/%s", dir, name);
	FILE *f = fopen(path, "w");
	assert_non_null(f);
	fputs(text, f);
	fclose(f);
	int known = 0;
	for (int i = 0; i < n_written; i++)
		known |= !strcmp(written[i], name);
	if (!known) {
		assert_true(n_written < 8);
		written[n_written++] = name;
	}
}

static doc_template *load(const char *name, wh_diag *d)
{
	char path[128];
	snprintf(path, sizeof path, "%s/%s", dir, name);
	return doc_template_load(path, "poster", doc_poster_blocks, 1, d);
}

static doc_template *load_card(const char *name, wh_diag *d)
{
	char path[128];
	snprintf(path, sizeof path, "%s/%s", dir, name);
	return doc_template_load(path, "pilot_card", doc_card_blocks, 2, d);
}

/* d says exactly want, each "@" in it being the folder. */
static void says(const wh_diag *d, const char *want)
{
	wh_buf b = {0};
	for (const char *p = want; *p; p++)
		if (*p == '@')
			wh_buf_printf(&b, "%s", dir);
		else
			wh_buf_add(&b, p, 1);
	assert_string_equal(text_of(d), b.data ? b.data : "");
	wh_buf_free(&b);
}

/* Loading `name` fails with exactly `want`. */
static void refused(const char *name, const char *want)
{
	wh_diag d;
	wh_diag_init(&d);
	doc_template *t = load(name, &d);
	says(&d, want);
	assert_null(t);
	wh_diag_free(&d);
}

static const doc_part *part(const doc_template *t, const char *block,
			    int ballast)
{
	for (int i = 0; i < t->n_parts; i++)
		if (!strcmp(doc_poster_blocks[t->parts[i].block].name, block) &&
		    t->parts[i].ballast == ballast)
			return &t->parts[i];
	fail_msg("no part '%s'", block);
	return NULL;
}

static const char base_text[] =
	"template: poster\n"
	"paper: 100x60mm\n"
	"margin: 2 mm\n"
	"gap: 1 mm\n"
	"type_size: 7\n"
	"columns: [1, 2]\n"
	"rows: [1, 1]\n"
	"labels: {heading: h, crash_stop: cs, crash_stops_rudder: csr,\n"
	"         envelope: e, turning_circles: tc, x_axis: x, y_axis: y,\n"
	"         head_reach: hr, track_reach: tr, lateral_deviation: ld,\n"
	"         time_to_stop: tts, source: src}\n"
	"parts:\n"
	"  - block: anchors\n"
	"    cell: [0, 0]\n"
	"    span: [1, 2]\n"
	"    title: Anchors\n"
	"    labels: {anchor: a, shackles: s, heaving_rate: h, port: p,\n"
	"             starboard: sb, stern: st, not_fitted: nf, shackle: sh,\n"
	"             fathoms: f, standard: std}\n"
	"  - block: stopping\n"
	"    condition: loaded\n"
	"    cell: [1, 0]\n"
	"    title: Loaded\n"
	"    labels: {no_condition: no loaded}\n"
	"  - block: stopping\n"
	"    condition: ballast\n"
	"    cell: [1, 1]\n"
	"    title: Ballast\n"
	"    labels: {no_condition: no ballast}\n";

static const char heir_text[] =
	"template: poster\n"
	"inherit: base.yaml\n"
	"orientation: portrait\n"
	"columns: [1]\n"
	"rows: [1, 1, 1]\n"
	"parts:\n"
	"  - block: anchors\n"
	"    cell: [0, 2]\n"
	"    span: [1, 1]\n"
	"    labels: {stern: Stern anchor}\n"
	"  - block: stopping\n"
	"    condition: loaded\n"
	"    cell: [0, 0]\n"
	"  - block: stopping\n"
	"    condition: ballast\n"
	"    cell: [0, 1]\n"
	"    title: Ballast, portrait\n";

/* What the heir does not change is the base's; one label replaces one. */
static void test_inherits(void **state)
{
	put("base.yaml", base_text);
	put("heir.yaml", heir_text);
	wh_diag d;
	wh_diag_init(&d);
	doc_template *b = load("base.yaml", &d);
	doc_template *t = load("heir.yaml", &d);
	says(&d, "");
	assert_non_null(b);
	assert_non_null(t);
	/* the page: the heir's grid and orientation, the base's sizes */
	assert_string_equal(t->paper, "100x60mm");
	assert_false(t->landscape);
	assert_true(t->margin_pt == b->margin_pt && t->gap_pt == b->gap_pt);
	assert_true(t->type_pt == 7);
	assert_int_equal(t->n_cols, 1);
	assert_int_equal(t->n_rows[0], 3);
	assert_int_equal(t->n_pages, 1);
	/* the parts: the base's, in its order */
	assert_int_equal(t->n_parts, 3);
	for (int i = 0; i < 3; i++) {
		assert_int_equal(t->parts[i].block, b->parts[i].block);
		assert_int_equal(t->parts[i].ballast, b->parts[i].ballast);
		assert_int_equal(t->parts[i].n_labels, b->parts[i].n_labels);
	}
	const doc_part *a = part(t, "anchors", 0);
	assert_int_equal(a->col, 0);
	assert_int_equal(a->row, 2);
	assert_int_equal(a->rows, 1);
	assert_string_equal(a->title, "Anchors");
	assert_string_equal(doc_label(a, "stern"), "Stern anchor");
	assert_string_equal(doc_label(a, "port"), "p");
	assert_string_equal(doc_label(a, "standard"), "std");
	assert_string_equal(doc_label(part(b, "anchors", 0), "stern"), "st");
	const doc_part *lo = part(t, "stopping", 0), *ba = part(t, "stopping", 1);
	assert_int_equal(lo->row, 0);
	assert_int_equal(ba->row, 1);
	assert_int_equal(lo->cols * lo->rows, 1);
	assert_string_equal(lo->title, "Loaded");
	assert_string_equal(ba->title, "Ballast, portrait");
	assert_string_equal(doc_label(lo, "no_condition"), "no loaded");
	assert_string_equal(doc_label(ba, "no_condition"), "no ballast");
	assert_string_equal(doc_label(ba, "heading"), "h");
	/* messages about the heir's parts give the heir's lines */
	assert_int_equal(ba->line, 14);
	doc_template_free(t);
	doc_template_free(b);

	/* a part the heir leaves out keeps its cell; top-level keys replace */
	char *h = replaced(heir_text, "columns: [1]\nrows: [1, 1, 1]\n",
			   "columns: [1, 2]\nrows: [1, 1]\nmargin: 5 mm\n");
	char *h2 = replaced(h, "  - block: anchors\n    cell: [0, 2]\n"
			    "    span: [1, 1]\n    labels: {stern: Stern anchor}\n", "");
	char *h3 = replaced(h2, "cell: [0, 0]", "cell: [1, 0]");
	char *h4 = replaced(h3, "cell: [0, 1]", "cell: [1, 1]");
	put("heir.yaml", h4);
	t = load("heir.yaml", &d);
	says(&d, "");
	assert_non_null(t);
	a = part(t, "anchors", 0);
	assert_int_equal(a->rows, 2);
	assert_string_equal(doc_label(a, "stern"), "st");
	assert_true(t->margin_pt > 14 && t->margin_pt < 14.2); /* 5 mm */
	assert_true(t->landscape == 0);
	doc_template_free(t);
	free(h), free(h2), free(h3), free(h4);
	wh_diag_free(&d);
}

/* Top-level labels of the heir replace the label in every part printing
 * it, but not where the heir's part gives its own. */
static void test_shared_labels(void **state)
{
	put("base.yaml", base_text);
	char *h = replaced(heir_text, "parts:\n", "labels: {source: Quelle}\nparts:\n");
	char *h2 = replaced(h, "title: Ballast, portrait\n",
			    "title: Ballast, portrait\n    labels: {source: S2}\n");
	put("heir.yaml", h2);
	wh_diag d;
	wh_diag_init(&d);
	doc_template *t = load("heir.yaml", &d);
	says(&d, "");
	assert_non_null(t);
	assert_string_equal(doc_label(part(t, "stopping", 0), "source"), "Quelle");
	assert_string_equal(doc_label(part(t, "stopping", 1), "source"), "S2");
	assert_string_equal(doc_label(part(t, "stopping", 1), "x_axis"), "x");
	doc_template_free(t);
	wh_diag_free(&d);

	/* one no part prints */
	char *h3 = replaced(heir_text, "parts:\n", "labels: {bogus: x}\nparts:\n");
	put("heir.yaml", h3);
	refused("heir.yaml", "@/heir.yaml:6:10: labels.bogus: no part prints "
		"this label\n");
	/* a label of a part that its block does not print */
	char *h4 = replaced(heir_text, "{stern: Stern anchor}", "{sterm: Stern anchor}");
	put("heir.yaml", h4);
	refused("heir.yaml", "@/heir.yaml:10:14: parts[0].labels.sterm: block "
		"'anchors' prints no such label\n");
	free(h), free(h2), free(h3), free(h4);
}

/* The heir's parts must each name one part of the base, once. */
static void test_part_matching(void **state)
{
	put("base.yaml", base_text);
	char *h = replaced(heir_text, "", "  - block: turning\n    cell: [0, 0]\n");
	put("heir.yaml", h);
	refused("heir.yaml", "@/heir.yaml:18:5: parts[3]: 'base.yaml' has no "
		"block 'turning' to change\n");
	char *h2 = replaced(heir_text, "", "  - block: stopping\n"
			    "    condition: loaded\n    title: again\n");
	put("heir.yaml", h2);
	refused("heir.yaml", "@/heir.yaml:18:5: parts[3] changes the same part "
		"as parts[1]\n");
	/* a stopping part is known by its condition */
	char *h3 = replaced(heir_text, "    condition: ballast\n", "");
	put("heir.yaml", h3);
	refused("heir.yaml", "@/heir.yaml:14:5: parts[2].condition is required "
		"by block 'stopping' (loaded or ballast)\n");
	/* a name the base does not give */
	char *h4 = replaced(heir_text, "  - block: anchors\n",
			    "  - block: anchors\n    name: chains\n");
	put("heir.yaml", h4);
	refused("heir.yaml", "@/heir.yaml:7:5: parts[0]: 'base.yaml' has no part "
		"'chains' of block 'anchors' to change\n");
	free(h), free(h2), free(h3), free(h4);
}

/* Cells are checked on the merged template; a part the heir left alone
 * is reported at the inherit line. */
static void test_cells(void **state)
{
	put("base.yaml", base_text);
	char *h = replaced(heir_text, "  - block: anchors\n    cell: [0, 2]\n"
			   "    span: [1, 1]\n    labels: {stern: Stern anchor}\n", "");
	put("heir.yaml", h);
	refused("heir.yaml", "@/heir.yaml:7:5: parts[0].cell overlaps the part "
		"'anchors' of 'base.yaml' at column 0, row 0\n"
		"@/heir.yaml:10:5: parts[1].cell overlaps the part "
		"'anchors' of 'base.yaml' at column 0, row 1\n");
	char *h2 = replaced(h, "rows: [1, 1, 1]", "rows: [1]");
	char *h3 = replaced(h2, "cell: [0, 1]", "cell: [0, 0]");
	char *h4 = replaced(h3, "  - block: stopping\n    condition: loaded\n"
			    "    cell: [0, 0]\n", "");
	put("heir.yaml", h4);
	refused("heir.yaml", "@/heir.yaml:2:10: inherit: the part 'anchors' of "
		"'base.yaml' keeps column 0, row 0, span 1 x 2, which must lie "
		"inside the 1 x 1 grid: give it a cell here\n"
		"@/heir.yaml:2:10: inherit: the part 'stopping' (loaded) of "
		"'base.yaml' keeps column 1, row 0, span 1 x 1, which must lie "
		"inside the 1 x 1 grid: give it a cell here\n");
	/* the heir's own cell outside its grid */
	char *h5 = replaced(heir_text, "cell: [0, 2]", "cell: [1, 2]");
	put("heir.yaml", h5);
	refused("heir.yaml", "@/heir.yaml:7:5: parts[0].cell with its span must "
		"lie inside the 1 x 3 grid (got column 1, row 2, span 1 x 1)\n");
	free(h), free(h2), free(h3), free(h4), free(h5);
}

/* The base: missing, broken, of another kind, or a cycle. */
static void test_bad_base(void **state)
{
	put("base.yaml", base_text);
	char *h = replaced(heir_text, "inherit: base.yaml", "inherit: nope.yaml");
	put("heir.yaml", h);
	refused("heir.yaml", "@/heir.yaml:2:10: inherit: cannot read "
		"'@/nope.yaml': No such file or directory\n");
	char *h2 = replaced(heir_text, "inherit: base.yaml", "inherit: \"\"");
	put("heir.yaml", h2);
	refused("heir.yaml", "@/heir.yaml:2:10: inherit must not be empty\n");

	/* a problem of the base is told in the base's words and file */
	char *b = replaced(base_text, "cell: [1, 1]", "cell: [2, 1]");
	put("base.yaml", b);
	put("heir.yaml", heir_text);
	refused("heir.yaml", "@/base.yaml:25:5: parts[2].cell with its span must "
		"lie inside the 2 x 2 grid (got column 2, row 1, span 1 x 1)\n"
		"@/heir.yaml:2:10: inherit: 'base.yaml' has errors\n");
	char *b2 = replaced(base_text, "template: poster", "template: pilot_card");
	put("base.yaml", b2);
	refused("heir.yaml", "@/heir.yaml:2:10: inherit: 'base.yaml' is a "
		"pilot_card template, not a poster\n");

	/* cycles */
	char *h3 = replaced(heir_text, "inherit: base.yaml", "inherit: heir.yaml");
	put("heir.yaml", h3);
	refused("heir.yaml", "@/heir.yaml:2:10: inherit: a template cannot "
		"inherit from itself\n");
	char *b3 = replaced(base_text, "template: poster\n",
			    "template: poster\ninherit: heir.yaml\n");
	put("base.yaml", b3);
	put("heir.yaml", heir_text);
	refused("heir.yaml", "@/base.yaml:2:10: inherit: 'heir.yaml' inherits "
		"from this template: a cycle\n"
		"@/heir.yaml:2:10: inherit: 'base.yaml' has errors\n");
	/* the heir says what it is, and that must be what is asked for */
	char *h4 = replaced(heir_text, "template: poster", "template: pilot_card");
	put("base.yaml", base_text);
	put("heir.yaml", h4);
	refused("heir.yaml", "@/heir.yaml:1:11: template must be 'poster' here "
		"(got 'pilot_card')\n");
	free(h), free(h2), free(h3), free(h4), free(b), free(b2), free(b3);
}

/* A chain: each template changes what the one before it made. */
static void test_chain(void **state)
{
	put("base.yaml", base_text);
	put("mid.yaml", heir_text);
	put("heir.yaml", "template: poster\n"
	    "inherit: mid.yaml\n"
	    "type_size: 6\n"
	    "parts:\n"
	    "  - block: anchors\n"
	    "    title: Chains\n");
	wh_diag d;
	wh_diag_init(&d);
	doc_template *t = load("heir.yaml", &d);
	says(&d, "");
	assert_non_null(t);
	const doc_part *a = part(t, "anchors", 0);
	assert_string_equal(a->title, "Chains");
	assert_string_equal(doc_label(a, "stern"), "Stern anchor"); /* mid's */
	assert_string_equal(doc_label(a, "port"), "p");             /* base's */
	assert_int_equal(a->row, 2);
	assert_int_equal(t->n_rows[0], 3);
	assert_true(t->type_pt == 6);
	assert_false(t->landscape);
	doc_template_free(t);
	wh_diag_free(&d);
}

static const char card_text[] =
	"template: pilot_card\n"
	"paper: A5\n"
	"pages: 2\n"
	"columns: [1]\n"
	"rows: [1, 1]\n"
	"labels: {yes: y, no: n, yes_no: yn, port: p, starboard: s,\n"
	"         ship_lengths: sl, shackles: sh, none: '-', not_fitted: nf,\n"
	"         standard: std, right_handed: rh, left_handed: lh,\n"
	"         diesel: d, steam_turbine: st}\n"
	"parts:\n"
	"  - block: fields\n"
	"    cell: [0, 0]\n"
	"    fields: [ship_name, flag]\n"
	"    labels: {ship_name: Name, flag: Flag}\n"
	"  - block: fields\n"
	"    name: engine\n"
	"    cell: [0, 1]\n"
	"    fields: [engine_type]\n"
	"    labels: {engine_type: Engine}\n"
	"  - block: fields\n"
	"    page: 2\n"
	"    cell: [0, 0]\n"
	"    fields: [gyro_error]\n"
	"    labels: {gyro_error: Gyro}\n";

/* Blocks that repeat are told apart by a name. */
static void test_names(void **state)
{
	put("card.yaml", card_text);
	put("heir.yaml", "template: pilot_card\n"
	    "inherit: card.yaml\n"
	    "parts:\n"
	    "  - block: fields\n"
	    "    name: engine\n"
	    "    fields: [engine_type, power_ahead]\n"
	    "    labels: {power_ahead: Power}\n");
	wh_diag d;
	wh_diag_init(&d);
	doc_template *t = load_card("heir.yaml", &d);
	says(&d, "");
	assert_non_null(t);
	const doc_part *e = &t->parts[1];
	assert_string_equal(e->name, "engine");
	assert_int_equal(e->n_fields, 2);
	assert_string_equal(doc_label(e, "engine_type"), "Engine");
	assert_string_equal(doc_label(e, "power_ahead"), "Power");
	assert_string_equal(doc_label(e, "yes_no"), "yn");
	assert_int_equal(t->parts[2].page, 1);
	assert_int_equal(t->n_pages, 2);
	doc_template_free(t);

	/* a new field needs its label */
	put("heir.yaml", "template: pilot_card\n"
	    "inherit: card.yaml\n"
	    "parts:\n"
	    "  - block: fields\n"
	    "    name: engine\n"
	    "    fields: [engine_type, power_ahead]\n");
	assert_null(load_card("heir.yaml", &d));
	says(&d, "@/heir.yaml:4:5: parts[0].labels: 'power_ahead' is required "
	     "by block 'fields'\n");
	wh_diag_free(&d);
	wh_diag_init(&d);
	/* without the name, the block fits three parts */
	put("heir.yaml", "template: pilot_card\n"
	    "inherit: card.yaml\n"
	    "parts:\n"
	    "  - block: fields\n"
	    "    columns: 2\n");
	assert_null(load_card("heir.yaml", &d));
	says(&d, "@/heir.yaml:4:5: parts[0]: 'card.yaml' has 3 parts of block "
	     "'fields': give the one to change a name there, and here\n");
	wh_diag_free(&d);
	wh_diag_init(&d);
	/* one page fewer: the rows, and the parts of page 2, must follow */
	put("heir.yaml", "template: pilot_card\n"
	    "inherit: card.yaml\n"
	    "pages: 1\n");
	assert_null(load_card("heir.yaml", &d));
	says(&d, "@/heir.yaml:3:8: pages: the rows of 'card.yaml' are for 2 "
	     "pages; give the rows here too\n"
	     "@/heir.yaml:2:10: inherit: parts[2] of 'card.yaml' (block "
	     "'fields') is on page 2, beyond pages = 1: give it a page here\n");
	wh_diag_free(&d);
	wh_diag_init(&d);
	put("heir.yaml", "template: pilot_card\n"
	    "inherit: card.yaml\n"
	    "pages: 1\n"
	    "rows: [1, 1]\n");
	assert_null(load_card("heir.yaml", &d));
	says(&d, "@/heir.yaml:2:10: inherit: parts[2] of 'card.yaml' (block "
	     "'fields') is on page 2, beyond pages = 1: give it a page here\n");
	wh_diag_free(&d);
	wh_diag_init(&d);
	/* two parts of one name */
	char *c = replaced(card_text, "    page: 2\n", "    page: 2\n    name: engine\n");
	put("card.yaml", c);
	assert_null(load_card("card.yaml", &d));
	says(&d, "@/card.yaml:22:11: parts[2].name: parts[1] has the name "
	     "'engine' already\n");
	wh_diag_free(&d);
	free(c);
}

/* The bundled portrait poster is the landscape one with other cells. */
static void test_bundled_portrait(void **state)
{
	wh_diag d;
	wh_diag_init(&d);
	doc_template *l = doc_template_load("templates/poster.yaml", "poster",
					    doc_poster_blocks, 1, &d);
	doc_template *p = doc_template_load("templates/poster-portrait.yaml",
					    "poster", doc_poster_blocks, 1, &d);
	says(&d, "");
	assert_non_null(l);
	assert_non_null(p);
	assert_false(p->landscape);
	assert_string_equal(p->paper, l->paper);
	assert_true(p->margin_pt == l->margin_pt && p->type_pt == l->type_pt);
	assert_int_equal(p->n_parts, l->n_parts);
	for (int i = 0; i < p->n_parts; i++) {
		const doc_part *a = &l->parts[i], *b = &p->parts[i];
		assert_int_equal(a->block, b->block);
		assert_string_equal(a->title, b->title);
		assert_int_equal(a->n_labels, b->n_labels);
		for (int j = 0; j < a->n_labels; j++)
			assert_string_equal(a->labels[j].text, b->labels[j].text);
	}
	doc_template_free(l);
	doc_template_free(p);
	wh_diag_free(&d);
}

int main(void)
{
#define T(f) cmocka_unit_test_setup_teardown(f, setup, teardown)
	const struct CMUnitTest tests[] = {
		T(test_inherits),
		T(test_shared_labels),
		T(test_part_matching),
		T(test_cells),
		T(test_bad_base),
		T(test_chain),
		T(test_names),
		cmocka_unit_test(test_bundled_portrait),
	};
	return cmocka_run_group_tests_name("template", tests, NULL, NULL);
}
