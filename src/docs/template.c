/*
 * template.c - read a document layout (a file in templates/) into a
 * doc_template, checking every value.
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
#include "docs/docs.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const top_keys[] = {
	"template", "paper", "orientation", "margin", "gap", "type_size",
	"pages", "columns", "rows", "labels", "parts", NULL};
static const char *const part_keys[] = {
	"block", "page", "cell", "span", "title", "condition", "fields",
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
} tload;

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
			tload *L, doc_part *p)
{
	wh_ysect ls;
	int n_block = 0;
	while (spec->labels && spec->labels[n_block])
		n_block++;
	int n_spec = n_block + p->n_fields;
	const char **need = wh_xcalloc((size_t)n_spec + 1, sizeof *need);
	for (int i = 0; i < n_block; i++)
		need[i] = spec->labels[i];
	for (int i = 0; i < p->n_fields; i++)
		need[n_block + i] = p->fields[i];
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
			if (key && !strcmp(key, need[j]) && L->shared_text[i]) {
				p->labels[j].text = wh_xstrdup(L->shared_text[i]);
				L->shared_used[i] = 1;
			}
		}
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
		if (key)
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
			doc_part *p)
{
	wh_ynode *q = wh_yaml_seq(s, "fields", spec->fields != NULL, "field names");
	if (!q)
		return;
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

static void read_part(const wh_ysect *top, wh_ynode *n, size_t i, tload *L,
		      doc_part *p)
{
	wh_ysect s;
	if (wh_yaml_open_item(&s, top, "parts", i, n, part_keys) < 0)
		return;
	p->line = wh_yaml_line(n), p->column = wh_yaml_col(n);
	int nspec = 0;
	while (L->specs[nspec].name)
		nspec++;
	const char **names = wh_xcalloc((size_t)nspec + 1, sizeof *names);
	for (int k = 0; k < nspec; k++)
		names[k] = L->specs[k].name;
	int b = -1;
	wh_yaml_enum(&s, "block", names, 1, &b);
	free(names);
	p->block = b;
	int cell[2] = {-1, -1}, span[2] = {1, 1};
	p->cell_at = read_pair(&s, "cell", 0, cell) ? 1 : 0;
	wh_ynode *kk;
	if (!wh_yaml_find(&s, "cell", &kk))
		wh_yaml_err(&s, NULL, "cell", " is required");
	read_pair(&s, "span", 1, span);
	p->col = cell[0], p->row = cell[1], p->cols = span[0], p->rows = span[1];
	char buf[256] = "";
	wh_yaml_str(&s, "title", 0, buf, sizeof buf);
	p->title = wh_xstrdup(buf);
	if (b < 0)
		return;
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
	p->ballast = cond == 1;
	p->columns = 1;
	read_int(&s, "columns", 1, 4, &p->columns);
	read_int(&s, "lines", 0, 40, &p->lines);
	int page = 1;
	read_int(&s, "page", 1, L->max_pages, &page);
	p->page = page - 1;
	if (p->page >= L->t->n_pages) {
		wh_ynode *kk2;
		wh_yaml_err(&s, wh_yaml_find(&s, "page", &kk2), "page", " must be <= "
			    "pages = %d", L->t->n_pages);
	}
	read_fields(&s, spec, p);
	read_labels(&s, spec, L, p);
}

/* T2: inside the grid, no overlap. */
static void check_cells(const wh_ysect *top, wh_ynode *parts, doc_template *t)
{
	int cells = t->n_cols * DOC_MAX_ROWS;
	int *owner = wh_xcalloc((size_t)(cells * DOC_MAX_PAGES), sizeof *owner);
	for (int i = 0; i < t->n_parts; i++) {
		doc_part *p = &t->parts[i];
		int rows = p->page < t->n_pages ? t->n_rows[p->page] : 0;
		if (!p->cell_at || !t->n_cols || !rows)
			continue;
		wh_ynode *n = wh_yaml_item(top->doc, parts, (size_t)i);
		char key[32];
		snprintf(key, sizeof key, "parts[%d].cell", i);
		if (p->col + p->cols > t->n_cols || p->row + p->rows > rows) {
			wh_yaml_err(top, n, key, " with its span must lie inside the "
				    "%d x %d grid (got column %d, row %d, span %d x %d)",
				    t->n_cols, rows, p->col, p->row, p->cols,
				    p->rows);
			continue;
		}
		for (int r = p->row; r < p->row + p->rows; r++)
			for (int c = p->col; c < p->col + p->cols; c++) {
				int *o = &owner[(p->page < t->n_pages ? p->page : 0) * cells +
						 r * t->n_cols + c];
				if (*o) {
					wh_yaml_err(top, n, key, " overlaps parts[%d] at "
						    "column %d, row %d%s", *o - 1, c, r,
						    t->n_pages > 1 ? " of its page" : "");
					r = p->row + p->rows;
					break;
				}
				*o = i + 1;
			}
	}
	free(owner);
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
	if (k && strcmp(kind, L->kind))
		wh_yaml_err(&top, k, "template", " must be '%s' here (got '%s')",
			    L->kind, kind);
	wh_ynode *pn = wh_yaml_str(&top, "paper", 1, t->paper, sizeof t->paper);
	double w, h;
	if (pn && dl_paper(t->paper, 1, &w, &h) < 0)
		wh_yaml_err(&top, pn, "paper", " must be A0 to A5, Letter, Tabloid "
			    "or WxHmm (got '%s')", t->paper);
	int o = 0;
	wh_yaml_enum(&top, "orientation", orientation_names, 0, &o);
	t->landscape = o == 0;
	static const wh_ynum margin = {"margin", WH_DIM_LENGTH, "mm",
				       WH_YGE | WH_YLT, 0, 100};
	static const wh_ynum gap = {"gap", WH_DIM_LENGTH, "mm", WH_YGE | WH_YLT,
				    0, 50};
	static const wh_ynum type = {"type_size", WH_DIM_NONE, "pt",
				     WH_YGE | WH_YLE, 4, 72};
	double m_m = 0.010, g_m = 0.004, ty = 9;
	wh_yaml_num(&top, &margin, &m_m);
	wh_yaml_num(&top, &gap, &g_m);
	wh_yaml_num(&top, &type, &ty);
	t->margin_pt = m_m * PT_PER_M, t->gap_pt = g_m * PT_PER_M;
	t->type_pt = ty;
	t->n_pages = 1;
	if (L->max_pages > 1)
		read_int(&top, "pages", 1, L->max_pages, &t->n_pages);
	else if (wh_yaml_find(&top, "pages", &k))
		wh_yaml_err(&top, k, "pages", ": a %s has one page; remove the key",
			    L->kind);
	read_weights(&top, "columns", &t->col_w, &t->n_cols);
	read_rows(&top, t);
	for (int pg = 0; pg < t->n_pages; pg++)
		if (t->n_rows[pg] > DOC_MAX_ROWS) {
			wh_yaml_err(&top, NULL, "rows", " must be at most %d (got %d)",
				    DOC_MAX_ROWS, t->n_rows[pg]);
			t->n_rows[pg] = 0;
		}
	read_shared(&top, L);
	wh_ynode *parts = wh_yaml_seq(&top, "parts", 1, "parts");
	if (!parts) {
		check_shared(L);
		return;
	}
	t->n_parts = (int)wh_yaml_len(parts);
	t->parts = wh_xcalloc((size_t)t->n_parts, sizeof *t->parts);
	for (int i = 0; i < t->n_parts; i++) {
		t->parts[i].block = -1;
		read_part(&top, wh_yaml_item(doc, parts, (size_t)i), (size_t)i, L,
			  &t->parts[i]);
	}
	check_cells(&top, parts, t);
	check_shared(L);
}

doc_template *doc_template_load(const char *path, const char *kind,
				const doc_block_spec *specs, int max_pages,
				wh_diag *d)
{
	doc_template *t = wh_xcalloc(1, sizeof *t);
	t->path = wh_xstrdup(path);
	tload L = {.t = t, .kind = kind, .specs = specs,
		   .max_pages = max_pages > 0 ? max_pages : 1};
	char what[48];
	snprintf(what, sizeof what, "a %s template", kind);
	if (wh_yaml_load(path, NULL, 0, what, d, load_root, &L) < 0) {
		doc_template_free(t);
		return NULL;
	}
	return t;
}

void doc_template_free(doc_template *t)
{
	if (!t)
		return;
	for (int i = 0; i < t->n_parts; i++) {
		for (int j = 0; j < t->parts[i].n_labels; j++)
			free(t->parts[i].labels[j].text);
		free(t->parts[i].labels);
		free(t->parts[i].fields);
		free(t->parts[i].title);
	}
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
