/*
 * cairo.c - the Cairo backend: a display list to PNG (any dpi), SVG or PDF.
 *
 * Text operations are single Pango runs; each is laid out again with the
 * same font map, font and attributes (kerning and ligatures off) and shown
 * at its baseline.  A PNG page is rasterised here and encoded by png.c
 * (the same bytes for the same list); the PDF's creation date is the
 * document's epoch (SOURCE_DATE_EPOCH), set explicitly because cairo 1.16
 * ignores the variable.
 */
#include "render/render.h"
#include "render/internal.h"

#include <assert.h>
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static cairo_status_t to_buf(void *closure, const unsigned char *data,
			     unsigned int n)
{
	wh_buf_add(closure, (const char *)data, n);
	return CAIRO_STATUS_SUCCESS;
}

static void path_of(cairo_t *cr, const dl_op *o)
{
	const double *p = o->pts;
	cairo_new_path(cr);
	for (int i = 0; i < o->n_verbs; i++) {
		switch (o->verbs[i]) {
		case DL_MOVE:
			cairo_move_to(cr, p[0], p[1]);
			p += 2;
			break;
		case DL_LINE:
			cairo_line_to(cr, p[0], p[1]);
			p += 2;
			break;
		case DL_CURVE:
			cairo_curve_to(cr, p[0], p[1], p[2], p[3], p[4], p[5]);
			p += 6;
			break;
		case DL_CLOSE:
			cairo_close_path(cr);
			break;
		}
	}
}

static void draw_path(cairo_t *cr, const dl_op *o)
{
	const dl_style *s = &o->style;
	path_of(cr, o);
	if (s->fill) {
		cairo_set_source_rgb(cr, s->fill_color.r, s->fill_color.g,
				     s->fill_color.b);
		cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
		if (s->width_pt > 0)
			cairo_fill_preserve(cr);
		else
			cairo_fill(cr);
	}
	if (s->width_pt > 0) {
		cairo_set_source_rgb(cr, s->stroke.r, s->stroke.g, s->stroke.b);
		cairo_set_line_width(cr, s->width_pt);
		cairo_set_line_cap(cr, s->round ? CAIRO_LINE_CAP_ROUND
						: CAIRO_LINE_CAP_BUTT);
		cairo_set_line_join(cr, s->round ? CAIRO_LINE_JOIN_ROUND
						 : CAIRO_LINE_JOIN_MITER);
		int nd = 0;
		while (nd < 4 && s->dash_pt[nd] > 0)
			nd++;
		cairo_set_dash(cr, s->dash_pt, nd & ~1, 0);
		cairo_stroke(cr);
	}
	cairo_new_path(cr);
}

static void draw_text(cairo_t *cr, PangoContext *ctx, const dl_op *o)
{
	pango_cairo_update_context(cr, ctx);
	PangoLayout *l = pango_layout_new(ctx);
	PangoFontDescription *fd = dl_text_font(o->face, o->size_pt);
	pango_layout_set_font_description(l, fd);
	pango_font_description_free(fd);
	pango_layout_set_text(l, o->text, -1);
	dl_text_no_kerning(l);
	double base = (double)pango_layout_get_baseline(l) / PANGO_SCALE;
	cairo_set_source_rgb(cr, o->color.r, o->color.g, o->color.b);
	cairo_move_to(cr, o->x, o->y - base);
	pango_cairo_show_layout(cr, l);
	g_object_unref(l);
	cairo_new_path(cr);
}

typedef struct png_src {
	const unsigned char *p;
	size_t n, at;
} png_src;

static cairo_status_t from_buf(void *closure, unsigned char *data,
			       unsigned int n)
{
	png_src *s = closure;
	if (s->at + n > s->n)
		return CAIRO_STATUS_READ_ERROR;
	memcpy(data, s->p + s->at, n);
	s->at += n;
	return CAIRO_STATUS_SUCCESS;
}

cairo_surface_t *dl_png_decode(const unsigned char *png, size_t n)
{
	png_src src = {png, n, 0};
	return cairo_image_surface_create_from_png_stream(from_buf, &src);
}

static void draw_image(cairo_t *cr, const dl_op *o)
{
	cairo_surface_t *img = dl_png_decode(o->png, o->png_len);
	if (cairo_surface_status(img) == CAIRO_STATUS_SUCCESS) {
		int w = cairo_image_surface_get_width(img);
		int h = cairo_image_surface_get_height(img);
		cairo_save(cr);
		cairo_translate(cr, o->rect[0], o->rect[1]);
		cairo_scale(cr, o->rect[2] / w, o->rect[3] / h);
		cairo_set_source_surface(cr, img, 0, 0);
		cairo_paint(cr);
		cairo_restore(cr);
	}
	cairo_surface_destroy(img);
}

static void draw_tag(cairo_t *cr, const dl_op *o)
{
	char attr[1024];
	if (o->kind == DL_OP_LINK) {
		snprintf(attr, sizeof attr, "rect=[%g %g %g %g] %s='%s'", o->rect[0],
			 o->rect[1], o->rect[2], o->rect[3],
			 strchr(o->target, ':') ? "uri" : "dest", o->target);
		cairo_tag_begin(cr, CAIRO_TAG_LINK, attr);
		cairo_tag_end(cr, CAIRO_TAG_LINK);
	} else {
		snprintf(attr, sizeof attr, "name='%s'", o->target);
		cairo_tag_begin(cr, CAIRO_TAG_DEST, attr);
		cairo_tag_end(cr, CAIRO_TAG_DEST);
	}
}

static void draw_page(cairo_t *cr, PangoContext *ctx, const dl_page *pg,
		      cairo_surface_t *pdf, int *outline_parent)
{
	for (int i = 0; i < pg->n_ops; i++) {
		const dl_op *o = &pg->ops[i];
		switch (o->kind) {
		case DL_OP_PATH:
			draw_path(cr, o);
			break;
		case DL_OP_TEXT:
			draw_text(cr, ctx, o);
			break;
		case DL_OP_SAVE:
			cairo_save(cr);
			break;
		case DL_OP_RESTORE:
			cairo_restore(cr);
			break;
		case DL_OP_TRANSFORM: {
			cairo_matrix_t m;
			cairo_matrix_init(&m, o->m[0], o->m[1], o->m[2], o->m[3],
					  o->m[4], o->m[5]);
			cairo_transform(cr, &m);
			break;
		}
		case DL_OP_CLIP:
			cairo_rectangle(cr, o->rect[0], o->rect[1], o->rect[2],
					o->rect[3]);
			cairo_clip(cr);
			break;
		case DL_OP_IMAGE:
			draw_image(cr, o);
			break;
		case DL_OP_LINK:
		case DL_OP_DEST:
			if (pdf)
				draw_tag(cr, o);
			break;
		case DL_OP_OUTLINE:
			if (pdf) {
				char link[300];
				snprintf(link, sizeof link, "dest='%s'", o->target);
				int lv = o->level < 1 ? 1 : o->level > 4 ? 4 : o->level;
				int parent = lv == 1 ? CAIRO_PDF_OUTLINE_ROOT
						     : outline_parent[lv - 1];
				outline_parent[lv] = cairo_pdf_surface_add_outline(
					pdf, parent, o->text, link, 0);
			}
			break;
		}
	}
}

static int is_grey(dl_color c)
{
	return c.r == c.g && c.g == c.b;
}

/*
 * 1 when every pixel of the page comes out grey: each colour it draws
 * in has R == G == B and it holds no image.  Cairo composites the three
 * channels of a grey source over a grey pixel with the same arithmetic
 * and the text is antialiased in grey (dl_text_setup_context), so the
 * PNG encoder need not look at the pixels to know; -1 otherwise.
 */
static int page_grey(const dl_page *pg)
{
	for (int i = 0; i < pg->n_ops; i++) {
		const dl_op *o = &pg->ops[i];
		if (o->kind == DL_OP_IMAGE ||
		    (o->kind == DL_OP_TEXT && !is_grey(o->color)) ||
		    (o->kind == DL_OP_PATH &&
		     ((o->style.fill && !is_grey(o->style.fill_color)) ||
		      (o->style.width_pt > 0 && !is_grey(o->style.stroke)))))
			return -1;
	}
	return 1;
}

static PangoContext *new_context(void)
{
	PangoContext *ctx = pango_font_map_create_context(dl_text_fontmap());
	dl_text_setup_context(ctx);
	return ctx;
}

int dl_render_png(const dl_doc *d, int page, double dpi, unsigned char **out,
		  size_t *n, wh_diag *diag)
{
	if (!dl_text_fontmap() || page < 0 || page >= d->n_pages) {
		wh_diag_error(diag, NULL, 0, 0, "nothing to render (page %d)", page + 1);
		return -1;
	}
	const dl_page *pg = &d->pages[page];
	char why[300];
	/* the commands refuse this up front; what else calls this is told
	 * here, before cairo tries to allocate it */
	if (dl_raster_fits(pg->w_pt, pg->h_pt, dpi, why, sizeof why) < 0) {
		wh_diag_error(diag, NULL, 0, 0, "page %d at %g dpi %s", page + 1,
			      dpi, why);
		return -1;
	}
	double k = dpi / 72;
	int w = (int)ceil(pg->w_pt * k - 1e-6), h = (int)ceil(pg->h_pt * k - 1e-6);
	cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
	if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
		wh_diag_error(diag, NULL, 0, 0, "cannot make the PNG of %d x %d "
			      "pixels: %s", w, h,
			      cairo_status_to_string(cairo_surface_status(s)));
		cairo_surface_destroy(s);
		return -1;
	}
	cairo_t *cr = cairo_create(s);
	cairo_set_source_rgb(cr, 1, 1, 1);
	cairo_paint(cr);
	cairo_scale(cr, k, k);
	PangoContext *ctx = new_context();
	int parents[5] = {0};
	draw_page(cr, ctx, pg, NULL, parents);
	g_object_unref(ctx);
	cairo_destroy(cr);
	cairo_surface_flush(s);
	/* RGB24: opaque by construction, the top byte of each pixel unused */
	int rc = dl_png_encode_grey(cairo_image_surface_get_data(s), w, h,
				    cairo_image_surface_get_stride(s), 1, page_grey(pg),
				    dpi, out, n, diag);
	cairo_surface_destroy(s);
	return rc;
}

static void pdf_metadata(cairo_surface_t *s, const dl_doc *d)
{
	char date[32];
	struct tm tm;
	dl_doc_time(d, &tm);
	strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &tm);
	cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATE_DATE, date);
	cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_MOD_DATE, date);
	cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_TITLE, d->title);
	cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_AUTHOR, d->author);
	cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_SUBJECT, d->subject);
	cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_KEYWORDS, d->keywords);
	cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, d->creator);
}

/*
 * cairo names an SVG's groups and images after its surfaces' serial
 * numbers ("surface231", "image7"), counted over every surface the
 * process has made, on whatever thread: the same page would come out
 * differently after other documents, or rendered beside them.  Each such
 * name becomes the order of its first use in the file ("surface1" ...).
 */
static void svg_renumber(wh_buf *b)
{
	static const char *const kinds[] = {"surface", "image"};
	wh_buf out = {0};
	long *seen[2] = {NULL, NULL};
	int n_seen[2] = {0, 0};
	size_t at = 0, copied = 0;
	for (; at < b->len; at++) {
		if (b->data[at] != '"' && b->data[at] != '#')
			continue;
		for (int k = 0; k < 2; k++) {
			size_t pl = strlen(kinds[k]), q = at + 1 + pl;
			if (q >= b->len || strncmp(b->data + at + 1, kinds[k], pl) ||
			    b->data[q] < '0' || b->data[q] > '9')
				continue;
			long num = 0;
			size_t e = q;
			while (e < b->len && b->data[e] >= '0' && b->data[e] <= '9' &&
			       num < 100000000)
				num = 10 * num + (b->data[e++] - '0');
			int i = 0;
			while (i < n_seen[k] && seen[k][i] != num)
				i++;
			if (i == n_seen[k]) {
				seen[k] = wh_xrealloc(seen[k], (size_t)(i + 1) * sizeof *seen[k]);
				seen[k][n_seen[k]++] = num;
			}
			wh_buf_add(&out, b->data + copied, q - copied);
			wh_buf_printf(&out, "%d", i + 1);
			copied = e;
			at = e - 1;
			break;
		}
	}
	wh_buf_add(&out, b->data + copied, b->len - copied);
	free(seen[0]);
	free(seen[1]);
	wh_buf_free(b);
	*b = out;
}

int dl_render_vector(const dl_doc *d, dl_format f, unsigned char **out,
		     size_t *n, wh_diag *diag)
{
	if (!dl_text_fontmap() || d->n_pages == 0) {
		wh_diag_error(diag, NULL, 0, 0, "nothing to render");
		return -1;
	}
	wh_buf b = {0};
	const dl_page *p0 = &d->pages[0];
	cairo_surface_t *s =
		f == DL_PDF ? cairo_pdf_surface_create_for_stream(to_buf, &b, p0->w_pt,
								  p0->h_pt)
			    : cairo_svg_surface_create_for_stream(to_buf, &b, p0->w_pt,
								  p0->h_pt);
	if (f == DL_PDF)
		pdf_metadata(s, d);
	else
		cairo_svg_surface_restrict_to_version(s, CAIRO_SVG_VERSION_1_1);
	cairo_t *cr = cairo_create(s);
	PangoContext *ctx = new_context();
	int parents[5] = {0};
	int pages = f == DL_PDF ? d->n_pages : 1;
	for (int i = 0; i < pages; i++) {
		const dl_page *pg = &d->pages[i];
		if (f == DL_PDF) {
			cairo_pdf_surface_set_size(s, pg->w_pt, pg->h_pt);
			if (pg->label[0])
				cairo_pdf_surface_set_page_label(s, pg->label);
		}
		cairo_save(cr);
		draw_page(cr, ctx, pg, f == DL_PDF ? s : NULL, parents);
		cairo_restore(cr);
		cairo_show_page(cr);
	}
	g_object_unref(ctx);
	cairo_destroy(cr);
	cairo_surface_finish(s);
	cairo_status_t st = cairo_surface_status(s);
	cairo_surface_destroy(s);
	if (st != CAIRO_STATUS_SUCCESS) {
		wh_diag_error(diag, NULL, 0, 0, "cannot make the %s: %s",
			      f == DL_PDF ? "PDF" : "SVG", cairo_status_to_string(st));
		wh_buf_free(&b);
		return -1;
	}
	if (f == DL_SVG)
		svg_renumber(&b);
	*out = (unsigned char *)b.data;
	*n = b.len;
	return 0;
}
