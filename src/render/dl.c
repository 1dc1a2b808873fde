/*
 * dl.c - the display list: pages of operations, their text dump, paper
 * sizes.
 *
 * The dump is the golden format: one operation a line, every number with
 * three decimals in points (five for colours and transforms), strings
 * quoted with C escapes.  It depends on nothing but the list, so it is the
 * same on every machine.
 */
#include "render/render.h"
#include "render/internal.h"

#include <assert.h>
#include <time.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

int dl_source_date_epoch(long long *epoch, char *why, size_t n)
{
	const char *s = getenv("SOURCE_DATE_EPOCH");
	if (!s || !*s)
		return 0;
	/* decimal digits only: no sign, space, "0x", exponent or fraction,
	 * and few enough that strtoll cannot overflow */
	size_t k = strspn(s, "0123456789");
	long long e = k == strlen(s) && k <= 12 ? strtoll(s, NULL, 10) : -1;
	if (e < 0 || e > DL_EPOCH_MAX) {
		snprintf(why, n, "SOURCE_DATE_EPOCH must be a whole number of "
			 "seconds from 0 to %lld (9999-12-31T23:59:59Z, the "
			 "last date a PDF can hold) (got '%.40s')", DL_EPOCH_MAX, s);
		return -1;
	}
	*epoch = e;
	return 1;
}

void dl_doc_init(dl_doc *d, long long fallback)
{
	char why[200];
	long long e;
	memset(d, 0, sizeof *d);
	/* a command refuses a bad SOURCE_DATE_EPOCH before it works (cli);
	 * whatever else calls this gets its fallback */
	d->epoch = dl_source_date_epoch(&e, why, sizeof why) == 1 ? e : fallback;
	if (d->epoch < 0 || d->epoch > DL_EPOCH_MAX)
		d->epoch = 0;
	snprintf(d->creator, sizeof d->creator, "wheelhouse %s", WH_VERSION);
}

void dl_doc_time(const dl_doc *d, struct tm *tm)
{
	time_t t = (time_t)d->epoch;
	/* dl_doc_init keeps the epoch within 0 .. DL_EPOCH_MAX, a date
	 * gmtime can always give */
	assert(d->epoch >= 0 && d->epoch <= DL_EPOCH_MAX);
	if (!gmtime_r(&t, tm))
		memset(tm, 0, sizeof *tm);
}

static void op_free(dl_op *o)
{
	free(o->verbs);
	free(o->pts);
	free(o->text);
	free(o->png);
	free(o->target);
}

void dl_doc_free(dl_doc *d)
{
	for (int i = 0; i < d->n_pages; i++) {
		for (int k = 0; k < d->pages[i].n_ops; k++)
			op_free(&d->pages[i].ops[k]);
		free(d->pages[i].ops);
	}
	free(d->pages);
	d->pages = NULL;
	d->n_pages = d->cap = 0;
}

dl_page *dl_page_add(dl_doc *d, double w, double h, const char *label)
{
	if (d->n_pages == d->cap) {
		d->cap = d->cap ? 2 * d->cap : 4;
		d->pages = wh_xrealloc(d->pages, (size_t)d->cap * sizeof *d->pages);
	}
	dl_page *p = &d->pages[d->n_pages++];
	memset(p, 0, sizeof *p);
	p->w_pt = w;
	p->h_pt = h;
	snprintf(p->label, sizeof p->label, "%s", label ? label : "");
	return p;
}

void dl_page_rewind(dl_page *pg, int n_ops)
{
	while (pg->n_ops > n_ops && pg->n_ops > 0)
		op_free(&pg->ops[--pg->n_ops]);
}

static dl_op *op_add(dl_page *p, dl_opkind k)
{
	if (p->n_ops == p->cap) {
		p->cap = p->cap ? 2 * p->cap : 64;
		p->ops = wh_xrealloc(p->ops, (size_t)p->cap * sizeof *p->ops);
	}
	dl_op *o = &p->ops[p->n_ops++];
	memset(o, 0, sizeof *o);
	o->kind = k;
	return o;
}

dl_op *dl_text_op(dl_page *pg)
{
	return op_add(pg, DL_OP_TEXT);
}

void dl_page_embed(dl_page *dst, const dl_page *src, double x, double y,
		   double scale)
{
	dl_save(dst);
	dl_transform(dst, (const double[6]){scale, 0, 0, scale, x, y});
	dl_clip_rect(dst, 0, 0, src->w_pt, src->h_pt);
	for (int i = 0; i < src->n_ops; i++) {
		const dl_op *o = &src->ops[i];
		if (o->kind == DL_OP_LINK || o->kind == DL_OP_DEST ||
		    o->kind == DL_OP_OUTLINE)
			continue; /* the embedded page's own navigation is not ours */
		dl_op *c = op_add(dst, o->kind);
		*c = *o;
		c->verbs = o->n_verbs ? wh_xmemdup(o->verbs, (size_t)o->n_verbs * sizeof *o->verbs)
				      : NULL;
		c->pts = o->n_pts ? wh_xmemdup(o->pts, (size_t)o->n_pts * 2 * sizeof *o->pts)
				  : NULL;
		c->text = o->text ? wh_xstrdup(o->text) : NULL;
		c->png = o->png_len ? wh_xmemdup(o->png, o->png_len) : NULL;
		c->target = NULL;
	}
	dl_restore(dst);
}

/* ---- paths ---------------------------------------------------------- */

static void verb(dl_path *p, dl_verb v, int npts, const double *xy)
{
	if (p->n_verbs == p->cap_v) {
		p->cap_v = p->cap_v ? 2 * p->cap_v : 16;
		p->verbs = wh_xrealloc(p->verbs, (size_t)p->cap_v * sizeof *p->verbs);
	}
	if (p->n_pts + npts > p->cap_p) {
		while (p->n_pts + npts > p->cap_p)
			p->cap_p = p->cap_p ? 2 * p->cap_p : 32;
		p->pts = wh_xrealloc(p->pts, (size_t)p->cap_p * 2 * sizeof *p->pts);
	}
	p->verbs[p->n_verbs++] = v;
	if (npts)
		memcpy(p->pts + 2 * p->n_pts, xy, sizeof(double) * 2 * (size_t)npts);
	p->n_pts += npts;
}

void dl_path_move(dl_path *p, double x, double y)
{
	verb(p, DL_MOVE, 1, (double[]){x, y});
}

void dl_path_line(dl_path *p, double x, double y)
{
	verb(p, DL_LINE, 1, (double[]){x, y});
}

void dl_path_curve(dl_path *p, double x1, double y1, double x2, double y2,
		   double x3, double y3)
{
	verb(p, DL_CURVE, 3, (double[]){x1, y1, x2, y2, x3, y3});
}

void dl_path_close(dl_path *p)
{
	verb(p, DL_CLOSE, 0, NULL);
}

void dl_path_rect(dl_path *p, double x, double y, double w, double h)
{
	dl_path_move(p, x, y);
	dl_path_line(p, x + w, y);
	dl_path_line(p, x + w, y + h);
	dl_path_line(p, x, y + h);
	dl_path_close(p);
}

void dl_draw(dl_page *pg, dl_path *p, const dl_style *s)
{
	if (!p->n_verbs)
		return;
	dl_op *o = op_add(pg, DL_OP_PATH);
	o->verbs = p->verbs;
	o->pts = p->pts;
	o->n_verbs = p->n_verbs;
	o->n_pts = p->n_pts;
	o->style = *s;
	memset(p, 0, sizeof *p);
}

void dl_line(dl_page *pg, double x0, double y0, double x1, double y1,
	     const dl_style *s)
{
	dl_path p = {0};
	dl_path_move(&p, x0, y0);
	dl_path_line(&p, x1, y1);
	dl_draw(pg, &p, s);
}

void dl_rect(dl_page *pg, double x, double y, double w, double h,
	     const dl_style *s)
{
	dl_path p = {0};
	dl_path_rect(&p, x, y, w, h);
	dl_draw(pg, &p, s);
}

/* ---- the other operations ------------------------------------------- */

void dl_save(dl_page *pg)
{
	op_add(pg, DL_OP_SAVE);
}

void dl_restore(dl_page *pg)
{
	op_add(pg, DL_OP_RESTORE);
}

void dl_transform(dl_page *pg, const double m[6])
{
	memcpy(op_add(pg, DL_OP_TRANSFORM)->m, m, 6 * sizeof *m);
}

void dl_translate(dl_page *pg, double x, double y)
{
	dl_transform(pg, (double[6]){1, 0, 0, 1, x, y});
}

void dl_clip_rect(dl_page *pg, double x, double y, double w, double h)
{
	dl_op *o = op_add(pg, DL_OP_CLIP);
	o->rect[0] = x, o->rect[1] = y, o->rect[2] = w, o->rect[3] = h;
}

void dl_image(dl_page *pg, const unsigned char *png, size_t n, double x,
	      double y, double w, double h)
{
	dl_op *o = op_add(pg, DL_OP_IMAGE);
	o->png = wh_xmalloc(n);
	memcpy(o->png, png, n);
	o->png_len = n;
	o->rect[0] = x, o->rect[1] = y, o->rect[2] = w, o->rect[3] = h;
}

void dl_link(dl_page *pg, double x, double y, double w, double h,
	     const char *uri)
{
	dl_op *o = op_add(pg, DL_OP_LINK);
	o->rect[0] = x, o->rect[1] = y, o->rect[2] = w, o->rect[3] = h;
	o->target = wh_xstrdup(uri);
}

void dl_dest(dl_page *pg, const char *name)
{
	op_add(pg, DL_OP_DEST)->target = wh_xstrdup(name);
}

void dl_outline(dl_page *pg, int level, const char *title, const char *dest)
{
	dl_op *o = op_add(pg, DL_OP_OUTLINE);
	o->level = level;
	o->text = wh_xstrdup(title);
	o->target = wh_xstrdup(dest);
}

/* ---- dump ------------------------------------------------------------- */

static void fix(wh_buf *b, double x, int dec)
{
	char t[64];
	wh_fmt_fixed(t, sizeof t, x, dec);
	wh_buf_printf(b, " %s", t);
}

static void quoted(wh_buf *b, const char *s)
{
	wh_buf_add(b, " \"", 2);
	for (; s && *s; s++) {
		unsigned char c = (unsigned char)*s;
		if (c == '"' || c == '\\')
			wh_buf_printf(b, "\\%c", c);
		else if (c == '\n')
			wh_buf_add(b, "\\n", 2);
		else if (c < 0x20)
			wh_buf_printf(b, "\\x%02x", c);
		else
			wh_buf_add(b, (const char *)&c, 1);
	}
	wh_buf_add(b, "\"", 1);
}

static void color(wh_buf *b, const char *tag, dl_color c)
{
	wh_buf_printf(b, " %s", tag);
	fix(b, c.r, 3);
	fix(b, c.g, 3);
	fix(b, c.b, 3);
}

static const char *const face_names[DL_N_FACES] = {
	"regular", "bold", "italic", "bold-italic", "condensed", "condensed-bold"};

static void dump_path(wh_buf *b, const dl_op *o)
{
	wh_buf_printf(b, "path");
	if (o->style.width_pt > 0) {
		wh_buf_printf(b, " stroke");
		fix(b, o->style.width_pt, 3);
		color(b, "rgb", o->style.stroke);
		if (o->style.dash_pt[0] > 0) {
			wh_buf_printf(b, " dash");
			for (int i = 0; i < 4; i++)
				fix(b, o->style.dash_pt[i], 3);
		}
		if (o->style.round)
			wh_buf_printf(b, " round");
	}
	if (o->style.fill)
		color(b, "fill", o->style.fill_color);
	const double *p = o->pts;
	static const char verbs[] = "MLCZ";
	for (int i = 0; i < o->n_verbs; i++) {
		int k = o->verbs[i] == DL_CURVE ? 3 : o->verbs[i] == DL_CLOSE ? 0 : 1;
		wh_buf_printf(b, " %c", verbs[o->verbs[i]]);
		for (int j = 0; j < 2 * k; j++)
			fix(b, *p++, 3);
	}
	wh_buf_printf(b, "\n");
}

char *dl_dump(const dl_doc *d)
{
	wh_buf b = {0};
	wh_buf_printf(&b, "doc");
	quoted(&b, d->title);
	quoted(&b, d->author);
	quoted(&b, d->subject);
	wh_buf_printf(&b, " epoch %lld\n", d->epoch);
	for (int i = 0; i < d->n_pages; i++) {
		const dl_page *pg = &d->pages[i];
		wh_buf_printf(&b, "page %d", i + 1);
		fix(&b, pg->w_pt, 3);
		fix(&b, pg->h_pt, 3);
		quoted(&b, pg->label);
		wh_buf_printf(&b, "\n");
		for (int k = 0; k < pg->n_ops; k++) {
			const dl_op *o = &pg->ops[k];
			switch (o->kind) {
			case DL_OP_PATH:
				dump_path(&b, o);
				break;
			case DL_OP_TEXT:
				wh_buf_printf(&b, "text %s", face_names[o->face]);
				fix(&b, o->size_pt, 3);
				fix(&b, o->x, 3);
				fix(&b, o->y, 3);
				color(&b, "rgb", o->color);
				quoted(&b, o->text);
				wh_buf_printf(&b, "\n");
				break;
			case DL_OP_SAVE:
				wh_buf_printf(&b, "save\n");
				break;
			case DL_OP_RESTORE:
				wh_buf_printf(&b, "restore\n");
				break;
			case DL_OP_TRANSFORM:
				wh_buf_printf(&b, "transform");
				for (int j = 0; j < 6; j++)
					fix(&b, o->m[j], 5);
				wh_buf_printf(&b, "\n");
				break;
			case DL_OP_CLIP:
			case DL_OP_IMAGE:
			case DL_OP_LINK:
				wh_buf_printf(&b, "%s", o->kind == DL_OP_CLIP ? "clip"
							: o->kind == DL_OP_IMAGE ? "image"
										 : "link");
				for (int j = 0; j < 4; j++)
					fix(&b, o->rect[j], 3);
				if (o->kind == DL_OP_IMAGE)
					wh_buf_printf(&b, " png %zu bytes", o->png_len);
				if (o->kind == DL_OP_LINK)
					quoted(&b, o->target);
				wh_buf_printf(&b, "\n");
				break;
			case DL_OP_DEST:
				wh_buf_printf(&b, "dest");
				quoted(&b, o->target);
				wh_buf_printf(&b, "\n");
				break;
			case DL_OP_OUTLINE:
				wh_buf_printf(&b, "outline %d", o->level);
				quoted(&b, o->text);
				quoted(&b, o->target);
				wh_buf_printf(&b, "\n");
				break;
			}
		}
	}
	return b.data;
}

/* ---- paper ------------------------------------------------------------ */

int dl_paper(const char *name, int landscape, double *w, double *h)
{
	static const struct {
		const char *name;
		double w_mm, h_mm;
	} sizes[] = {{"A0", 841, 1189}, {"A1", 594, 841},  {"A2", 420, 594},
		     {"A3", 297, 420},  {"A4", 210, 297},  {"A5", 148, 210},
		     {"Letter", 215.9, 279.4}, {"Tabloid", 279.4, 431.8}};
	double wm = 0, hm = 0;
	for (size_t i = 0; i < sizeof sizes / sizeof sizes[0]; i++)
		if (!strcasecmp(name, sizes[i].name))
			wm = sizes[i].w_mm, hm = sizes[i].h_mm;
	if (wm == 0) {
		/* WxHmm: decimal numbers only (no sign, exponent or hex) and the
		 * "mm" itself, nothing after it */
		size_t a = strspn(name, "0123456789.");
		size_t b = name[a] == 'x' || name[a] == 'X'
				   ? strspn(name + a + 1, "0123456789.") : 0;
		char ws[32], hs[32];
		if (!a || !b || a >= sizeof ws || b >= sizeof hs ||
		    strcmp(name + a + 1 + b, "mm"))
			return -1;
		/* each number alone: strtod would read "0x10" as hex */
		memcpy(ws, name, a), ws[a] = '\0';
		memcpy(hs, name + a + 1, b), hs[b] = '\0';
		wm = strtod(ws, NULL);
		hm = strtod(hs, NULL);
		if (!(wm > 0 && hm > 0 && wm < 5000 && hm < 5000))
			return -1;
	}
	if (landscape && wm < hm) {
		double t = wm;
		wm = hm;
		hm = t;
	}
	*w = wm * 72 / 25.4;
	*h = hm * 72 / 25.4;
	return 0;
}

int dl_paper_fits(double w_pt, double h_pt, double base_w_pt,
		  double base_h_pt, double base_type_pt, char *why, size_t n)
{
	/* the type scales with the square root of the area, and the layout
	 * with each side: both sides at least k times the base's keep the
	 * type at DL_MIN_TYPE_PT and the cells in proportion */
	double k = DL_MIN_TYPE_PT / base_type_pt;
	double s = fmin(w_pt, h_pt), l = fmax(w_pt, h_pt);
	double bs = k * fmin(base_w_pt, base_h_pt), bl = k * fmax(base_w_pt, base_h_pt);
	if (s >= bs - 1e-6 && l >= bl - 1e-6)
		return 0;
	snprintf(why, n, "is too small: its type of %.4g pt would print at %.3g "
		 "pt, below %g pt; the paper must be at least %.0f x %.0f mm",
		 base_type_pt, base_type_pt * sqrt(w_pt * h_pt / (base_w_pt * base_h_pt)),
		 DL_MIN_TYPE_PT, ceil(bs * 25.4 / 72), ceil(bl * 25.4 / 72));
	return -1;
}

int dl_raster_fits(double w_pt, double h_pt, double dpi, char *why, size_t n)
{
	double w = ceil(w_pt * dpi / 72 - 1e-6), h = ceil(h_pt * dpi / 72 - 1e-6);
	if (w <= DL_RASTER_MAX_SIDE && h <= DL_RASTER_MAX_SIDE &&
	    w * h <= DL_RASTER_MAX_PX)
		return 0;
	snprintf(why, n, "makes a PNG of %.0f x %.0f pixels (%.0f megapixels); "
		 "a PNG may be at most %d pixels a side and %d megapixels (a "
		 "%d MiB image)",
		 w, h, w * h / 1e6, DL_RASTER_MAX_SIDE,
		 (int)(DL_RASTER_MAX_PX / 1e6 + 0.5), (int)(DL_RASTER_MAX_PX * 4 / (1 << 20)));
	return -1;
}
