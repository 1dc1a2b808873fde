/*
 * test_yaml.c - unit tests of core/yaml.c, the checked YAML layer.
 *
 * The layer knows no schema, so this file brings a tiny one of its own: a
 * test rig with a name, a kind, a pipe (a length, an angle, a ratio in ship
 * lengths, a count, a flag) and a sequence of stages with a speed each.
 * `base` (every line numbered in its comment) must load with its values in
 * SI; then one edit at a time must be refused (or warned about) with an
 * exact "t.yaml:line:col: message": unknown key and its suggestion,
 * duplicate key, missing required key, wrong type, unit and range, enum,
 * boolean, sequence items, and the document-level failures.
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

#include "edit.h"
#include "core/core.h"

/* A valid rig.  Line numbers are in the comments. */
static const char base[] =
	"name: test rig\n"                                            /*  1 */
	"kind: pump\n"                                                /*  2 */
	"pipe:\n"                                                     /*  3 */
	"  length: 40 ft\n"                                           /*  4 */
	"  angle: 30\n"                                               /*  5 */
	"  ratio: 2.5\n"                                              /*  6 */
	"  count: 2\n"                                                /*  7 */
	"  open: true\n"                                              /*  8 */
	"stages:\n"                                                   /*  9 */
	"  - {speed: 3 kn}\n"                                         /* 10 */
	"  - speed: 1.5 m/s\n";                                       /* 11 */

/* ---- the schema -------------------------------------------------------- */

typedef struct rig {
	char name[16];
	int kind;
	double length_m, angle_rad, ratio;
	int count, open;
	int n_stages;
	double speed_mps[4];
	int stage_line[4], stage_col[4];
	int loaded; /* the loader ran */
} rig;

static const char *const top_keys[] = {"name", "kind", "pipe", "stages",
				       NULL};
static const char *const pipe_keys[] = {"length", "angle", "ratio", "count",
					"open", NULL};
static const char *const stage_keys[] = {"speed", NULL};
static const char *const kinds[] = {"pump", "valve", "tank", NULL};

static void load_pipe(const wh_ysect *top, rig *r)
{
	static const wh_ynum length = {"length", WH_DIM_LENGTH, "m",
				       WH_YREQ | WH_YGT, 0, 0};
	static const wh_ynum angle = {"angle", WH_DIM_ANGLE, "deg",
				      WH_YGE | WH_YLE, 0, 90};
	static const wh_ynum ratio = {"ratio", WH_DIM_NONE, "ship lengths",
				      WH_YGT | WH_YLT, 0, 20};
	wh_ysect s;
	wh_yaml_child(top, "pipe", 1, pipe_keys, &s);
	wh_yaml_num(&s, &length, &r->length_m);
	wh_yaml_num(&s, &angle, &r->angle_rad);
	wh_yaml_num(&s, &ratio, &r->ratio);
	wh_yaml_count(&s, "count", &r->count);
	wh_yaml_bool(&s, "open", 0, &r->open);
}

static void load_stages(const wh_ysect *top, rig *r)
{
	static const wh_ynum speed = {"speed", WH_DIM_SPEED, "kn",
				      WH_YREQ | WH_YGT, 0, 0};
	wh_ynode *q = wh_yaml_seq(top, "stages", 1, "stages");
	if (!q)
		return;
	for (size_t i = 0; i < wh_yaml_len(q) && i < 4; i++) {
		wh_ynode *it = wh_yaml_item(top->doc, q, i);
		wh_ysect s;
		r->stage_line[i] = wh_yaml_line(it);
		r->stage_col[i] = wh_yaml_col(it);
		wh_yaml_open_item(&s, top, "stages", i, it, stage_keys);
		wh_yaml_num(&s, &speed, &r->speed_mps[i]);
		r->n_stages++;
	}
}

static void load_rig(wh_ydoc *doc, void *obj)
{
	rig *r = obj;
	wh_ysect top;
	r->loaded = 1;
	if (wh_yaml_open_root(&top, doc, top_keys, "a rig needs name and "
			      "pipe", "a rig file must be a mapping") < 0)
		return;
	wh_yaml_str(&top, "name", 1, r->name, sizeof r->name);
	wh_yaml_enum(&top, "kind", kinds, 0, &r->kind);
	load_pipe(&top, r);
	load_stages(&top, r);
}

/* ---- helpers ----------------------------------------------------------- */

/* A copy of base with one edit. */
static char *edited(const char *from, const char *to)
{
	return replaced(base, from, to);
}

/* Load text; returns what wh_yaml_load said (0: no error, -1). */
static int load(const char *text, rig *r, wh_diag *d)
{
	memset(r, 0, sizeof *r);
	r->kind = -1;
	wh_diag_init(d);
	return wh_yaml_load("t.yaml", text, strlen(text), "a rig file", d,
			    load_rig, r);
}

/* The edit must be refused, with `msg` among the messages. */
static void refused(const char *from, const char *to, const char *msg)
{
	char *t = edited(from, to);
	wh_diag d;
	rig r;
	int rc = load(t, &r, &d);
	if (rc == 0 || !strstr(text_of(&d), msg))
		print_error("edit '%s' -> '%s'\nwanted: %s\ngot:\n%s", from, to,
			    msg, text_of(&d));
	assert_int_equal(rc, -1);
	assert_non_null(strstr(text_of(&d), msg));
	wh_diag_free(&d);
	free(t);
}

static int near(double a, double b)
{
	return fabs(a - b) <= 1e-12 * fabs(b);
}

/* ---- tests ------------------------------------------------------------- */

static void test_values_and_marks(void **state)
{
	wh_diag d;
	rig r;
	int rc = load(base, &r, &d);
	if (rc < 0)
		print_error("%s", text_of(&d));
	assert_int_equal(rc, 0);
	assert_int_equal(d.errors, 0);
	assert_int_equal(d.warnings, 0);
	assert_string_equal(r.name, "test rig");
	assert_int_equal(r.kind, 0);
	assert_true(near(r.length_m, 40 * 0.3048));
	assert_true(near(r.angle_rad, 30 * WH_PI / 180));
	assert_true(r.ratio == 2.5);
	assert_int_equal(r.count, 2);
	assert_int_equal(r.open, 1);
	assert_int_equal(r.n_stages, 2);
	assert_true(near(r.speed_mps[0], 3 * WH_KN_MPS));
	assert_true(r.speed_mps[1] == 1.5);
	assert_int_equal(r.stage_line[0], 10); /* the flow mapping's '{' */
	assert_int_equal(r.stage_col[0], 5);
	assert_int_equal(r.stage_line[1], 11); /* a block mapping's first key */
	assert_int_equal(r.stage_col[1], 5);
	wh_diag_free(&d);
}

static void test_defaults(void **state)
{
	/* optional keys left out keep what the loader had */
	wh_diag d;
	rig r;
	char *t = edited("  angle: 30\n  ratio: 2.5\n  count: 2\n"
			 "  open: true\n", "");
	assert_int_equal(load(t, &r, &d), 0);
	assert_true(r.angle_rad == 0 && r.ratio == 0 && r.count == 0);
	assert_int_equal(r.open, 0);
	wh_diag_free(&d);
	free(t);
	t = edited("  open: true\n", "  open: False\n");
	assert_int_equal(load(t, &r, &d), 0);
	assert_int_equal(r.open, 0);
	wh_diag_free(&d);
	free(t);
}

static void test_keys(void **state)
{
	refused("  length: 40 ft\n", "  lenght: 40 ft\n",
		"t.yaml:4:3: unknown key 'lenght' in pipe (did you mean "
		"'length'?)\n");
	refused("  length: 40 ft\n", "  lenght: 40 ft\n",
		"t.yaml:4:3: pipe.length is required\n");
	refused("kind: pump\n", "knid: pump\n",
		"t.yaml:2:1: unknown key 'knid' at the top level (did you mean "
		"'kind'?)\n");
	refused("  count: 2\n", "  colour: red\n",
		"t.yaml:7:3: unknown key 'colour' in pipe\n");
	refused("  count: 2\n", "  count: 2\n  count: 3\n",
		"t.yaml:8:3: duplicate key 'count' in pipe (first at line 7)");
	refused("  - {speed: 3 kn}", "  - {speed: 3 kn, speed: 4}",
		"t.yaml:10:19: duplicate key 'speed' in stages[0] (first at "
		"line 10)");
	refused("  count: 2\n", "  [a]: 2\n",
		"t.yaml:7:3: keys in pipe must be names (got a sequence)");
}

static void test_required(void **state)
{
	refused("name: test rig\n", "",
		"t.yaml:1:1: name is required\n");
	refused("name: test rig\n", "name:\n",
		"t.yaml:1:1: name has no value\n");
	refused("name: test rig\n", "name: ''\n",
		"t.yaml:1:7: name must not be empty\n");
	refused("  - speed: 1.5 m/s\n", "  - {}\n",
		"t.yaml:11:5: stages[1].speed is required\n");
}

static void test_types(void **state)
{
	refused("  length: 40 ft\n", "  length: [40, 41]\n",
		"t.yaml:4:11: pipe.length must be a number (got a sequence)");
	refused("pipe:\n  length: 40 ft\n  angle: 30\n  ratio: 2.5\n"
		"  count: 2\n  open: true\n", "pipe: 3\n",
		"t.yaml:3:7: pipe must be a mapping of keys (got '3')");
	refused("name: test rig\n", "name: {first: test}\n",
		"t.yaml:1:7: name must be text (got a mapping)");
	refused("name: test rig\n", "name: a rather long name\n",
		"t.yaml:1:7: name is too long (18 bytes, at most 15)");
	refused("  open: true\n", "  open: yes\n",
		"t.yaml:8:9: pipe.open must be true or false (got 'yes')");
}

static void test_units_and_ranges(void **state)
{
	refused("  length: 40 ft\n", "  length: -3\n",
		"t.yaml:4:11: pipe.length must be > 0 (got -3)");
	refused("  length: 40 ft\n", "  length: 3 kn\n",
		"t.yaml:4:11: pipe.length: 'kn' is for a speed, not a length "
		"(use m, mm, ft, cable or nmi)");
	refused("  length: 40 ft\n", "  length: 40 feet\n",
		"t.yaml:4:11: pipe.length: unknown unit 'feet' for a length");
	refused("  length: 40 ft\n", "  length: .nan\n",
		"t.yaml:4:11: pipe.length: not a finite number");
	refused("  angle: 30\n", "  angle: 95\n",
		"t.yaml:5:10: pipe.angle must be >= 0 and <= 90 deg (got 95)");
	refused("  angle: 30\n", "  angle: 2 rad\n",
		"t.yaml:5:10: pipe.angle must be >= 0 and <= 90 deg (got "
		"2 rad)");
	refused("  ratio: 2.5\n", "  ratio: 976 m\n",
		"t.yaml:6:10: pipe.ratio: values in ship lengths are pure "
		"numbers (got '976 m')");
	refused("  ratio: 2.5\n", "  ratio: 25\n",
		"t.yaml:6:10: pipe.ratio must be > 0 and < 20 ship lengths "
		"(got 25)");
	refused("  count: 2\n", "  count: 2.5\n",
		"t.yaml:7:10: pipe.count must be a whole number >= 1 "
		"(got 2.5)");
	refused("  - {speed: 3 kn}", "  - {speed: 0 kn}",
		"t.yaml:10:13: stages[0].speed must be > 0 (got 0 kn)");
}

static void test_enum(void **state)
{
	refused("kind: pump\n", "kind: pmup\n",
		"t.yaml:2:7: kind must be one of pump, valve or tank (got "
		"'pmup'; did you mean 'pump'?)");
	refused("kind: pump\n", "kind: boiler\n",
		"t.yaml:2:7: kind must be one of pump, valve or tank (got "
		"'boiler')\n");
	refused("kind: pump\n", "kind: [pump]\n",
		"t.yaml:2:7: kind must be one of pump, valve or tank (got a "
		"sequence)");
}

static void test_sequences(void **state)
{
	refused("  - {speed: 3 kn}\n  - speed: 1.5 m/s\n", "  []\n",
		"t.yaml:10:3: stages is empty: it needs at least one entry");
	refused("stages:\n  - {speed: 3 kn}\n  - speed: 1.5 m/s\n",
		"stages: fast\n",
		"t.yaml:9:9: stages must be a sequence of stages (got 'fast')");
	refused("  - speed: 1.5 m/s\n", "  - 5\n",
		"t.yaml:11:5: stages[1] must be a mapping of keys (got '5')");
}

static void test_document(void **state)
{
	wh_diag d;
	rig r;
	assert_int_equal(load("", &r, &d), -1);
	assert_string_equal(text_of(&d), "t.yaml:1:1: the file is empty: a "
			    "rig needs name and pipe\n");
	wh_diag_free(&d);
	assert_int_equal(load("- 1\n", &r, &d), -1);
	assert_string_equal(text_of(&d), "t.yaml:1:1: a rig file must be a "
			    "mapping (got a sequence)\n");
	wh_diag_free(&d);
	assert_int_equal(load("name: [1,\n", &r, &d), -1);
	assert_int_equal(r.loaded, 0); /* no document to load */
	assert_non_null(strstr(text_of(&d), "t.yaml:2:1: yaml syntax error:"));
	wh_diag_free(&d);
	char *t = edited("", "---\nname: again\n");
	assert_int_equal(load(t, &r, &d), -1);
	assert_int_equal(r.loaded, 1);
	assert_int_equal(d.errors, 1);
	assert_string_equal(text_of(&d), "t.yaml:13:1: a rig file holds one "
			    "YAML document; a second one starts here\n");
	wh_diag_free(&d);
	free(t);
}

static void test_missing_file(void **state)
{
	wh_diag d;
	rig r = {0};
	wh_diag_init(&d);
	assert_int_equal(wh_yaml_load("/nonexistent/x.yaml", NULL, 0,
				      "a rig file", &d, load_rig, &r), -1);
	assert_int_equal(r.loaded, 0);
	assert_string_equal(text_of(&d), "cannot read '/nonexistent/x.yaml': "
			    "No such file or directory\n");
	wh_diag_free(&d);
}

/* A warning is said, but the load still succeeds. */
static void warn_about_name(wh_ydoc *doc, void *obj)
{
	wh_ysect top;
	char name[16];
	wh_yaml_open_root(&top, doc, NULL, "", "");
	wh_ynode *at = wh_yaml_str(&top, "name", 1, name, sizeof name);
	wh_yaml_warn(&top, at, "name", " '%s' is a dull name", name);
	wh_yaml_error_at(doc, NULL, "placed at the start");
	(void)obj;
}

static void test_warn_and_positions(void **state)
{
	wh_diag d;
	wh_diag_init(&d);
	assert_int_equal(wh_yaml_load("t.yaml", base, strlen(base), "a rig file",
				      &d, warn_about_name, NULL), -1);
	assert_int_equal(d.warnings, 1);
	assert_int_equal(d.errors, 1);
	assert_string_equal(text_of(&d), "t.yaml:1:7: warning: name 'test "
			    "rig' is a dull name\nt.yaml:1:1: placed at the "
			    "start\n");
	wh_diag_free(&d);
}

/* The return convention of core.h: 0 when it worked, -1 when not; an
 * optional section that is absent fails quietly. */
typedef struct conv {
	int root, child, absent, absent_required, not_map, item, num, bad_num,
	    name, bad_name;
	double x;
	int index;
} conv;

static void read_conv(wh_ydoc *doc, void *obj)
{
	static const char *const kinds_[] = {"pump", "valve", NULL};
	conv *c = obj;
	wh_ysect top, s;
	c->root = wh_yaml_open_root(&top, doc, NULL, "", "");
	c->child = wh_yaml_child(&top, "pipe", 1, NULL, &s);
	c->absent = wh_yaml_child(&top, "cover", 0, NULL, &s);
	c->absent_required = wh_yaml_child(&top, "lid", 1, NULL, &s);
	c->not_map = wh_yaml_child(&top, "name", 0, NULL, &s);
	wh_ynode *q = wh_yaml_seq(&top, "stages", 1, "stages");
	c->item = wh_yaml_open_item(&s, &top, "stages", 0,
				    wh_yaml_item(doc, q, 0), NULL);
	c->num = wh_yaml_read_num(&s, "speed", wh_yaml_value(&s, "speed", 1),
				  WH_DIM_SPEED, "kn", &c->x);
	c->bad_num = wh_yaml_read_num(&top, "name", wh_yaml_value(&top, "name", 1),
				      WH_DIM_SPEED, "kn", &c->x);
	c->name = wh_yaml_enum_node(&top, "kind", wh_yaml_value(&top, "kind", 1),
				    kinds_, &c->index);
	c->bad_name = wh_yaml_enum_node(&top, "name",
					wh_yaml_value(&top, "name", 1), kinds_,
					&c->index);
}

static void test_return_convention(void **state)
{
	wh_diag d;
	wh_diag_init(&d);
	conv c;
	memset(&c, 0, sizeof c);
	assert_int_equal(wh_yaml_load("t.yaml", base, strlen(base), "a rig file",
				      &d, read_conv, &c), -1);
	assert_int_equal(c.root, 0);
	assert_int_equal(c.child, 0);
	assert_int_equal(c.absent, -1);          /* quiet */
	assert_int_equal(c.absent_required, -1); /* "lid is required" */
	assert_int_equal(c.not_map, -1);         /* "name must be a mapping" */
	assert_int_equal(c.item, 0);
	assert_int_equal(c.num, 0);
	assert_true(fabs(c.x - 3 * WH_KN_MPS) < 1e-12);
	assert_int_equal(c.bad_num, -1);
	assert_int_equal(c.name, 0);
	assert_int_equal(c.bad_name, -1);
	assert_int_equal(d.errors, 4);
	assert_non_null(strstr(text_of(&d), "lid is required"));
	assert_null(strstr(text_of(&d), "cover"));
	wh_diag_free(&d);
}

/* The text must be refused before the loader runs, saying exactly msg. */
static void over_limit(const char *text, size_t len, const char *msg)
{
	wh_diag d;
	rig r = {0};
	wh_diag_init(&d);
	int rc = wh_yaml_load("t.yaml", text, len, "a rig file", &d, load_rig, &r);
	if (strcmp(text_of(&d), msg))
		print_error("wanted: %s\ngot:    %s", msg, text_of(&d));
	assert_int_equal(rc, -1);
	assert_int_equal(r.loaded, 0); /* Y3: nothing beyond a limit is loaded */
	assert_string_equal(text_of(&d), msg);
	wh_diag_free(&d);
}

/* Y3: every limit of core.h refused at the event that breaks it, and a
 * text just inside each limit loaded. */
static void test_limits(void **state)
{
	wh_buf b = {0};
	char msg[200];
	/* keys: the pipe with WH_YAML_MAX_KEYS keys is read (unknown ones
	 * reported), one more is refused at that key */
	wh_buf_printf(&b, "name: x\npipe:\n");
	for (int i = 0; i < WH_YAML_MAX_KEYS; i++)
		wh_buf_printf(&b, "  k%d: 1\n", i);
	wh_diag d;
	rig r = {0};
	wh_diag_init(&d);
	assert_int_equal(wh_yaml_load("t.yaml", b.data, b.len, "a rig file", &d,
				      load_rig, &r), -1);
	assert_int_equal(r.loaded, 1);
	wh_diag_free(&d);
	wh_buf_printf(&b, "  one_more: 1\n");
	snprintf(msg, sizeof msg, "t.yaml:%d:3: a mapping may hold at most %d keys "
		 "(the one from line 3 holds more)\n", WH_YAML_MAX_KEYS + 3,
		 WH_YAML_MAX_KEYS);
	over_limit(b.data, b.len, msg);
	wh_buf_free(&b);
	/* items */
	wh_buf_printf(&b, "stages:\n");
	for (int i = 0; i <= WH_YAML_MAX_ITEMS; i++)
		wh_buf_printf(&b, "  - 1\n");
	snprintf(msg, sizeof msg, "t.yaml:%d:5: a sequence may hold at most %d "
		 "items (the one from line 2 holds more)\n", WH_YAML_MAX_ITEMS + 2,
		 WH_YAML_MAX_ITEMS);
	over_limit(b.data, b.len, msg);
	wh_buf_free(&b);
	/* depth: WH_YAML_MAX_DEPTH levels of flow sequences, then one more */
	wh_buf_printf(&b, "a: ");
	for (int i = 1; i < WH_YAML_MAX_DEPTH; i++)
		wh_buf_printf(&b, "[");
	wh_buf_printf(&b, "[");
	snprintf(msg, sizeof msg, "t.yaml:1:%d: mappings and sequences may nest at "
		 "most %d deep\n", 3 + WH_YAML_MAX_DEPTH, WH_YAML_MAX_DEPTH);
	over_limit(b.data, b.len, msg);
	wh_buf_free(&b);
	/* one scalar too long */
	wh_buf_printf(&b, "name: ");
	for (int i = 0; i <= WH_YAML_MAX_SCALAR; i++)
		wh_buf_add(&b, "x", 1);
	snprintf(msg, sizeof msg, "t.yaml:1:7: a value may hold at most %d bytes "
		 "(got %d)\n", WH_YAML_MAX_SCALAR, WH_YAML_MAX_SCALAR + 1);
	over_limit(b.data, b.len, msg);
	wh_buf_free(&b);
	/* the whole text too long: refused before it is parsed at all */
	char *big = calloc(WH_YAML_MAX_BYTES + 2, 1);
	assert_non_null(big);
	memset(big, '#', WH_YAML_MAX_BYTES + 1);
	snprintf(msg, sizeof msg, "t.yaml: larger than %u MiB, the most wheelhouse "
		 "reads from a file of its kind\n", WH_YAML_MAX_BYTES >> 20);
	over_limit(big, WH_YAML_MAX_BYTES + 1, msg);
	free(big);
	/* aliases: one naming its own node, a cycle */
	over_limit("a: &x [1, *x]\n", 14, "t.yaml:1:11: an alias may not stand "
		   "inside the node it names (got *x)\n");
	/* a "billion laughs": each level ten aliases of the one before,
	 * refused at the alias that makes the expanded document too big */
	wh_buf_printf(&b, "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n");
	for (int i = 1; i < 9; i++)
		wh_buf_printf(&b, "l%d: &l%d [*l%d, *l%d, *l%d, *l%d, *l%d, *l%d, "
			      "*l%d, *l%d, *l%d, *l%d]\n", i, i, i - 1, i - 1, i - 1,
			      i - 1, i - 1, i - 1, i - 1, i - 1, i - 1, i - 1);
	wh_diag_init(&d);
	assert_int_equal(wh_yaml_load("t.yaml", b.data, b.len, "a rig file", &d,
				      load_rig, &r), -1);
	assert_non_null(strstr(text_of(&d), "nodes (values, mappings and "
			       "sequences, aliases expanded)\n"));
	assert_int_equal(d.errors, 1);
	wh_diag_free(&d);
	wh_buf_free(&b);
	/* an alias deep enough to nest beyond the limit once expanded */
	wh_buf_printf(&b, "a: &a ");
	for (int i = 0; i < WH_YAML_MAX_DEPTH - 2; i++)
		wh_buf_printf(&b, "[");
	for (int i = 0; i < WH_YAML_MAX_DEPTH - 2; i++)
		wh_buf_printf(&b, "]");
	wh_buf_printf(&b, "\nb: [[[*a]]]\n");
	snprintf(msg, sizeof msg, "t.yaml:2:7: mappings and sequences may nest at "
		 "most %d deep (aliases expanded)\n", WH_YAML_MAX_DEPTH);
	over_limit(b.data, b.len, msg);
	wh_buf_free(&b);
	/* anchors */
	for (int i = 0; i <= WH_YAML_MAX_ANCHORS; i++)
		wh_buf_printf(&b, "k%d: &a%d 1\n", i, i);
	snprintf(msg, sizeof msg, "t.yaml:%d:%d: a YAML input may hold at most %d "
		 "anchors\n", WH_YAML_MAX_ANCHORS + 1,
		 (int)strlen("kNNN: ") + 1, WH_YAML_MAX_ANCHORS);
	over_limit(b.data, b.len, msg);
	wh_buf_free(&b);
}

/* A root of any keys (as a vessel file's coefficients). */
static void load_any(wh_ydoc *doc, void *obj)
{
	wh_ysect top;
	wh_yaml_open_root(&top, doc, NULL, "", "");
	(void)obj;
}

/* Duplicates in a large mapping: each repeat found, with its first line
 * (the set of keys seen, not a scan of those before). */
static void test_many_duplicates(void **state)
{
	wh_buf b = {0};
	for (int i = 0; i < 900; i++)
		wh_buf_printf(&b, "k%d: 1\n", i);
	for (int i = 0; i < 900; i += 100)
		wh_buf_printf(&b, "k%d: 2\n", i);
	wh_diag d;
	wh_diag_init(&d);
	assert_int_equal(wh_yaml_load("t.yaml", b.data, b.len, "a rig file", &d,
				      load_any, NULL), -1);
	assert_int_equal(d.errors, 9);
	for (int i = 0; i < 900; i += 100) {
		char msg[120];
		snprintf(msg, sizeof msg, "t.yaml:%d:1: duplicate key 'k%d' at the "
			 "top level (first at line %d)\n", 901 + i / 100, i, 1 + i);
		assert_non_null(strstr(text_of(&d), msg));
	}
	assert_null(strstr(text_of(&d), "duplicate key 'k1'"));
	wh_diag_free(&d);
	wh_buf_free(&b);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_values_and_marks),
		cmocka_unit_test(test_defaults),
		cmocka_unit_test(test_keys),
		cmocka_unit_test(test_required),
		cmocka_unit_test(test_types),
		cmocka_unit_test(test_units_and_ranges),
		cmocka_unit_test(test_enum),
		cmocka_unit_test(test_sequences),
		cmocka_unit_test(test_document),
		cmocka_unit_test(test_missing_file),
		cmocka_unit_test(test_warn_and_positions),
		cmocka_unit_test(test_return_convention),
		cmocka_unit_test(test_limits),
		cmocka_unit_test(test_many_duplicates),
	};
	return cmocka_run_group_tests_name("yaml", tests, NULL, NULL);
}
