/*
 * layout.c - filling a part's frame from the top: title bar, headings,
 * paragraphs, lists and ruled tables with blank fields, shrunk as a whole
 * until they fit (never clipped), and numbers as the documents print them.
 *
 * A blank field (a value the vessel file does not give) is drawn as a
 * rule to write on, never as a made-up value.
 */
#include "docs/internal.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#define RULE_PT 0.5

double dx_fit(dl_page *pg, const double r[4], double base_pt, double min_k,
	      double fig_rel, dx_draw_fn *fn, void *ctx, int *fits)
{
	double k = 1;
	int mark = pg->n_ops;
	*fits = 0;
	for (int pass = 0; pass < 12; pass++) {
		dbox b = {.pg = pg, .x = r[0], .y = r[1], .w = r[2], .h = r[3],
			  .base_pt = base_pt, .k = k, .fig_rel = fig_rel};
		b.pad = 0.5 * dx_pt(&b);
		b.cy = b.y;
		fn(&b, ctx);
		double used = b.cy - b.y, room = b.h - b.pad;
		*fits = !b.overflow && used <= room + 0.01;
		if (*fits || k <= min_k || pass == 11)
			return k; /* fits, or as small as it may get: keep it */
		dl_page_rewind(pg, mark);
		/* text height goes with k; a part that fits by height alone
		 * but reports overflow (a chart without room) steps down */
		double f = used > room ? room / used : 0.92;
		k = fmax(min_k, k * fmin(0.97, f));
	}
	return k;
}

void dx_fit_report(const dx_ctx *x, const char *what, double k, int fits,
		   const char *path)
{
	if (!fits)
		wh_diag_error(x->d, NULL, 0, 0, "%s: part %s does not fit its cell even "
			      "with its type at %.0f %%; give it a larger cell or "
			      "smaller type in %s", x->doc, what, 100 * k, path);
	else if (k < 0.6)
		wh_diag_warn(x->d, NULL, 0, 0, "%s: part %s needed its type at %.0f %% "
			     "to fit; give it a larger cell in %s", x->doc, what,
			     100 * k, path);
}

double dx_poster_min_pt(double w_pt, double h_pt)
{
	/* A2: 420 x 594 mm */
	double a2 = (420 * 72 / 25.4) * (594 * 72 / 25.4);
	return DX_POSTER_MIN_PT_A2 * sqrt(w_pt * h_pt / a2);
}

void dx_type_report(wh_diag *d, const char *doc, double smallest_pt)
{
	if (smallest_pt < DX_MIN_READABLE_PT)
		wh_diag_warn(d, NULL, 0, 0, "%s: text as small as %.1f pt, below the "
			     "%.0f pt one reads at arm's length: use a larger paper",
			     doc, smallest_pt, DX_MIN_READABLE_PT);
}

static dl_font font(const dbox *b, double rel, dl_face face, dl_align al)
{
	return (dl_font){.face = face, .size_pt = dx_pt(b) * rel,
			 .color = DL_BLACK, .align = al};
}

void dx_title_bar(dbox *b, const char *plain)
{
	dl_style frame = {.width_pt = 1.2 * b->k, .stroke = DL_BLACK};
	dl_rect(b->pg, b->x, b->y, b->w, b->h, &frame);
	if (!plain || !*plain) {
		b->cy = b->y + b->pad;
		return;
	}
	char *m = dl_escape(plain);
	dl_font f = font(b, 1.3, DL_BOLD, DL_LEFT);
	f.color = DL_WHITE;
	dl_extent e;
	dl_text_measure(b->w - 2 * b->pad, &f, m, &e);
	double bar = e.h_pt + 0.6 * dx_pt(b);
	dl_style fill = {.fill = 1, .fill_color = DL_BLACK};
	dl_rect(b->pg, b->x, b->y, b->w, bar, &fill);
	dl_text(b->pg, b->x + b->pad, b->y + 0.3 * dx_pt(b), b->w - 2 * b->pad, 0,
		&f, m, NULL);
	free(m);
	b->cy = b->y + bar + 0.5 * dx_pt(b);
}

static void text_at_cy(dbox *b, const dl_font *f, const char *markup,
		       double indent)
{
	dl_extent e;
	double w = b->w - 2 * b->pad - indent;
	dl_text(b->pg, b->x + b->pad + indent, b->cy, w, 0, f, markup, &e);
	b->cy += e.h_pt;
	if (b->cy > dx_bottom(b) + 0.01)
		b->overflow = 1;
}

void dx_heading(dbox *b, const char *plain)
{
	char *m = dl_escape(plain);
	dl_font f = font(b, 1.1, DL_BOLD, DL_LEFT);
	b->cy += 0.2 * dx_pt(b);
	text_at_cy(b, &f, m, 0);
	b->cy += 0.15 * dx_pt(b);
	free(m);
}

void dx_para(dbox *b, const char *markup, double rel, dl_face face)
{
	dl_font f = font(b, rel > 0 ? rel : 1, face, DL_LEFT);
	text_at_cy(b, &f, markup, 0);
}

void dx_list(dbox *b, const char *plain)
{
	dl_font f = font(b, 1, DL_REGULAR, DL_LEFT);
	const char *s = plain;
	while (*s) {
		const char *e = strchr(s, '\n');
		size_t n = e ? (size_t)(e - s) : strlen(s);
		char *line = wh_xcalloc(n + 1, 1);
		memcpy(line, s, n);
		char *m = dl_escape(line);
		dl_text(b->pg, b->x + b->pad, b->cy, 0, 0, &f, "\u2022", NULL);
		text_at_cy(b, &f, m, 1.1 * dx_pt(b));
		free(m);
		free(line);
		s += n + (e ? 1 : 0);
	}
}

void dx_space(dbox *b, double lines)
{
	b->cy += lines * dx_pt(b);
}

/* A figure: a cell of the body whose text (after any markup tags) starts
 * with a number, read from a distance: set at DX_FIGURE_REL. */
static int is_figure(const char *s)
{
	if (!s)
		return 0;
	while (*s == '<') {
		const char *e = strchr(s, '>');
		if (!e)
			return 0;
		s = e + 1;
	}
	if (*s == '-')
		s++;
	else if (!strncmp(s, "\u2212", 3))
		s += 3;
	return *s >= '0' && *s <= '9';
}

void dx_table_draw(dbox *b, const dx_table *t)
{
	double sum = 0, fs = dx_pt(b) * (t->rel_size > 0 ? t->rel_size : 1);
	double fig = fmax(fs, b->fig_rel * dx_pt(b));
	for (int c = 0; c < t->ncols; c++)
		sum += t->w[c];
	double tw = b->w - 2 * b->pad, x0 = b->x + b->pad;
	double cp = 0.3 * fs; /* cell padding */
	double *cx = wh_xcalloc((size_t)t->ncols + 1, sizeof *cx);
	double *bl = wh_xcalloc((size_t)t->ncols, sizeof *bl);
	double *hc = wh_xcalloc((size_t)t->ncols, sizeof *hc);
	cx[0] = x0;
	for (int c = 0; c < t->ncols; c++)
		cx[c + 1] = cx[c] + tw * t->w[c] / sum;
	dl_style thin = {.width_pt = RULE_PT * b->k, .stroke = DL_GREY(0.55)};
	dl_style bold = {.width_pt = 1.0 * b->k, .stroke = DL_BLACK};
	dl_style blank = {.width_pt = 0.7 * b->k, .stroke = DL_BLACK};
	dl_line(b->pg, x0, b->cy, x0 + tw, b->cy, &bold);
	for (int r = 0; r < t->nrows; r++) {
		int head = r < t->head;
		double rh = 0, base = 0;
		dl_font f = {.face = head ? DL_BOLD : DL_REGULAR, .size_pt = fs,
			     .color = DL_BLACK};
		/* the row's height: its tallest cell, the cells on one
		 * baseline (figures are larger than their labels) */
		for (int c = 0; c < t->ncols; c++) {
			const char *s = t->cells[r * t->ncols + c];
			dl_extent e = {0};
			f.align = t->al[c];
			f.size_pt = !head && is_figure(s) ? fig : fs;
			dl_text_measure(cx[c + 1] - cx[c] - 2 * cp, &f, s ? s : "X", &e);
			bl[c] = e.baseline_pt;
			hc[c] = e.h_pt;
			base = fmax(base, e.baseline_pt);
		}
		for (int c = 0; c < t->ncols; c++)
			rh = fmax(rh, hc[c] + base - bl[c]);
		double top = b->cy + 0.5 * cp;
		for (int c = 0; c < t->ncols; c++) {
			const char *s = t->cells[r * t->ncols + c];
			f.align = t->al[c];
			f.size_pt = !head && is_figure(s) ? fig : fs;
			double w = cx[c + 1] - cx[c] - 2 * cp;
			if (s)
				dl_text(b->pg, cx[c] + cp, top + base - bl[c], w, 0, &f, s, NULL);
			else /* a blank field: a rule to write on */
				dl_line(b->pg, cx[c] + cp, top + base + 0.15 * fs,
					cx[c + 1] - cp, top + base + 0.15 * fs, &blank);
		}
		b->cy = top + rh + 0.5 * cp;
		int last = r == t->nrows - 1;
		dl_line(b->pg, x0, b->cy, x0 + tw, b->cy,
			last || r == t->head - 1 ? &bold : &thin);
		if (b->cy > dx_bottom(b) + 0.01)
			b->overflow = 1;
	}
	free(cx);
	free(hc);
	free(bl);
}

void dx_cell(dx_cells *c, const char *fmt, ...)
{
	if (c->n == c->cap) {
		c->cap = c->cap ? 2 * c->cap : 32;
		c->s = wh_xrealloc(c->s, (size_t)c->cap * sizeof *c->s);
	}
	if (!fmt) {
		c->s[c->n++] = NULL;
		return;
	}
	va_list ap;
	va_start(ap, fmt);
	wh_buf b = {0};
	char tmp[512];
	vsnprintf(tmp, sizeof tmp, fmt, ap);
	va_end(ap);
	wh_buf_add(&b, tmp, strlen(tmp));
	c->s[c->n++] = b.data ? b.data : wh_xstrdup("");
}

void dx_cells_free(dx_cells *c)
{
	for (int i = 0; i < c->n; i++)
		free(c->s[i]);
	free(c->s);
	memset(c, 0, sizeof *c);
}

const char *dx_num(char *buf, size_t n, double x, int dec)
{
	if (!isfinite(x))
		return NULL;
	char raw[64];
	wh_fmt_fixed(raw, sizeof raw, x, dec); /* C locale, no "-0.0" */
	/* group the whole part in threes with U+202F (narrow no-break space) */
	const char *digits = raw[0] == '-' ? raw + 1 : raw;
	const char *dot = strchr(digits, '.');
	size_t whole = dot ? (size_t)(dot - digits) : strlen(digits);
	char out[128];
	size_t o = 0;
	if (digits != raw)
		out[o++] = '-';
	for (size_t i = 0; i < whole; i++) {
		if (i && (whole - i) % 3 == 0 && whole > 4) {
			memcpy(out + o, "\u202f", 3);
			o += 3;
		}
		out[o++] = digits[i];
	}
	snprintf(out + o, sizeof out - o, "%s", dot ? dot : "");
	snprintf(buf, n, "%s", out);
	return buf;
}

const char *dx_mmss(char *buf, size_t n, double t_s)
{
	if (!isfinite(t_s))
		return NULL;
	long s = lround(t_s);
	if (s >= 60)
		snprintf(buf, n, "%ld min %02ld s", s / 60, s % 60);
	else
		snprintf(buf, n, "%ld s", s);
	return buf;
}

/* ---- labels, values and blank fields ------------------------------------ */

void dx_missing(const dx_ctx *x, const char *what)
{
	wh_buf *w = x->warned;
	char line[200];
	snprintf(line, sizeof line, "\n%s\n", what);
	if (w->data && strstr(w->data, line))
		return;
	if (!w->data)
		wh_buf_add(w, "\n", 1);
	wh_buf_add(w, line + 1, strlen(line + 1));
	wh_diag_warn(x->d, NULL, 0, 0, "%s: the vessel file gives no %s; the %s "
		     "prints a blank field to write on", x->doc, what, x->doc);
}

void dx_value(const dx_ctx *x, dx_cells *c, double v, int dec,
	      const char *unit, const char *what)
{
	char b[64];
	int close = !strncmp(unit, "\u00b0", 2); /* no space before a degree */
	if (dx_num(b, sizeof b, v, dec)) {
		if (close) {
			dx_cell(c, "%s%s", b, unit);
			dx_cell(c, "%s", "");
			return;
		}
		dx_cell(c, "%s", b);
	} else {
		if (what)
			dx_missing(x, what);
		dx_cell(c, NULL);
	}
	dx_cell(c, "%s", unit);
}

void dx_time_value(const dx_ctx *x, dx_cells *c, double t_s, const char *what)
{
	char b[64];
	if (dx_mmss(b, sizeof b, t_s))
		dx_cell(c, "%s", b);
	else {
		if (what)
			dx_missing(x, what);
		dx_cell(c, NULL);
	}
	dx_cell(c, "%s", "");
}

void dx_label_cell(dx_cells *c, const doc_part *p, const char *key)
{
	char *m = dl_escape(doc_label(p, key));
	dx_cell(c, "%s", m);
	free(m);
}

void dx_table_cells(dbox *b, dx_cells *c, int ncols, int head, const double *w,
		    const dl_align *al, double rel)
{
	dx_table t = {ncols, c->n / ncols, head, w, al, (const char *const *)c->s, rel};
	dx_table_draw(b, &t);
	dx_cells_free(c);
}

void dx_kv_table(dbox *b, dx_cells *c)
{
	static const double w[] = {0.52, 0.30, 0.18};
	static const dl_align al[] = {DL_LEFT, DL_RIGHT, DL_LEFT};
	dx_table_cells(b, c, 3, 0, w, al, 0);
}

void dx_para_label(dbox *b, const doc_part *p, const char *key, const char *tag,
		   double rel)
{
	char *m = dl_escape(doc_label(p, key)), buf[1024];
	snprintf(buf, sizeof buf, tag, m);
	dx_para(b, buf, rel, DL_REGULAR);
	free(m);
}

void doc_stamp(dl_doc *doc, const char *plain)
{
	char *m = dl_escape(plain);
	for (int i = 0; i < doc->n_pages; i++) {
		dl_page *pg = &doc->pages[i];
		/* 2.5 mm type on A4, more on a bigger sheet, in the top margin */
		double k = sqrt(pg->w_pt * pg->h_pt / (595.3 * 841.9));
		double mm = 72 / 25.4, size = 7 * (k > 1 ? k : 1);
		dl_font f = {.face = DL_BOLD, .size_pt = size, .color = DL_BLACK};
		dl_extent e;
		dl_text_measure(pg->w_pt - 10 * mm, &f, m, &e);
		dl_style white = {.fill = 1, .fill_color = DL_WHITE};
		dl_rect(pg, 4 * mm, 0.8 * mm, e.w_pt + 2 * mm, e.h_pt + 0.6 * mm, &white);
		dl_text(pg, 5 * mm, 1.1 * mm, pg->w_pt - 10 * mm, 0, &f, m, NULL);
	}
	free(m);
}
