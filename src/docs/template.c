/*
 * template.c - read a document layout (a file in templates/), with the
 * layout it inherits from if it names one, into a doc_template, checking
 * every value.
 *
 * A template places the parts of a document on a grid: the page (paper,
 * orientation, margin, gap between cells, base type size), the relative
 * widths of the grid's columns and heights of its rows, and one entry per
 * part naming the block that fills it, the cell it starts in, how many
 * columns and rows it spans, its title, and the labels the block prints.
 * Every word a document prints comes from its template, so that a yard can
 * translate or re-arrange a poster without touching C.  Which blocks exist
 * and which labels each needs is the document's business (poster.c,
 * pilot.c); it passes that as a table of doc_block_spec.
 *
 * Problems are reported like those of a vessel file, through core's
 * checked YAML layer:
 *
 *     templates/poster.yaml:41:11: parts[3].cell must lie inside the
 *     3 x 5 grid (got column 3, row 1)
 *
 * A template may inherit from another (its base) instead of repeating
 * it: `inherit: poster.yaml` names the base, relative to the inheriting
 * file's own folder.  The base is a whole template of the same kind, read
 * and checked first (its problems name the base file).  The inheritor then
 * gives only what it changes, and everything else is the base's:
 *
 *   - any top-level key (paper, orientation, margin, gap, type_size,
 *     pages, columns, rows) replaces the base's; `template` is still
 *     required and must be the base's kind;
 *   - each entry of `parts` changes one part of the base, found by its
 *     block and condition, or also by its `name` where several parts
 *     share a block (a pilot card's "fields"; any part may have a name,
 *     unique in its template); these say which part it is and cannot
 *     change.  The entry may change cell, span, page, title, columns,
 *     lines, fields and single labels, each on its own (a new cell keeps
 *     the base's span unless a span is given; new fields keep the labels
 *     the base has for them).  An entry that matches no part of the base,
 *     several, or a part an earlier entry changed, is an error at the
 *     entry; parts are neither added nor removed, and keep the base's
 *     order;
 *   - top-level `labels` replace that label in every part printing it
 *     (unless the part's own entry gives it).
 *
 * The merged template is checked like any other (cells inside the grid, no
 * overlap, every label present); a part the inheritor leaves alone but
 * which no longer fits is reported at the `inherit` line.  So are a base
 * that cannot be read, a base of another kind (a pilot_card for a poster)
 * and a base with errors of its own (after those).  The base may inherit
 * in turn, a chain of any length, since each link is a whole template; a
 * file met twice in the chain, a cycle, is refused at the `inherit` line
 * that closes it.
 *
 * A pilot card has two pages when double-sided: the pages share the
 * columns, have the same rows or rows of their own, and a part says which
 * page it is on.  A block that prints a list
 * of fields (the pilot card's "fields") takes them from the part, in the
 * part's order, each with its label.
 *
 * Invariants of a template returned:
 *   T1. n_cols, n_pages >= 1, and n_rows[page] >= 1 for every page (a
 *       template gives one list of rows for all pages, or one per page);
 *       every weight > 0.
 *   T2. every part lies inside the grid of its page, and no two parts
 *       share a cell.
 *   T3. every part has each label its block's spec lists and one per
 *       field it lists, and no other.
 */
#define _XOPEN_SOURCE 700 /* realpath */
#include "docs/docs.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const top_keys[] = {
	"template", "inherit", "paper", "orientation", "margin", "gap",
	"type_size", "pages", "columns", "rows", "labels", "parts", NULL};
static const char *const part_keys[] = {
	"block", "name", "page", "cell", "span", "title", "condition", "fields",
	"columns", "lines", "labels", NULL};
static const char *const orientation_names[] = {"landscape", "portrait", NULL};

#define PT_PER_M (72 / 0.0254)

typedef struct tload {
	doc_template *t;
	const char *kind;
	const doc_block_spec *specs;
	int max_pages;
	/* labels: at the top, shared by every part that needs them */
	wh_ysect shared;
	char **shared_text;
	int *shared_used;
	/* inheritance */
	const struct tload *heir;  /* the template inheriting this one */
	const char *real;          /* this file's real path; NULL: unknown */
	char wrong_kind[32];       /* a base of another kind: that kind */
	doc_template *base;        /* the template inherited, or NULL */
	char base_name[256];       /* ... as the inherit key names it */
} tload;

/* Where the merged template's part k came from, for messages: the entry
 * parts[idx] at node, or (idx -1) the base alone. */
typedef struct part_src {
	wh_ynode *node;
	wh_ynode *name_node;
	int idx;
	int page_given;
} part_src;

static void free_part(doc_part *p)
{
	for (int j = 0; j < p->n_labels; j++)
		free(p->labels[j].text);
	free(p->labels);
	free(p->fields);
	free(p->title);
	free(p->name);
}

/* A copy of n weights. */
static double *copy_weights(const double *w, int n)
{
	double *c = wh_xcalloc((size_t)n + 1, sizeof *c);
	if (n)
		memcpy(c, w, (size_t)n * sizeof *c);
	return c;
}

/* The base's part k in words: "the part 'stopping' (ballast) of
 * 'poster.yaml'", or by its name, or where blocks repeat its index. */
static const char *base_part_desc(const tload *L, int k, char *buf,
				  size_t cap)
{
	const doc_part *bp = &L->base->parts[k];
	const doc_block_spec *spec = &L->specs[bp->block];
	int same = 0;
	for (int j = 0; j < L->base->n_parts; j++)
		same += L->base->parts[j].block == bp->block &&
			(!spec->per_condition || L->base->parts[j].ballast == bp->ballast);
	if (bp->name)
		snprintf(buf, cap, "the part '%s' of '%s'", bp->name, L->base_name);
	else if (same > 1)
		snprintf(buf, cap, "parts[%d] of '%s' (block '%s')", k, L->base_name,
			 spec->name);
	else
		snprintf(buf, cap, "the part '%s'%s of '%s'", spec->name,
			 !spec->per_condition ? "" : bp->ballast ? " (ballast)"
							      : " (loaded)",
			 L->base_name);
	return buf;
}

/* The sequence q (named key in messages) of relative sizes. */
static void read_weight_seq(const wh_ysect *top, const char *key, wh_ynode *q,
			    double **out, int *n)
{
	size_t k = wh_yaml_len(q);
	*out = wh_xcalloc(k + 1, sizeof **out);
	*n = (int)k;
	for (size_t i = 0; i < k; i++) {
		wh_ynode *it = wh_yaml_item(top->doc, q, i);
		char name[48];
		snprintf(name, sizeof name, "%s[%zu]", key, i);
		double x = NAN;
		if (wh_yaml_read_num(top, name, it, WH_DIM_NONE, NULL, &x) == 0 &&
		    !(x > 0 && x < 1000))
			wh_yaml_err(top, it, name, " must be > 0 and < 1000 (got %g)", x);
		(*out)[i] = x;
	}
}

static void read_weights(const wh_ysect *top, const char *key, double **out,
			 int *n)
{
	wh_ynode *q = wh_yaml_seq(top, key, 1, "relative sizes");
	if (q)
		read_weight_seq(top, key, q, out, n);
}

/* rows: one list for every page, or a list of lists, one per page. */
static void read_rows(const wh_ysect *top, doc_template *t)
{
	wh_ynode *q = wh_yaml_seq(top, "rows", 1, "relative sizes");
	if (!q)
		return;
	wh_ynode *first = wh_yaml_item(top->doc, q, 0);
	int nested = !wh_yaml_scalar(first, NULL) && !wh_yaml_is_map(first);
	if (nested && (int)wh_yaml_len(q) != t->n_pages) {
		wh_yaml_err(top, q, "rows", " must hold one list per page (%d), or "
			    "one list for all (got %zu lists)", t->n_pages,
			    wh_yaml_len(q));
		return;
	}
	for (int pg = 0; pg < t->n_pages; pg++) {
		char key[32];
		snprintf(key, sizeof key, nested ? "rows[%d]" : "rows", pg);
		wh_ynode *seq = nested ? wh_yaml_item(top->doc, q, (size_t)pg) : q;
		if (nested && (wh_yaml_scalar(seq, NULL) || wh_yaml_is_map(seq) ||
			       !wh_yaml_len(seq))) {
			wh_yaml_err(top, seq, key, " must be a list of relative sizes");
			continue;
		}
		read_weight_seq(top, key, seq, &t->row_h[pg], &t->n_rows[pg]);
	}
}

/* A pair [a, b] of whole numbers >= lo. */
static wh_ynode *read_pair(const wh_ysect *s, const char *key, int lo,
			   int out[2])
{
	wh_ynode *q = wh_yaml_value(s, key, 0);
	if (!q)
		return NULL;
	if (wh_yaml_len(q) != 2 || wh_yaml_is_map(q) || wh_yaml_scalar(q, NULL)) {
		char got[64];
		wh_yaml_err(s, q, key, " must be [column, row] (got %s)",
			    wh_yaml_desc(q, 1, got, sizeof got));
		return NULL;
	}
	for (size_t i = 0; i < 2; i++) {
		double x = NAN;
		if (wh_yaml_read_num(s, key, wh_yaml_item(s->doc, q, i),
				      WH_DIM_NONE, NULL, &x) < 0)
			return NULL;
		if (!(x >= lo && x < 100 && x == floor(x))) {
			wh_yaml_err(s, q, key, " must hold whole numbers >= %d "
				    "(got %g)", lo, x);
			return NULL;
		}
		out[i] = (int)x;
	}
	return q;
}

/* Label text: a string, or a list of strings (one line each). */
static char *label_text(const wh_ysect *s, const char *key, wh_ynode *v)
{
	size_t n;
	const char *sc = wh_yaml_scalar(v, &n);
	char got[64];
	if (sc) {
		if (strlen(sc) != n) {
			wh_yaml_err(s, v, key, " holds a NUL byte");
			return NULL;
		}
		return wh_xstrdup(sc);
	}
	if (wh_yaml_is_map(v) || !wh_yaml_len(v)) {
		wh_yaml_err(s, v, key, " must be text or a list of lines (got %s)",
			    wh_yaml_desc(v, 1, got, sizeof got));
		return NULL;
	}
	wh_buf b = {0};
	for (size_t i = 0; i < wh_yaml_len(v); i++) {
		wh_ynode *it = wh_yaml_item(s->doc, v, i);
		const char *line = wh_yaml_scalar(it, NULL);
		if (!line) {
			wh_yaml_err(s, it, key, " must be a list of lines of text "
				    "(got %s)", wh_yaml_desc(it, 1, got, sizeof got));
			wh_buf_free(&b);
			return NULL;
		}
		wh_buf_printf(&b, "%s%s", i ? "\n" : "", line);
	}
	return b.data;
}

/* The labels a part needs: its block's, then one per field it lists. */
static void read_labels(const wh_ysect *ps, const doc_block_spec *spec,
			tload *L, doc_part *p, const doc_part *bp)
{
	wh_ysect ls;
	int n_block = 0;
	while (spec->labels && spec->labels[n_block])
		n_block++;
	int n_opt = 0;
	while (spec->optional && spec->optional[2 * n_opt])
		n_opt++;
	int n_req = n_block + p->n_fields, n_spec = n_req + n_opt;
	const char **need = wh_xcalloc((size_t)n_spec + 1, sizeof *need);
	for (int i = 0; i < n_block; i++)
		need[i] = spec->labels[i];
	for (int i = 0; i < p->n_fields; i++)
		need[n_block + i] = p->fields[i];
	/* the optional ones last, so the fields keep their places */
	for (int i = 0; i < n_opt; i++)
		need[n_req + i] = spec->optional[2 * i];
	p->labels = wh_xcalloc((size_t)(n_spec ? n_spec : 1), sizeof *p->labels);
	p->n_labels = n_spec;
	for (int i = 0; i < n_spec; i++)
		p->labels[i].key = need[i];
	wh_yaml_child(ps, "labels", 0, NULL, &ls);
	for (size_t i = 0; ls.node && i < wh_yaml_len(ls.node); i++) {
		wh_ynode *k, *v;
		wh_yaml_pair(ls.doc, ls.node, i, &k, &v);
		const char *key = wh_yaml_scalar(k, NULL);
		if (!key)
			continue;
		int at = -1;
		for (int j = 0; j < n_spec; j++)
			if (!strcmp(need[j], key))
				at = j;
		if (at < 0) {
			wh_yaml_err(&ls, k, key, ": block '%s' prints no such label%s",
				    spec->name, spec->fields ? " (and the part lists no such "
				    "field)" : "");
			continue;
		}
		if (p->labels[at].text)
			continue; /* a repeated key: reported when ls was opened */
		p->labels[at].text = label_text(&ls, key, v);
	}
	wh_ynode *k0;
	for (int j = 0; j < n_spec; j++) {
		if (p->labels[j].text || (ls.node && wh_yaml_find(&ls, need[j], &k0)))
			continue;
		/* a word the template shares among its parts */
		for (size_t i = 0; L->shared.node && i < wh_yaml_len(L->shared.node); i++) {
			wh_ynode *k, *v;
			wh_yaml_pair(L->shared.doc, L->shared.node, i, &k, &v);
			const char *key = wh_yaml_scalar(k, NULL);
			if (key && !strcmp(key, need[j]) && L->shared_text[i] &&
			    !p->labels[j].text) { /* the first, if repeated */
				p->labels[j].text = wh_xstrdup(L->shared_text[i]);
				L->shared_used[i] = 1;
			}
		}
		/* the base's, when inheriting */
		for (int i = 0; bp && !p->labels[j].text && i < bp->n_labels; i++)
			if (!strcmp(bp->labels[i].key, need[j]) && bp->labels[i].text)
				p->labels[j].text = wh_xstrdup(bp->labels[i].text);
		if (!p->labels[j].text && j >= n_req) /* optional: its default */
			p->labels[j].text = wh_xstrdup(spec->optional[2 * (j - n_req) + 1]);
		if (!p->labels[j].text)
			wh_yaml_err(ls.node ? &ls : ps, NULL, ls.node ? need[j] : "labels",
				    ls.node ? " is required by %s '%s'"
					    : ": '%s' is required by block '%s'",
				    ls.node ? (j < n_block ? "block" : "the field list of block")
					    : need[j], spec->name);
	}
	free(need);
}

/* The top-level labels, shared by the parts. */
static void read_shared(const wh_ysect *top, tload *L)
{
	if (wh_yaml_child(top, "labels", 0, NULL, &L->shared) < 0 || !L->shared.node)
		return;
	size_t n = wh_yaml_len(L->shared.node);
	L->shared_text = wh_xcalloc(n + 1, sizeof *L->shared_text);
	L->shared_used = wh_xcalloc(n + 1, sizeof *L->shared_used);
	for (size_t i = 0; i < n; i++) {
		wh_ynode *k, *v;
		wh_yaml_pair(L->shared.doc, L->shared.node, i, &k, &v);
		const char *key = wh_yaml_scalar(k, NULL);
		wh_ynode *first;
		wh_yaml_find(&L->shared, key ? key : "", &first);
		if (key && first == k) /* a repeat was reported at opening */
			L->shared_text[i] = label_text(&L->shared, key, v);
	}
}

/* A shared label no part prints is a typo or a leftover: say so. */
static void check_shared(tload *L)
{
	for (size_t i = 0; L->shared.node && i < wh_yaml_len(L->shared.node); i++) {
		wh_ynode *k, *v;
		wh_yaml_pair(L->shared.doc, L->shared.node, i, &k, &v);
		const char *key = wh_yaml_scalar(k, NULL);
		if (key && L->shared_text[i] && !L->shared_used[i])
			wh_yaml_err(&L->shared, k, key, ": no part prints this label");
		free(L->shared_text[i]);
	}
	free(L->shared_text);
	free(L->shared_used);
}

/* The fields a part lists: each one of its block's, once. */
static void read_fields(const wh_ysect *s, const doc_block_spec *spec,
			doc_part *p, int inherited)
{
	wh_ynode *q = wh_yaml_seq(s, "fields", spec->fields && !inherited,
				  "field names");
	if (!q)
		return;
	free(p->fields);
	p->fields = NULL, p->n_fields = 0;
	if (!spec->fields) {
		wh_yaml_err(s, q, "fields", ": block '%s' lists no fields; remove "
			    "the key", spec->name);
		return;
	}
	size_t n = wh_yaml_len(q);
	p->fields = wh_xcalloc(n, sizeof *p->fields);
	for (size_t i = 0; i < n; i++) {
		wh_ynode *it = wh_yaml_item(s->doc, q, i);
		char key[48];
		snprintf(key, sizeof key, "fields[%zu]", i);
		int f;
		if (wh_yaml_enum_node(s, key, it, spec->fields, &f) < 0)
			continue;
		int dup = 0;
		for (int j = 0; j < p->n_fields; j++)
			dup |= p->fields[j] == spec->fields[f];
		if (dup) {
			wh_yaml_err(s, it, key, ": '%s' is listed twice", spec->fields[f]);
			continue;
		}
		p->fields[p->n_fields++] = spec->fields[f];
	}
}

/* A whole number part.key in [lo, hi] into *out (left as is if absent). */
static void read_int(const wh_ysect *s, const char *key, int lo, int hi,
		     int *out)
{
	const wh_ynum spec = {key, WH_DIM_NONE, NULL, WH_YGE | WH_YLE | WH_YINT,
			      lo, hi};
	double x = NAN;
	if (wh_yaml_num(s, &spec, &x) && isfinite(x))
		*out = (int)x;
}

/* *p as the base's part bp, without its labels (read_labels makes them). */
static void copy_part(doc_part *p, const doc_part *bp)
{
	*p = *bp;
	p->title = wh_xstrdup(bp->title);
	p->name = bp->name ? wh_xstrdup(bp->name) : NULL;
	p->fields = bp->n_fields ? wh_xcalloc((size_t)bp->n_fields,
					      sizeof *p->fields) : NULL;
	for (int f = 0; f < bp->n_fields; f++)
		p->fields[f] = bp->fields[f];
	p->labels = NULL, p->n_labels = 0;
}

/* The part of the base that entry parts[i] (block b, condition cond,
 * name or NULL) changes: its index, or -1 reported. */
static int match_part(const wh_ysect *s, wh_ynode *n, size_t i, tload *L,
		      int b, int cond, const char *name)
{
	const doc_template *B = L->base;
	const doc_block_spec *spec = &L->specs[b];
	int k = -1, count = 0;
	for (int j = 0; j < B->n_parts; j++) {
		const doc_part *bp = &B->parts[j];
		if (bp->block == b && (!spec->per_condition || bp->ballast == (cond == 1)) &&
		    (!name || (bp->name && !strcmp(bp->name, name))))
			k = k < 0 ? j : k, count++;
	}
	char what[160];
	snprintf(what, sizeof what, "%s%s%s'%s'%s", name ? "part '" : "",
		 name ? name : "", name ? "' of block " : "block ", spec->name,
		 !spec->per_condition ? "" : cond == 1 ? " (ballast)" : " (loaded)");
	if (!count)
		wh_yaml_error_at(s->doc, n, "parts[%zu]: '%s' has no %s to change",
				 i, L->base_name, what);
	else if (count > 1)
		wh_yaml_error_at(s->doc, n, "parts[%zu]: '%s' has %d parts of %s: "
				 "give the one to change a name there, and here",
				 i, L->base_name, count, what);
	return count == 1 ? k : -1;
}

/* Entry parts[i] at n into *p: a part, or when inheriting, what changes
 * in the base's part it names (p starts as a copy of that part).  The
 * index of the part in the template made, or -1. */
static int read_part(const wh_ysect *top, wh_ynode *n, size_t i, tload *L,
		     doc_part *p, part_src *src)
{
	wh_ysect s;
	if (wh_yaml_open_item(&s, top, "parts", i, n, part_keys) < 0)
		return -1;
	int inherit = L->base != NULL;
	int nspec = 0;
	while (L->specs[nspec].name)
		nspec++;
	const char **names = wh_xcalloc((size_t)nspec + 1, sizeof *names);
	for (int k = 0; k < nspec; k++)
		names[k] = L->specs[k].name;
	int b = -1;
	wh_yaml_enum(&s, "block", names, 1, &b);
	free(names);
	char name[64] = "";
	wh_ynode *nn = wh_yaml_str(&s, "name", 0, name, sizeof name);
	src->node = n, src->name_node = nn, src->idx = (int)i;
	if (nn && !*name)
		wh_yaml_err(&s, nn, "name", " must not be empty");
	int cell[2] = {-1, -1}, span[2] = {1, 1};
	int cell_at = read_pair(&s, "cell", 0, cell) ? 1 : 0;
	wh_ynode *kk;
	if (!inherit && !wh_yaml_find(&s, "cell", &kk))
		wh_yaml_err(&s, NULL, "cell", " is required");
	int span_at = read_pair(&s, "span", 1, span) != NULL;
	char buf[256] = "";
	int title_at = wh_yaml_str(&s, "title", 0, buf, sizeof buf) != NULL;
	p->line = wh_yaml_line(n), p->column = wh_yaml_col(n);
	if (!inherit) {
		p->block = b;
		p->col = cell[0], p->row = cell[1], p->cell_at = cell_at;
		p->cols = span[0], p->rows = span[1];
		p->title = wh_xstrdup(buf);
		p->name = *name ? wh_xstrdup(name) : NULL;
		p->columns = 1;
	}
	if (b < 0)
		return -1;
	const doc_block_spec *spec = &L->specs[b];
	int cond = -1;
	static const char *const cond_names[] = {"loaded", "ballast", NULL};
	wh_ynode *cn = wh_yaml_enum(&s, "condition", cond_names, 0, &cond);
	if (cn && !spec->per_condition)
		wh_yaml_err(&s, cn, "condition", ": block '%s' draws one condition "
			    "of its own; remove the key", spec->name);
	if (!cn && spec->per_condition)
		wh_yaml_err(&s, NULL, "condition", " is required by block '%s' "
			    "(loaded or ballast)", spec->name);
	int k = (int)i;
	const doc_part *bp = NULL;
	if (inherit) {
		if (spec->per_condition && cond < 0)
			return -1;
		if ((k = match_part(&s, n, i, L, b, cond, *name ? name : NULL)) < 0)
			return -1;
		bp = &L->base->parts[k];
		copy_part(p, bp);
		p->line = wh_yaml_line(n), p->column = wh_yaml_col(n);
		if (cell_at)
			p->col = cell[0], p->row = cell[1];
		if (span_at)
			p->cols = span[0], p->rows = span[1];
		if (title_at) {
			free(p->title);
			p->title = wh_xstrdup(buf);
		}
	} else {
		p->ballast = cond == 1;
	}
	read_int(&s, "columns", 1, 4, &p->columns);
	read_int(&s, "lines", 0, 40, &p->lines);
	int page = p->page + 1;
	read_int(&s, "page", 1, L->max_pages, &page);
	p->page = page - 1;
	wh_ynode *pk = wh_yaml_find(&s, "page", &kk);
	src->page_given = pk != NULL;
	if (pk && p->page >= L->t->n_pages)
		wh_yaml_err(&s, pk, "page", " must be <= pages = %d", L->t->n_pages);
	read_fields(&s, spec, p, inherit);
	read_labels(&s, spec, L, p, bp);
	return k;
}

/* A part of the base no entry changes: as it is, but for the labels the
 * inheritor's top-level labels give. */
static void inherit_part(const wh_ysect *top, tload *L, const doc_part *bp,
			 doc_part *p)
{
	copy_part(p, bp);
	wh_ysect none = {.doc = top->doc, .node = NULL, .path = ""};
	read_labels(&none, &L->specs[bp->block], L, p, bp);
}

/* Part k of t as messages name it, into buf. */
static const char *part_desc(const tload *L, const part_src *src, int k,
			     char *buf, size_t cap)
{
	if (src[k].idx >= 0)
		snprintf(buf, cap, "parts[%d]", src[k].idx);
	else
		base_part_desc(L, k, buf, cap);
	return buf;
}

/* T2: on a page, inside the grid, no overlap.  A part an inheritor leaves
 * as it was in the base is reported at `inherit`. */
static void check_cells(const wh_ysect *top, tload *L, const part_src *src,
			wh_ynode *inherit_node)
{
	doc_template *t = L->t;
	int cells = t->n_cols * DOC_MAX_ROWS;
	int *owner = wh_xcalloc((size_t)(cells * DOC_MAX_PAGES), sizeof *owner);
	for (int i = 0; i < t->n_parts; i++) {
		doc_part *p = &t->parts[i];
		int here = src[i].idx >= 0;
		wh_ynode *n = here ? src[i].node : inherit_node;
		char key[32], me[320], other[320];
		snprintf(key, sizeof key, "parts[%d].cell", src[i].idx);
		part_desc(L, src, i, me, sizeof me);
		if (p->page >= t->n_pages && !src[i].page_given && p->block >= 0) {
			wh_yaml_err(top, n, here ? me : "inherit", "%s%s is on page "
				    "%d, beyond pages = %d: give it a page%s",
				    here ? "" : ": ", here ? "" : me, p->page + 1,
				    t->n_pages, here ? "" : " here");
			continue;
		}
		int rows = p->page < t->n_pages ? t->n_rows[p->page] : 0;
		if (!p->cell_at || !t->n_cols || !rows)
			continue;
		if (p->col + p->cols > t->n_cols || p->row + p->rows > rows) {
			if (here)
				wh_yaml_err(top, n, key, " with its span must lie inside "
					    "the %d x %d grid (got column %d, row %d, span "
					    "%d x %d)", t->n_cols, rows, p->col, p->row,
					    p->cols, p->rows);
			else
				wh_yaml_err(top, n, "inherit", ": %s keeps column %d, "
					    "row %d, span %d x %d, which must lie inside "
					    "the %d x %d grid: give it a cell here", me,
					    p->col, p->row, p->cols, p->rows, t->n_cols,
					    rows);
			continue;
		}
		for (int r = p->row; r < p->row + p->rows; r++)
			for (int c = p->col; c < p->col + p->cols; c++) {
				int *o = &owner[p->page * cells + r * t->n_cols + c];
				if (*o) {
					part_desc(L, src, *o - 1, other, sizeof other);
					const char *of_page = t->n_pages > 1 ? " of its page" : "";
					if (here)
						wh_yaml_err(top, n, key, " overlaps %s at column "
							    "%d, row %d%s", other, c, r, of_page);
					else
						wh_yaml_err(top, n, "inherit", ": %s keeps its "
							    "cell, which overlaps %s at column %d, "
							    "row %d%s: give it a cell here", me,
							    other, c, r, of_page);
					r = p->row + p->rows;
					break;
				}
				*o = i + 1;
			}
	}
	free(owner);
}

/* Two parts of one name. */
static void check_names(const wh_ysect *top, const doc_template *t,
			const part_src *src)
{
	for (int i = 0; i < t->n_parts; i++)
		for (int j = 0; j < i && t->parts[i].name; j++)
			if (t->parts[j].name && !strcmp(t->parts[i].name, t->parts[j].name)) {
				char key[32];
				snprintf(key, sizeof key, "parts[%d].name", i);
				wh_yaml_err(top, src[i].name_node, key, ": parts[%d] has "
					    "the name '%s' already", j, t->parts[i].name);
				break;
			}
}

static doc_template *load_template(const char *path, const char *text,
				   size_t len, tload *L, wh_diag *d);

/* The base named by top.inherit (at *at), loaded and checked, or NULL
 * (reported).  A missing file, a cycle or a base of another kind are
 * errors at the inherit line; the base's own problems name the base. */
static doc_template *load_base(const wh_ysect *top, tload *L, wh_ynode **at)
{
	char *rel = L->base_name;
	wh_ynode *k;
	if (!(*at = wh_yaml_find(top, "inherit", &k)) ||
	    !wh_yaml_str(top, "inherit", 1, rel, sizeof L->base_name))
		return NULL;
	/* relative to the folder of the inheriting file */
	const char *slash = strrchr(L->t->path, '/');
	int dir = rel[0] == '/' || !slash ? 0 : (int)(slash - L->t->path + 1);
	wh_buf path = {0};
	wh_buf_printf(&path, "%.*s%s", dir, L->t->path, rel);
	wh_diag rd;
	wh_diag_init(&rd);
	size_t len;
	char *text = wh_read_text(path.data, &len, &rd);
	char *real = text ? realpath(path.data, NULL) : NULL;
	doc_template *b = NULL;
	if (!text) {
		size_t n = rd.text ? strcspn(rd.text, "\n") : 0;
		wh_yaml_err(top, *at, "inherit", ": %.*s", (int)n,
			    rd.text ? rd.text : "");
	} else if (real && L->real && !strcmp(real, L->real)) {
		wh_yaml_err(top, *at, "inherit", ": a template cannot inherit "
			    "from itself");
	} else {
		const tload *c = L->heir;
		while (c && !(real && c->real && !strcmp(real, c->real)))
			c = c->heir;
		if (c)
			wh_yaml_err(top, *at, "inherit", ": '%s' inherits from this "
				    "template: a cycle", rel);
		else {
			tload B = {.kind = L->kind, .specs = L->specs,
				   .max_pages = L->max_pages, .heir = L, .real = real};
			b = load_template(path.data, text, len, &B,
					  wh_yaml_diag(top->doc));
			if (!b)
				wh_yaml_err(top, *at, "inherit", ": '%s' has errors",
					    rel);
			else if (B.wrong_kind[0]) {
				wh_yaml_err(top, *at, "inherit", ": '%s' is a %s "
					    "template, not a %s", rel, B.wrong_kind,
					    L->kind);
				doc_template_free(b);
				b = NULL;
			}
		}
	}
	free(real);
	free(text);
	wh_buf_free(&path);
	wh_diag_free(&rd);
	return b;
}

/* The parts of an inheriting template: the base's, changed by the entries
 * of parts (NULL: none). */
static void inherit_parts(const wh_ysect *top, wh_ynode *parts, tload *L,
			  wh_ynode *inherit_node)
{
	doc_template *t = L->t;
	const doc_template *B = L->base;
	t->n_parts = B->n_parts;
	t->parts = wh_xcalloc((size_t)t->n_parts, sizeof *t->parts);
	part_src *src = wh_xcalloc((size_t)t->n_parts, sizeof *src);
	for (int k = 0; k < t->n_parts; k++)
		src[k].idx = -1;
	int lost = 0; /* an entry that changes no part (reported) */
	for (size_t j = 0; parts && j < wh_yaml_len(parts); j++) {
		doc_part p = {.block = -1};
		part_src ps = {0};
		wh_ynode *n = wh_yaml_item(top->doc, parts, j);
		int k = read_part(top, n, j, L, &p, &ps);
		if (k >= 0 && src[k].idx >= 0) {
			wh_yaml_error_at(top->doc, n, "parts[%zu] changes the same "
					 "part as parts[%d]", j, src[k].idx);
			k = -1;
		}
		if (k < 0) {
			free_part(&p);
			lost = 1;
			continue;
		}
		t->parts[k] = p, src[k] = ps;
	}
	for (int k = 0; k < t->n_parts; k++)
		if (src[k].idx < 0)
			inherit_part(top, L, &B->parts[k], &t->parts[k]);
	/* the part a lost entry meant would be reported again here */
	if (!lost)
		check_cells(top, L, src, inherit_node);
	free(src);
}

static void load_root(wh_ydoc *doc, void *obj)
{
	tload *L = obj;
	doc_template *t = L->t;
	wh_ysect top;
	if (wh_yaml_open_root(&top, doc, top_keys, "a template needs template, "
			       "paper, columns, rows and parts",
			       "a template must be a mapping (template, paper, "
			       "columns, rows, parts)") < 0)
		return;
	char kind[32] = "";
	wh_ynode *k = wh_yaml_str(&top, "template", 1, kind, sizeof kind);
	if (k && strcmp(kind, L->kind)) {
		if (L->heir) { /* a base: the inheritor says so */
			snprintf(L->wrong_kind, sizeof L->wrong_kind, "%s", kind);
			return;
		}
		wh_yaml_err(&top, k, "template", " must be '%s' here (got '%s')",
			    L->kind, kind);
		if (wh_yaml_find(&top, "inherit", &k))
			return;
	}
	wh_ynode *in = NULL;
	const doc_template *B = L->base = load_base(&top, L, &in);
	if (in && !B)
		return;
	if (B) {
		memcpy(t->paper, B->paper, sizeof t->paper);
		t->landscape = B->landscape;
		t->margin_pt = B->margin_pt, t->gap_pt = B->gap_pt;
		t->type_pt = B->type_pt;
	}
	wh_ynode *pn = wh_yaml_str(&top, "paper", !B, t->paper, sizeof t->paper);
	double w, h;
	if (pn && dl_paper(t->paper, 1, &w, &h) < 0)
		wh_yaml_err(&top, pn, "paper", " must be A0 to A5, Letter, Tabloid "
			    "or WxHmm (got '%s')", t->paper);
	int o = B && !B->landscape;
	wh_yaml_enum(&top, "orientation", orientation_names, 0, &o);
	t->landscape = o == 0;
	static const wh_ynum margin = {"margin", WH_DIM_LENGTH, "mm",
				       WH_YGE | WH_YLT, 0, 100};
	static const wh_ynum gap = {"gap", WH_DIM_LENGTH, "mm", WH_YGE | WH_YLT,
				    0, 50};
	static const wh_ynum type = {"type_size", WH_DIM_NONE, "pt",
				     WH_YGE | WH_YLE, 4, 72};
	double m_m = 0.010, g_m = 0.004, ty = 9;
	/* an inheritor keeps the base's sizes exactly unless it gives them */
	if (wh_yaml_num(&top, &margin, &m_m) || !B)
		t->margin_pt = m_m * PT_PER_M;
	if (wh_yaml_num(&top, &gap, &g_m) || !B)
		t->gap_pt = g_m * PT_PER_M;
	if (wh_yaml_num(&top, &type, &ty) || !B)
		t->type_pt = ty;
	t->n_pages = B ? B->n_pages : 1;
	if (L->max_pages > 1)
		read_int(&top, "pages", 1, L->max_pages, &t->n_pages);
	else if (wh_yaml_find(&top, "pages", &k))
		wh_yaml_err(&top, k, "pages", ": a %s has one page; remove the key",
			    L->kind);
	if (!B || wh_yaml_find(&top, "columns", &k))
		read_weights(&top, "columns", &t->col_w, &t->n_cols);
	else
		t->col_w = copy_weights(B->col_w, t->n_cols = B->n_cols);
	if (!B || wh_yaml_find(&top, "rows", &k))
		read_rows(&top, t);
	else if (t->n_pages != B->n_pages)
		wh_yaml_err(&top, wh_yaml_find(&top, "pages", &k), "pages", ": the "
			    "rows of '%s' are for %d page%s; give the rows here too",
			    L->base_name, B->n_pages, B->n_pages > 1 ? "s" : "");
	else
		for (int pg = 0; pg < t->n_pages; pg++)
			t->row_h[pg] = copy_weights(B->row_h[pg],
						    t->n_rows[pg] = B->n_rows[pg]);
	for (int pg = 0; pg < t->n_pages; pg++)
		if (t->n_rows[pg] > DOC_MAX_ROWS) {
			wh_yaml_err(&top, NULL, "rows", " must be at most %d (got %d)",
				    DOC_MAX_ROWS, t->n_rows[pg]);
			t->n_rows[pg] = 0;
		}
	read_shared(&top, L);
	wh_ynode *parts = wh_yaml_seq(&top, "parts", !B, "parts");
	if (B) {
		inherit_parts(&top, parts, L, in);
		check_shared(L);
		return;
	}
	if (!parts) {
		check_shared(L);
		return;
	}
	t->n_parts = (int)wh_yaml_len(parts);
	t->parts = wh_xcalloc((size_t)t->n_parts, sizeof *t->parts);
	part_src *src = wh_xcalloc((size_t)t->n_parts, sizeof *src);
	for (int i = 0; i < t->n_parts; i++) {
		t->parts[i].block = -1;
		src[i].idx = i;
		src[i].node = wh_yaml_item(doc, parts, (size_t)i);
		read_part(&top, src[i].node, (size_t)i, L, &t->parts[i], &src[i]);
	}
	check_names(&top, t, src);
	check_cells(&top, L, src, NULL);
	check_shared(L);
	free(src);
}

/* Load the template at path (its text, when not NULL) with L (but for t). */
static doc_template *load_template(const char *path, const char *text,
				   size_t len, tload *L, wh_diag *d)
{
	doc_template *t = L->t = wh_xcalloc(1, sizeof *t);
	t->path = wh_xstrdup(path);
	char what[48];
	snprintf(what, sizeof what, "a %s template", L->kind);
	int ok = wh_yaml_load(path, text, len, what, d, load_root, L) == 0;
	doc_template_free(L->base);
	L->base = NULL;
	if (!ok) {
		doc_template_free(t);
		return NULL;
	}
	return t;
}

doc_template *doc_template_load(const char *path, const char *kind,
				const doc_block_spec *specs, int max_pages,
				wh_diag *d)
{
	char *real = realpath(path, NULL);
	tload L = {.kind = kind, .specs = specs,
		   .max_pages = max_pages > 0 ? max_pages : 1, .real = real};
	doc_template *t = load_template(path, NULL, 0, &L, d);
	free(real);
	return t;
}

void doc_template_free(doc_template *t)
{
	if (!t)
		return;
	for (int i = 0; i < t->n_parts; i++)
		free_part(&t->parts[i]);
	free(t->parts);
	free(t->col_w);
	for (int pg = 0; pg < DOC_MAX_PAGES; pg++)
		free(t->row_h[pg]);
	free(t->path);
	free(t);
}

const char *doc_label(const doc_part *p, const char *key)
{
	for (int i = 0; i < p->n_labels; i++)
		if (!strcmp(p->labels[i].key, key))
			return p->labels[i].text ? p->labels[i].text : "";
	return key; /* a block asking for a label its spec lacks: visible */
}

void doc_part_rect(const doc_template *t, const doc_part *p, double page_w,
		   double page_h, double scale, double r[4])
{
	double m = t->margin_pt * scale, g = t->gap_pt * scale;
	double sw = 0, sh = 0;
	for (int i = 0; i < t->n_cols; i++)
		sw += t->col_w[i];
	const double *rh = t->row_h[p->page];
	int nr = t->n_rows[p->page];
	for (int i = 0; i < nr; i++)
		sh += rh[i];
	double aw = page_w - 2 * m - g * (t->n_cols - 1);
	double ah = page_h - 2 * m - g * (nr - 1);
	double x = m, y = m, w = 0, h = 0;
	for (int i = 0; i < p->col; i++)
		x += aw * t->col_w[i] / sw + g;
	for (int i = 0; i < p->row; i++)
		y += ah * rh[i] / sh + g;
	for (int i = p->col; i < p->col + p->cols; i++)
		w += aw * t->col_w[i] / sw + (i > p->col ? g : 0);
	for (int i = p->row; i < p->row + p->rows; i++)
		h += ah * rh[i] / sh + (i > p->row ? g : 0);
	r[0] = x, r[1] = y, r[2] = w, r[3] = h;
}

int doc_template_page(const doc_template *t, double *w, double *h,
		      double *scale, wh_diag *d)
{
	double tw, th;
	if (dl_paper(t->paper, t->landscape, &tw, &th) < 0) {
		wh_diag_error(d, t->path, 0, 0, "unknown paper '%s'", t->paper);
		return -1;
	}
	if (!(*w > 0 && *h > 0))
		*w = tw, *h = th;
	*scale = sqrt((*w * *h) / (tw * th));
	return 0;
}
