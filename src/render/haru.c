/*
 * haru.c - the libharu backend: the display list replayed into libhpdf
 * 2.3.0 as one PDF, with embedded files and optional encryption.
 *
 * The list is y down from the top left, PDF y up from the bottom left.
 * The flip is done per page on the numbers, not by a mirrored matrix
 * (which would mirror the text): a point (x, y) is written as (x, h - y),
 * and a TRANSFORM M as its conjugate F M F by the flip F, which keeps every
 * later point written as (x, h - y) in the new space.  Text is therefore
 * upright in both.
 *
 * Text operations are single Pango runs; each is laid out again exactly
 * as cairo.c does (same font map, description, context, no kerning) and
 * every glyph item is shown in the TrueType file Pango chose for it,
 * embedded, with libharu's UTF-8 encoding.  The viewer advances by the
 * font's /W widths (1/1000 em, rounded by libharu) while Pango advances by
 * the unrounded ones; a piece of text is started again at Pango's own
 * position wherever the two would drift apart by more than HARU_DRIFT_PT.
 * A font libharu cannot subset whole (over 32768 glyphs: the CJK
 * fallback) has its glyphs drawn as outlines under invisible text.
 *
 * Invariants:
 *   H1. every libharu call's failure is caught by the error handler,
 *       which keeps the first error; it is turned into a message after
 *       each group of calls and nothing is drawn after it.
 *   H2. every page and destination exists before any page is drawn, so a
 *       link or an outline entry may name a destination on a later page.
 *   H3. the same list and epoch give the same bytes when not encrypted
 *       (libharu writes no /ID then).  Encrypted, libharu makes the /ID
 *       from time() and the owner password is random (encrypt()): every
 *       encrypted file differs.
 *   H4. an attachment's bytes go from memory into the document: no file
 *       is written for it, and the EmbeddedFiles tree's keys are the
 *       names alone, in byte order (attach()).
 */
#include "render/render.h"
#include "render/internal.h"

#include <cairo.h>
#include <fontconfig/fontconfig.h>
#include <fcntl.h>
#include <hpdf.h>
#include <hpdf_doc.h>
#include <hpdf_namedict.h>
#include <hpdf_objects.h>
#include <hpdf_pages.h>
#include <hpdf_utils.h>
#include <libdeflate.h>
#include <math.h>
#include <pango/pangocairo.h>
#include <pango/pangofc-font.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <time.h>
#include <unistd.h>

/* How far libharu's rounded advances may drift from Pango's before a
 * text piece is started again at Pango's position. */
#define HARU_DRIFT_PT 0.05

/* PDF permission bit 12 (ISO 32000-1 table 22): print at full quality. */
#define HARU_PRINT_HIGH (1u << 11)

/* libdeflate's level for every stream.  On the report's 15.4 MB of
 * streams: 6 gives 4.91 MB in 0.26 s of CPU, 1 gives 5.41 MB in 0.11 s,
 * 9 gives 4.83 MB in 0.83 s; libharu's zlib at its default level made
 * a file of the same size with 2.1 times level 6's instructions. */
#define HARU_DEFLATE_LEVEL 6

typedef struct haru_font {
	char *file;
	int index;
	HPDF_Font font;
	unsigned char used[0x10000 / 8]; /* the BMP codes shown in it */
} haru_font;

/* A stream to deflate before the document is written (run_jobs). */
typedef struct haru_zjob {
	HPDF_Dict d;
	const unsigned char *in;
	size_t n;
	unsigned char *own; /* in, when gathered here; else the caller's */
	int fill;           /* d's stream is empty: on failure, the bytes go in */
	unsigned char *out;
	size_t m;
} haru_zjob;

typedef struct haru_dest {
	const char *name;
	HPDF_Destination dst;
} haru_dest;

typedef struct haru {
	HPDF_Doc pdf;
	HPDF_STATUS err, detail; /* the first error libharu reported */
	wh_diag *diag;
	PangoContext *ctx;
	HPDF_Encoder utf8;
	haru_font **fonts;
	int n_fonts;
	struct libdeflate_compressor *deflate;
	HPDF_UINT hooked; /* cross-reference entries seen by hook_streams */
	HPDF_Dict_BeforeWriteFunc font_before_write; /* libharu's, Type0 */
	haru_zjob *jobs;
	int n_jobs;
	haru_dest *dests;
	int n_dests;
	HPDF_Page *pages;
	double h;        /* the page being drawn's height */
	double ctm[6];   /* its user space (list coordinates), for link rects */
	double (*stack)[6];
	int depth, cap;
} haru;

static void on_error(HPDF_STATUS error, HPDF_STATUS detail, void *user)
{
	haru *c = user;
	if (!c->err) {
		c->err = error;
		c->detail = detail;
	}
}

static void mark_used(haru_font *hf, const char *s, size_t n);
static HPDF_STATUS font_before_write(HPDF_Dict d);

/* H1: 0, or -1 with "libharu error 0xNNNN (detail N) while <what>". */
static int failed(haru *c, const char *what, ...)
{
	/* the dictionary API (hpdf_objects.h) sets the document's error
	 * without calling the handler */
	if (!c->err && c->pdf && HPDF_GetError(c->pdf) != HPDF_OK) {
		c->err = HPDF_GetError(c->pdf);
		c->detail = HPDF_GetErrorDetail(c->pdf);
	}
	if (!c->err)
		return 0;
	char buf[512];
	va_list ap;
	va_start(ap, what);
	vsnprintf(buf, sizeof buf, what, ap);
	va_end(ap);
	wh_diag_error(c->diag, NULL, 0, 0,
		      "libharu error 0x%04X (detail %u) while %s",
		      (unsigned)c->err, (unsigned)c->detail, buf);
	return -1;
}

/* ---- coordinates -------------------------------------------------------- */

static double fy(const haru *c, double y)
{
	return c->h - y;
}

static void mat_mul(double r[6], const double a[6], const double m[6])
{
	/* r = a * m (m applied first), as cairo_transform does */
	double t[6] = {
		a[0] * m[0] + a[2] * m[1], a[1] * m[0] + a[3] * m[1],
		a[0] * m[2] + a[2] * m[3], a[1] * m[2] + a[3] * m[3],
		a[0] * m[4] + a[2] * m[5] + a[4], a[1] * m[4] + a[3] * m[5] + a[5],
	};
	memcpy(r, t, sizeof t);
}

/*
 * M = (a b c d e f) maps (x, y) to (a x + c y + e, b x + d y + f); the flip
 * F maps (x, y) to (x, h - y) and is its own inverse.  F M F (x, y) =
 * F (a x + c (h - y) + e, b x + d (h - y) + f)
 *   = (a x - c y + c h + e, h - b x + d y - d h - f),
 * i.e. (a, -b, -c, d, c h + e, h - d h - f).
 */
static void concat(haru *c, HPDF_Page pg, const double m[6])
{
	double h = c->h;
	HPDF_Page_Concat(pg, (HPDF_REAL)m[0], (HPDF_REAL)-m[1], (HPDF_REAL)-m[2],
			 (HPDF_REAL)m[3], (HPDF_REAL)(m[2] * h + m[4]),
			 (HPDF_REAL)(h - m[3] * h - m[5]));
	mat_mul(c->ctm, c->ctm, m);
}

static void save(haru *c, HPDF_Page pg)
{
	HPDF_Page_GSave(pg);
	if (c->depth == c->cap) {
		c->cap = c->cap ? 2 * c->cap : 8;
		c->stack = wh_xrealloc(c->stack, (size_t)c->cap * sizeof *c->stack);
	}
	memcpy(c->stack[c->depth++], c->ctm, sizeof c->ctm);
}

static void restore(haru *c, HPDF_Page pg)
{
	if (c->depth == 0)
		return; /* a RESTORE without its SAVE: ignored (cairo would stop
			 * drawing the page; the list never holds one) */
	HPDF_Page_GRestore(pg);
	memcpy(c->ctm, c->stack[--c->depth], sizeof c->ctm);
}

/* ---- paths -------------------------------------------------------------- */

/*
 * A path operator inside a path, written as HPDF_Page_MoveTo, _LineTo
 * and _CurveTo write it ("x y m", "x y l", "x1 y1 x2 y2 x3 y3 c", each
 * number by libharu's HPDF_FToA) but straight to the page's stream:
 * those functions spend two thirds of their time clearing a 512-byte
 * buffer a byte at a time (HPDF_MemSet) on every call, and the report
 * has about 180,000 of them.  Outside a path (the first MOVE) libharu's
 * own function is called, which also checks and changes the mode.
 */
static void path_op(HPDF_Page pg, const HPDF_REAL *v, int n, const char *op)
{
	HPDF_PageAttr attr = pg->attr;
	char buf[6 * (HPDF_REAL_LEN + 2) + 4];
	char *p = buf, *end = buf + sizeof buf - 4;
	for (int i = 0; i < n; i++) {
		p = HPDF_FToA(p, v[i], end);
		*p++ = ' ';
	}
	*p++ = op[0];
	*p++ = '\012';
	HPDF_Stream_Write(attr->stream, (const HPDF_BYTE *)buf, (HPDF_UINT)(p - buf));
	attr->cur_pos.x = v[n - 2];
	attr->cur_pos.y = v[n - 1];
	if (op[0] == 'm')
		attr->str_pos = attr->cur_pos;
}

/* The path, in the current user space (list coordinates, flipped). */
static void path_of(haru *c, HPDF_Page pg, const dl_op *o)
{
	const double *p = o->pts;
	HPDF_PageAttr attr = pg->attr;
#define X(i) (HPDF_REAL)p[i]
#define Y(i) (HPDF_REAL)fy(c, p[i])
	for (int i = 0; i < o->n_verbs; i++) {
		int in_path = attr->gmode == HPDF_GMODE_PATH_OBJECT;
		switch (o->verbs[i]) {
		case DL_MOVE:
			if (in_path)
				path_op(pg, (HPDF_REAL[]){X(0), Y(1)}, 2, "m");
			else
				HPDF_Page_MoveTo(pg, X(0), Y(1));
			p += 2;
			break;
		case DL_LINE:
			if (in_path)
				path_op(pg, (HPDF_REAL[]){X(0), Y(1)}, 2, "l");
			else
				HPDF_Page_LineTo(pg, X(0), Y(1));
			p += 2;
			break;
		case DL_CURVE:
			if (in_path)
				path_op(pg, (HPDF_REAL[]){X(0), Y(1), X(2), Y(3), X(4), Y(5)},
					6, "c");
			else
				HPDF_Page_CurveTo(pg, X(0), Y(1), X(2), Y(3), X(4), Y(5));
			p += 6;
			break;
		case DL_CLOSE:
			HPDF_Page_ClosePath(pg);
			break;
		}
	}
#undef X
#undef Y
}

/*
 * The dash pattern: the n entries (points, > 0) at dash with phase 0,
 * written as "[a b ...] 0 d" (libharu's HPDF_FToA numbers) straight to
 * the page's stream, as path_op writes path points.  HPDF_Page_SetDash
 * takes only whole numbers of 1 to HPDF_MAX_DASH_PATTERN (100) units;
 * drawing in a space scaled to fit them made the path's coordinates up to
 * 200 times larger, past the +-32767 (HPDF_LIMIT_MAX_REAL) HPDF_FToA
 * clamps every number to, and the report's grid lines vanished.  Written
 * here, an entry is exact to HPDF_FToA's 5 decimals (an entry under
 * 0.00001 pt is written as 0.00001, so the pattern is never all zero) and
 * nothing else changes.  libharu's own record of the dash (the graphics
 * state's dash_mode, read only by HPDF_Page_GetDash) is left as it was.
 * No pattern, or outside the page description (where libharu refuses
 * it and reports the error, H1): libharu's function.
 */
static void set_dash(HPDF_Page pg, const double *dash, int n)
{
	HPDF_PageAttr attr = pg->attr;
	if (n == 0 || attr->gmode != HPDF_GMODE_PAGE_DESCRIPTION) {
		HPDF_Page_SetDash(pg, NULL, 0, 0);
		return;
	}
	char buf[4 * (HPDF_REAL_LEN + 2) + 8];
	char *p = buf, *end = buf + sizeof buf - 8;
	*p++ = '[';
	for (int i = 0; i < n; i++) {
		p = HPDF_FToA(p, (HPDF_REAL)fmax(dash[i], 0.00001), end);
		*p++ = ' ';
	}
	memcpy(p, "] 0 d\012", 6);
	HPDF_Stream_Write(attr->stream, (const HPDF_BYTE *)buf, (HPDF_UINT)(p + 6 - buf));
}

static void draw_path(haru *c, HPDF_Page pg, const dl_op *o)
{
	const dl_style *s = &o->style;
	int nd = 0;
	while (nd < 4 && s->dash_pt[nd] > 0)
		nd++;
	nd &= ~1;
	int stroke = s->width_pt > 0;
	if (!stroke && !s->fill)
		return;
	if (s->fill)
		HPDF_Page_SetRGBFill(pg, (HPDF_REAL)s->fill_color.r,
				     (HPDF_REAL)s->fill_color.g,
				     (HPDF_REAL)s->fill_color.b);
	if (stroke) {
		HPDF_Page_SetRGBStroke(pg, (HPDF_REAL)s->stroke.r,
				       (HPDF_REAL)s->stroke.g, (HPDF_REAL)s->stroke.b);
		HPDF_Page_SetLineWidth(pg, (HPDF_REAL)s->width_pt);
		HPDF_Page_SetLineCap(pg, s->round ? HPDF_ROUND_END : HPDF_BUTT_END);
		HPDF_Page_SetLineJoin(pg, s->round ? HPDF_ROUND_JOIN : HPDF_MITER_JOIN);
		set_dash(pg, s->dash_pt, nd);
	}
	/* the state first: libharu refuses it inside a path (GMODE) */
	path_of(c, pg, o);
	if (s->fill && stroke)
		HPDF_Page_FillStroke(pg);
	else if (s->fill)
		HPDF_Page_Fill(pg);
	else
		HPDF_Page_Stroke(pg);
}

/* ---- text --------------------------------------------------------------- */

/* The libharu font of Pango's font: its file (and face index), loaded
 * once per document.  NULL on failure (reported). */
static haru_font *font_of(haru *c, PangoFont *pf)
{
	FcPattern *pat = pango_fc_font_get_pattern(PANGO_FC_FONT(pf));
	FcChar8 *file = NULL;
	int index = 0;
	if (FcPatternGetString(pat, FC_FILE, 0, &file) != FcResultMatch) {
		wh_diag_error(c->diag, NULL, 0, 0, "a font Pango chose has no file");
		return NULL;
	}
	FcPatternGetInteger(pat, FC_INDEX, 0, &index);
	for (int i = 0; i < c->n_fonts; i++)
		if (!strcmp(c->fonts[i]->file, (const char *)file) &&
		    c->fonts[i]->index == index)
			return c->fonts[i];
	size_t len = strlen((const char *)file);
	const char *name =
		len > 4 && !strcasecmp((const char *)file + len - 4, ".ttc")
			? HPDF_LoadTTFontFromFile2(c->pdf, (const char *)file,
						   (HPDF_UINT)index, HPDF_TRUE)
			: HPDF_LoadTTFontFromFile(c->pdf, (const char *)file, HPDF_TRUE);
	HPDF_Font f = name ? HPDF_GetFont(c->pdf, name, "UTF-8") : NULL;
	if (failed(c, "loading the font '%s'", (const char *)file) < 0)
		return NULL;
	if (!f) {
		wh_diag_error(c->diag, NULL, 0, 0, "libharu cannot load the font '%s'",
			      (const char *)file);
		return NULL;
	}
	/* the font file is made while the document is written (see
	 * font_before_write); every Type0 font has libharu's same hook */
	if (f->before_write_fn != font_before_write) {
		if (c->font_before_write && c->font_before_write != f->before_write_fn) {
			wh_diag_error(c->diag, NULL, 0, 0, "libharu's font '%s' is not "
				      "the kind expected", (const char *)file);
			return NULL;
		}
		c->font_before_write = f->before_write_fn;
		f->before_write_fn = font_before_write;
	}
	haru_font *hf = wh_xrealloc(NULL, sizeof *hf);
	*hf = (haru_font){.file = wh_xstrdup((const char *)file), .index = index, .font = f};
	c->fonts = wh_xrealloc(c->fonts, (size_t)(c->n_fonts + 1) * sizeof *c->fonts);
	c->fonts[c->n_fonts++] = hf;
	return hf;
}

/* Show bytes [a, b) of s at x, y (list space) in hf. */
static void show(haru *c, HPDF_Page pg, haru_font *hf, const char *s, int a,
		 int b, double x, double y)
{
	mark_used(hf, s + a, (size_t)(b - a));
	char *piece = g_strndup(s + a, (gsize)(b - a));
	HPDF_Page_TextOut(pg, (HPDF_REAL)x, (HPDF_REAL)fy(c, y), piece);
	g_free(piece);
}

/*
 * One glyph item at x (its left, list space) on the baseline y: its text
 * in pieces that each start where Pango puts their first cluster, a new
 * piece wherever libharu's advance (the /W widths) would be more than
 * HARU_DRIFT_PT away from Pango's.  Right-to-left items are shown whole.
 */
static void show_item(haru *c, HPDF_Page pg, haru_font *hf, double size,
		      const char *text, const PangoGlyphItem *gi, double x,
		      double y)
{
	const PangoItem *it = gi->item;
	const PangoGlyphString *gs = gi->glyphs;
	const char *s = text + it->offset;
	if (it->analysis.level & 1 || gs->num_glyphs == 0) {
		show(c, pg, hf, s, 0, it->length, x, y);
		return;
	}
	int start = 0;        /* byte offset of the piece in the item */
	double px = x;        /* where it starts */
	double pango_x = x;   /* Pango's pen at the current glyph */
	for (int g = 0; g < gs->num_glyphs; g++) {
		int cl = gs->log_clusters[g];
		int first = g == 0 || gs->log_clusters[g - 1] != cl;
		if (first && cl > start) {
			HPDF_TextWidth tw = HPDF_Font_TextWidth(
				hf->font, (const HPDF_BYTE *)s + start, (HPDF_UINT)(cl - start));
			/* pens, not ink: a glyph's own x_offset moves only it */
			double haru_x = px + tw.width * size / 1000;
			if (fabs(haru_x - pango_x) > HARU_DRIFT_PT) {
				show(c, pg, hf, s, start, cl, px, y);
				start = cl;
				px = pango_x;
			}
		}
		pango_x += gs->glyphs[g].geometry.width / (double)PANGO_SCALE;
	}
	show(c, pg, hf, s, start, it->length, px, y);
}

/*
 * libharu 2.3.0 subsets an embedded TrueType font with the components of
 * its composite glyphs read as signed 16-bit glyph numbers: a component
 * numbered 32768 or more is left out, and the glyph drawn without it (the
 * CJK fallback's ideographs: 船 is two components, 38047 and 38062, both
 * empty in the subset).  The glyphs of a font that large are drawn as
 * their outlines instead (as Pango/cairo shape them), with the text
 * shown invisibly over them so that it still searches and copies.
 */
#define HARU_MAX_GLYPHS 32768

static int too_many_glyphs(PangoFont *pf)
{
	hb_font_t *hb = pango_font_get_hb_font(pf);
	return hb && hb_face_get_glyph_count(hb_font_get_face(hb)) > HARU_MAX_GLYPHS;
}

/* The outlines of a run's glyphs with their origin at x, y (list space),
 * filled (TrueType outlines are non-zero). */
static void glyph_outlines(haru *c, HPDF_Page pg, PangoLayoutRun *run, double x,
			   double y)
{
	cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1);
	cairo_t *cr = cairo_create(s);
	cairo_move_to(cr, x, y);
	pango_cairo_glyph_string_path(cr, run->item->analysis.font, run->glyphs);
	cairo_path_t *path = cairo_copy_path(cr);
	dl_op o = {.kind = DL_OP_PATH};
	o.verbs = wh_xrealloc(NULL, (size_t)(path->num_data + 1) * sizeof *o.verbs);
	o.pts = wh_xrealloc(NULL, (size_t)(2 * path->num_data + 1) * sizeof *o.pts);
	for (int i = 0; i < path->num_data; i += path->data[i].header.length) {
		const cairo_path_data_t *d = &path->data[i];
		static const dl_verb verb[] = {DL_MOVE, DL_LINE, DL_CURVE, DL_CLOSE};
		o.verbs[o.n_verbs++] = verb[d->header.type];
		for (int k = 1; k < d->header.length; k++) {
			o.pts[o.n_pts++] = d[k].point.x;
			o.pts[o.n_pts++] = d[k].point.y;
		}
	}
	cairo_path_destroy(path);
	cairo_destroy(cr);
	cairo_surface_destroy(s);
	if (o.n_verbs > 0) {
		path_of(c, pg, &o);
		HPDF_Page_Fill(pg);
	}
	free(o.verbs);
	free(o.pts);
}

static int draw_text(haru *c, HPDF_Page pg, const dl_op *o)
{
	PangoLayout *l = pango_layout_new(c->ctx);
	PangoFontDescription *fd = dl_text_font(o->face, o->size_pt);
	double size = pango_font_description_get_size(fd) / (double)PANGO_SCALE;
	pango_layout_set_font_description(l, fd);
	pango_font_description_free(fd);
	pango_layout_set_text(l, o->text, -1);
	dl_text_no_kerning(l);
	const char *text = pango_layout_get_text(l);
	/* cairo.c shows the layout with its top at y - baseline */
	double top = o->y - pango_layout_get_baseline(l) / (double)PANGO_SCALE;
	int rc = 0;
	HPDF_Page_SetRGBFill(pg, (HPDF_REAL)o->color.r, (HPDF_REAL)o->color.g,
			     (HPDF_REAL)o->color.b);
	PangoLayoutIter *it = pango_layout_get_iter(l);
	do {
		PangoLayoutRun *run = pango_layout_iter_get_run_readonly(it);
		if (!run || run->item->length == 0)
			continue;
		PangoRectangle log;
		pango_layout_iter_get_run_extents(it, NULL, &log);
		double base = top + pango_layout_iter_get_baseline(it) / (double)PANGO_SCALE -
			      run->y_offset / (double)PANGO_SCALE;
		double x = o->x + log.x / (double)PANGO_SCALE;
		haru_font *f = font_of(c, run->item->analysis.font);
		if (!f) {
			rc = -1;
			break;
		}
		int outline = too_many_glyphs(run->item->analysis.font);
		if (outline)
			glyph_outlines(c, pg, run, x, base);
		HPDF_Page_BeginText(pg);
		HPDF_Page_SetFontAndSize(pg, f->font, (HPDF_REAL)size);
		if (outline)
			HPDF_Page_SetTextRenderingMode(pg, HPDF_INVISIBLE);
		show_item(c, pg, f, size, text, run, x, base);
		if (outline)
			HPDF_Page_SetTextRenderingMode(pg, HPDF_FILL);
		HPDF_Page_EndText(pg);
	} while (pango_layout_iter_next_run(it));
	pango_layout_iter_free(it);
	g_object_unref(l);
	if (rc == 0 && failed(c, "showing the text '%.60s'", o->text) < 0)
		rc = -1;
	return rc;
}

/* ---- images, clips, links ----------------------------------------------- */

/* libharu 2.3.0's libpng error handler returns, which libpng answers by
 * abort(): a PNG is read by cairo first (as the Cairo backend reads it),
 * and one cairo cannot read is reported without reaching libharu. */
static int draw_image(haru *c, HPDF_Page pg, const dl_op *o)
{
	cairo_surface_t *s = dl_png_decode(o->png, o->png_len);
	cairo_status_t st = cairo_surface_status(s);
	cairo_surface_destroy(s);
	if (st != CAIRO_STATUS_SUCCESS) {
		wh_diag_error(c->diag, NULL, 0, 0, "an image of %zu bytes is not "
			      "a PNG that can be read: %s", o->png_len,
			      cairo_status_to_string(st));
		return -1;
	}
	HPDF_Image img = HPDF_LoadPngImageFromMem(c->pdf, o->png, (HPDF_UINT)o->png_len);
	if (img)
		HPDF_Page_DrawImage(pg, img, (HPDF_REAL)o->rect[0],
				    (HPDF_REAL)fy(c, o->rect[1] + o->rect[3]),
				    (HPDF_REAL)o->rect[2], (HPDF_REAL)o->rect[3]);
	if (failed(c, "drawing a PNG image of %zu bytes", o->png_len) < 0)
		return -1;
	return img ? 0 : -1;
}

/* The rectangle o->rect in the page's default space: the box around its
 * corners through the current transform, flipped.  Annotations are not
 * transformed by the content's matrix. */
static HPDF_Rect page_rect(const haru *c, const double r[4])
{
	double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
	for (int i = 0; i < 4; i++) {
		double x = r[0] + (i & 1 ? r[2] : 0), y = r[1] + (i & 2 ? r[3] : 0);
		double u = c->ctm[0] * x + c->ctm[2] * y + c->ctm[4];
		double v = c->ctm[1] * x + c->ctm[3] * y + c->ctm[5];
		x0 = fmin(x0, u), x1 = fmax(x1, u), y0 = fmin(y0, v), y1 = fmax(y1, v);
	}
	return (HPDF_Rect){(HPDF_REAL)x0, (HPDF_REAL)fy(c, y1), (HPDF_REAL)x1,
			   (HPDF_REAL)fy(c, y0)};
}

static HPDF_Destination dest_named(const haru *c, const char *name)
{
	for (int i = 0; i < c->n_dests; i++)
		if (!strcmp(c->dests[i].name, name))
			return c->dests[i].dst;
	return NULL;
}

static int draw_link(haru *c, HPDF_Page pg, const dl_op *o)
{
	HPDF_Rect r = page_rect(c, o->rect);
	HPDF_Annotation a;
	if (strchr(o->target, ':')) {
		a = HPDF_Page_CreateURILinkAnnot(pg, r, o->target);
	} else {
		HPDF_Destination d = dest_named(c, o->target);
		if (!d) {
			wh_diag_error(c->diag, NULL, 0, 0, "a link to the destination "
				      "'%s', which no page has", o->target);
			return -1;
		}
		a = HPDF_Page_CreateLinkAnnot(pg, r, d);
	}
	if (a)
		HPDF_LinkAnnot_SetBorderStyle(a, 0, 0, 0);
	return failed(c, "making the link to '%s'", o->target);
}

static int draw_page(haru *c, int i, const dl_page *p)
{
	HPDF_Page pg = c->pages[i];
	c->h = p->h_pt;
	c->depth = 0;
	memcpy(c->ctm, (double[6]){1, 0, 0, 1, 0, 0}, sizeof c->ctm);
	for (int k = 0; k < p->n_ops; k++) {
		const dl_op *o = &p->ops[k];
		int rc = 0;
		switch (o->kind) {
		case DL_OP_PATH:
			draw_path(c, pg, o);
			break;
		case DL_OP_TEXT:
			rc = draw_text(c, pg, o);
			break;
		case DL_OP_SAVE:
			save(c, pg);
			break;
		case DL_OP_RESTORE:
			restore(c, pg);
			break;
		case DL_OP_TRANSFORM:
			concat(c, pg, o->m);
			break;
		case DL_OP_CLIP:
			HPDF_Page_Rectangle(pg, (HPDF_REAL)o->rect[0],
					    (HPDF_REAL)fy(c, o->rect[1] + o->rect[3]),
					    (HPDF_REAL)o->rect[2], (HPDF_REAL)o->rect[3]);
			HPDF_Page_Clip(pg);
			HPDF_Page_EndPath(pg);
			break;
		case DL_OP_IMAGE:
			rc = draw_image(c, pg, o);
			break;
		case DL_OP_LINK:
			rc = draw_link(c, pg, o);
			break;
		case DL_OP_DEST:
		case DL_OP_OUTLINE:
			break; /* made before drawing (H2) */
		}
		if (rc < 0 || failed(c, "drawing operation %d of page %d", k + 1, i + 1) < 0)
			return -1;
	}
	/* a SAVE without its RESTORE is closed here, so that the page's
	 * content stream is balanced (cairo.c draws each page inside a
	 * save/restore of its own) */
	while (c->depth > 0)
		restore(c, pg);
	return failed(c, "ending page %d", i + 1);
}

/* ---- pages, destinations, outlines -------------------------------------- */

static int make_pages(haru *c, const dl_doc *d)
{
	c->pages = wh_xrealloc(NULL, (size_t)d->n_pages * sizeof *c->pages);
	for (int i = 0; i < d->n_pages; i++) {
		const dl_page *p = &d->pages[i];
		HPDF_Page pg = c->pages[i] = HPDF_AddPage(c->pdf);
		HPDF_Page_SetWidth(pg, (HPDF_REAL)p->w_pt);
		HPDF_Page_SetHeight(pg, (HPDF_REAL)p->h_pt);
		for (int k = 0; k < p->n_ops; k++) {
			const dl_op *o = &p->ops[k];
			if (o->kind != DL_OP_DEST || dest_named(c, o->target))
				continue;
			/* at the page's top left, zoom unchanged (as cairo):
			 * [page /XYZ 0 h 0].  HPDF_Destination_SetXYZ refuses a
			 * zoom of 0 (HPDF_INVALID_PARAMETER), so it is given 1
			 * and the array's zoom entry set to 0 afterwards */
			HPDF_Destination dst = HPDF_Page_CreateDestination(pg);
			HPDF_Destination_SetXYZ(dst, 0, (HPDF_REAL)p->h_pt, 1);
			HPDF_Real zoom = dst ? HPDF_Array_GetItem(dst, 4, HPDF_OCLASS_REAL)
					     : NULL;
			if (zoom)
				HPDF_Real_SetValue(zoom, 0);
			c->dests = wh_xrealloc(c->dests, (size_t)(c->n_dests + 1) *
							       sizeof *c->dests);
			c->dests[c->n_dests++] = (haru_dest){o->target, dst};
		}
		if (failed(c, "making page %d (%g x %g pt)", i + 1, p->w_pt, p->h_pt) < 0)
			return -1;
	}
	return 0;
}

/* The outline: an entry of level n goes under the last one of level n - 1
 * (levels 1 to 4, as cairo.c); level 1 entries are open.  Titles are UTF-8
 * through libharu's UTF-8 encoder, which writes them as UTF-16BE. */
static int make_outline(haru *c, const dl_doc *d)
{
	HPDF_Outline parent[5] = {NULL};
	int any = 0;
	for (int i = 0; i < d->n_pages; i++)
		for (int k = 0; k < d->pages[i].n_ops; k++) {
			const dl_op *o = &d->pages[i].ops[k];
			if (o->kind != DL_OP_OUTLINE)
				continue;
			int lv = o->level < 1 ? 1 : o->level > 4 ? 4 : o->level;
			HPDF_Outline up = lv == 1 ? NULL : parent[lv - 1];
			HPDF_Outline ol = HPDF_CreateOutline(c->pdf, up, o->text, c->utf8);
			HPDF_Destination dst = dest_named(c, o->target);
			if (ol && dst)
				HPDF_Outline_SetDestination(ol, dst);
			if (ol)
				HPDF_Outline_SetOpened(ol, lv == 1);
			parent[lv] = ol;
			for (int j = lv + 1; j < 5; j++)
				parent[j] = NULL;
			any = 1;
			if (failed(c, "making the outline entry '%.60s'", o->text) < 0)
				return -1;
		}
	if (any)
		HPDF_SetPageMode(c->pdf, HPDF_PAGE_MODE_USE_OUTLINE);
	return failed(c, "setting the page mode");
}

/* ---- page labels -------------------------------------------------------- */

/*
 * A label's parts: prefix, style and number.  "12" is decimal 12; "iv" or
 * "IV" (a roman numeral as it is written canonically) is roman 4; a label
 * ending in decimal digits (no leading zero) is that prefix and number
 * ("A-1": "A-", decimal 1); anything else is a prefix only, every page of
 * its range labelled the same (no /S).  No label: the physical page
 * number, decimal.
 */
typedef struct label {
	char prefix[32];
	int style; /* HPDF_PageNumStyle, or -1: prefix only */
	unsigned num;
} label;

static unsigned roman_value(const char *s, int upper)
{
	static const char *const dig = "ivxlcdm";
	static const unsigned val[] = {1, 5, 10, 50, 100, 500, 1000};
	unsigned v = 0;
	size_t n = strlen(s);
	if (n == 0 || n > 15)
		return 0;
	for (size_t i = 0; i < n; i++) {
		const char *p = strchr(dig, upper ? s[i] + ('a' - 'A') : s[i]);
		if (!p || !*p || (upper ? s[i] < 'A' || s[i] > 'Z' : s[i] < 'a' || s[i] > 'z'))
			return 0;
		const char *q = i + 1 < n ? strchr(dig, upper ? s[i + 1] + ('a' - 'A')
							     : s[i + 1])
					  : NULL;
		unsigned a = val[p - dig], b = q && *q ? val[q - dig] : 0;
		v = a < b ? v - a : v + a;
	}
	/* canonical only: "iiii" or "vx" are words, not numbers */
	static const char *const r[][10] = {
		{"", "i", "ii", "iii", "iv", "v", "vi", "vii", "viii", "ix"},
		{"", "x", "xx", "xxx", "xl", "l", "lx", "lxx", "lxxx", "xc"},
		{"", "c", "cc", "ccc", "cd", "d", "dc", "dcc", "dccc", "cm"},
	};
	if (v == 0 || v >= 4000)
		return 0;
	char back[20] = "";
	for (unsigned m = 0; m < v / 1000; m++)
		strcat(back, "m");
	strcat(back, r[2][v / 100 % 10]);
	strcat(back, r[1][v / 10 % 10]);
	strcat(back, r[0][v % 10]);
	for (size_t i = 0; i < n; i++)
		if ((upper ? s[i] + ('a' - 'A') : s[i]) != back[i])
			return 0;
	return back[n] ? 0 : v;
}

static label label_of(const dl_page *p, int i)
{
	label l = {"", HPDF_PAGE_NUM_STYLE_DECIMAL, (unsigned)i + 1};
	const char *s = p->label;
	if (!s[0])
		return l;
	size_t n = strlen(s), d = n;
	while (d > 0 && s[d - 1] >= '0' && s[d - 1] <= '9')
		d--;
	if (d < n && s[d] != '0' && n - d <= 9) {
		snprintf(l.prefix, sizeof l.prefix, "%.*s", (int)d, s);
		l.num = (unsigned)strtoul(s + d, NULL, 10);
		return l;
	}
	if ((l.num = roman_value(s, 0)) > 0) {
		l.style = HPDF_PAGE_NUM_STYLE_LOWER_ROMAN;
		return l;
	}
	if ((l.num = roman_value(s, 1)) > 0) {
		l.style = HPDF_PAGE_NUM_STYLE_UPPER_ROMAN;
		return l;
	}
	snprintf(l.prefix, sizeof l.prefix, "%s", s);
	l.style = -1;
	l.num = 0;
	return l;
}

/*
 * Consecutive pages with the same prefix and style and numbers one apart
 * (or the same prefix-only label) form one range.  libharu's
 * HPDF_AddPageLabel always writes a style (/S): a prefix-only range has
 * it taken out again through the dictionary API.
 */
static int make_labels(haru *c, const dl_doc *d)
{
	int any = 0;
	for (int i = 0; i < d->n_pages; i++)
		any |= d->pages[i].label[0] != 0;
	if (!any)
		return 0;
	label prev = {"", 0, 0};
	for (int i = 0; i < d->n_pages; i++) {
		label l = label_of(&d->pages[i], i);
		if (i > 0 && l.style == prev.style && !strcmp(l.prefix, prev.prefix) &&
		    (l.style < 0 || l.num == prev.num + 1)) {
			prev = l;
			continue;
		}
		prev = l;
		HPDF_AddPageLabel(c->pdf, (HPDF_UINT)i,
				  l.style < 0 ? HPDF_PAGE_NUM_STYLE_DECIMAL
					      : (HPDF_PageNumStyle)l.style,
				  l.style < 0 ? 1 : l.num, l.prefix[0] ? l.prefix : NULL);
		if (failed(c, "labelling page %d '%s'", i + 1, d->pages[i].label) < 0)
			return -1;
		if (l.style >= 0)
			continue;
		HPDF_Dict labels = HPDF_Dict_GetItem(c->pdf->catalog, "PageLabels",
						     HPDF_OCLASS_DICT);
		HPDF_Array nums = labels ? HPDF_Dict_GetItem(labels, "Nums",
							     HPDF_OCLASS_ARRAY)
					 : NULL;
		HPDF_Dict last = nums ? HPDF_Array_GetItem(nums, HPDF_Array_Items(nums) - 1,
							   HPDF_OCLASS_DICT)
				      : NULL;
		if (!last) {
			wh_diag_error(c->diag, NULL, 0, 0, "libharu wrote no page "
				      "label dictionary for page %d", i + 1);
			return -1;
		}
		HPDF_Dict_RemoveElement(last, "S");
		HPDF_Dict_RemoveElement(last, "St");
		if (failed(c, "making page %d's label '%s' a prefix only", i + 1,
			   d->pages[i].label) < 0)
			return -1;
	}
	return 0;
}

/* ---- document information ----------------------------------------------- */

static int make_info(haru *c, const dl_doc *d)
{
	/* SetInfoAttr writes through the current encoder: UTF-8 becomes
	 * UTF-16BE text strings (without it, raw UTF-8 bytes) */
	HPDF_SetCurrentEncoder(c->pdf, "UTF-8");
	const struct {
		HPDF_InfoType t;
		const char *v;
	} info[] = {
		{HPDF_INFO_TITLE, d->title},     {HPDF_INFO_AUTHOR, d->author},
		{HPDF_INFO_SUBJECT, d->subject}, {HPDF_INFO_KEYWORDS, d->keywords},
		{HPDF_INFO_CREATOR, d->creator},
	};
	for (size_t i = 0; i < sizeof info / sizeof info[0]; i++)
		if (info[i].v[0])
			HPDF_SetInfoAttr(c->pdf, info[i].t, info[i].v);
	struct tm tm;
	dl_doc_time(d, &tm);
	HPDF_Date date = {tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday, tm.tm_hour,
			  tm.tm_min, tm.tm_sec, 'Z', 0, 0};
	HPDF_SetInfoDateAttr(c->pdf, HPDF_INFO_CREATION_DATE, date);
	HPDF_SetInfoDateAttr(c->pdf, HPDF_INFO_MOD_DATE, date);
	return failed(c, "setting the document information");
}

/* ---- compression ------------------------------------------------------- */

/*
 * libharu deflates each stream with zlib's default level while the
 * document is written (HPDF_COMP_ALL); for the report that was most of
 * the render's time.  Instead each stream is deflated once with
 * libdeflate, into an already-filtered stream: its dictionary's filter
 * set to none (libharu then copies the bytes as they are, encrypting them
 * when the document is, and drops its own /Filter) and its write_fn adding
 * /Filter /FlateDecode.  A stream is deflated when libharu writes its
 * dictionary (its before_write_fn), after libharu's own last change to it
 * (a font's before_write_fn sets the filter of its CMap and CIDToGIDMap
 * streams again, and makes its font file only then).  Everything a
 * stream hook needs is reached through the dictionary's error record,
 * whose user_data is the document's haru (the error handler's).
 */
static haru *haru_of(HPDF_Dict d)
{
	return d->error ? d->error->user_data : NULL;
}

static HPDF_STATUS write_flate_key(HPDF_Dict d, HPDF_Stream s)
{
	(void)d;
	return HPDF_Stream_WriteStr(s, "/Filter /FlateDecode\012");
}

/* d's stream replaced by the m > 0 zlib bytes at z, already filtered.
 * 0, or -1 (the dictionary unchanged). */
static int put_deflated(HPDF_Dict d, const unsigned char *z, size_t m)
{
	HPDF_Stream ns = m ? HPDF_MemStream_New(d->mmgr, (HPDF_UINT)m) : NULL;
	if (!ns)
		return -1;
	if (HPDF_Stream_Write(ns, z, (HPDF_UINT)m) != HPDF_OK) {
		HPDF_Stream_Free(ns);
		return -1;
	}
	if (d->stream)
		HPDF_Stream_Free(d->stream);
	d->stream = ns;
	d->filter = HPDF_STREAM_FILTER_NONE;
	d->write_fn = write_flate_key;
	return 0;
}

/* d's stream replaced by the zlib stream of the n bytes at in.  0, or -1
 * (the dictionary unchanged). */
static int set_deflated(haru *c, HPDF_Dict d, const void *in, size_t n)
{
	size_t cap = libdeflate_zlib_compress_bound(c->deflate, n);
	unsigned char *out = wh_xrealloc(NULL, cap);
	size_t m = libdeflate_zlib_compress(c->deflate, in, n, out, cap);
	int rc = put_deflated(d, out, m);
	free(out);
	return rc;
}

/* The bytes of the memory stream s, contiguous (caller frees), their
 * count in *n; NULL if s is not a memory stream or cannot be read. */
static unsigned char *gather(HPDF_Stream s, size_t *n)
{
	if (!s || s->type != HPDF_STREAM_MEMORY)
		return NULL;
	size_t got = 0;
	*n = s->size;
	unsigned char *in = wh_xrealloc(NULL, *n ? *n : 1);
	HPDF_UINT bsz = HPDF_MemStream_GetBufSize(s);
	for (HPDF_UINT i = 0; got < *n; i++) {
		HPDF_UINT len;
		HPDF_BYTE *p = HPDF_MemStream_GetBufPtr(s, i, &len);
		if (!p)
			break;
		size_t k = *n - got < bsz ? *n - got : bsz;
		memcpy(in + got, p, k);
		got += k;
	}
	if (got == *n)
		return in;
	free(in);
	return NULL;
}

/* The stream d->stream (memory) replaced by the zlib stream of its bytes.
 * 0, or -1 (the dictionary unchanged). */
static int deflate_stream(haru *c, HPDF_Dict d)
{
	size_t n;
	unsigned char *in = gather(d->stream, &n);
	int rc = in ? set_deflated(c, d, in, n) : -1;
	free(in);
	return rc;
}

/* A stream dictionary's before_write_fn: deflated now if libharu would
 * (its filter then, not when hooked: a font sets its CMap's and
 * CIDToGIDMap's while it is written). */
static HPDF_STATUS deflate_before_write(HPDF_Dict d)
{
	haru *c = haru_of(d);
	d->before_write_fn = NULL;
	if (c && c->deflate && d->filter == HPDF_STREAM_FILTER_FLATE_DECODE)
		deflate_stream(c, d); /* on failure libharu deflates it */
	return HPDF_OK;
}

/* Every stream dictionary in the document's cross-reference table from
 * entry c->hooked on gets deflate_before_write (libharu's own
 * dictionaries with hooks of theirs are left to it). */
static void hook_streams(haru *c)
{
	HPDF_List l = c->pdf->xref->entries;
	for (; c->hooked < l->count; c->hooked++) {
		HPDF_XrefEntry e = HPDF_List_ItemAt(l, c->hooked);
		HPDF_Obj_Header *h = e ? e->obj : NULL;
		if (!h || (h->obj_class & HPDF_OCLASS_ANY) != HPDF_OCLASS_DICT)
			continue;
		HPDF_Dict d = e->obj;
		if (d->stream && !d->before_write_fn && !d->write_fn && !d->after_write_fn)
			d->before_write_fn = deflate_before_write;
	}
}

/* A Type0 font's before_write_fn: libharu's (which makes the font
 * descriptor and the subset font file), then the new streams hooked. */
static HPDF_STATUS font_before_write(HPDF_Dict d)
{
	haru *c = haru_of(d);
	HPDF_STATUS st = c && c->font_before_write ? c->font_before_write(d) : HPDF_OK;
	if (c && st == HPDF_OK)
		hook_streams(c);
	return st;
}

/*
 * The big streams, known before the document is written (the attachments,
 * and the page contents, which libharu adds nothing to when a page ends
 * outside a path or text object with no graphics state saved), are
 * deflated together before it, on dl_jobs() threads with a compressor
 * each: a stream's bytes depend only on its own input and the level, so
 * the file is the same whatever the threads and their order.  The
 * threads touch no libharu object; the streams are swapped in afterwards
 * on this thread.  A job that fails is left to deflate_before_write.
 */
static void queue_deflate(haru *c, HPDF_Dict d, const unsigned char *in, size_t n,
			  unsigned char *own, int fill)
{
	c->jobs = wh_xrealloc(c->jobs, (size_t)(c->n_jobs + 1) * sizeof *c->jobs);
	c->jobs[c->n_jobs++] = (haru_zjob){d, in, n, own, fill, NULL, 0};
}

typedef struct zqueue {
	haru_zjob *jobs;
	int n;
	atomic_int next;
} zqueue;

static void *zworker(void *arg)
{
	zqueue *q = arg;
	struct libdeflate_compressor *z = libdeflate_alloc_compressor(HARU_DEFLATE_LEVEL);
	if (!z)
		return NULL; /* the other workers take its jobs */
	for (int i; (i = atomic_fetch_add(&q->next, 1)) < q->n;) {
		haru_zjob *j = &q->jobs[i];
		size_t cap = libdeflate_zlib_compress_bound(z, j->n);
		j->out = malloc(cap);
		j->m = j->out ? libdeflate_zlib_compress(z, j->n ? j->in : (const unsigned char *)"",
							 j->n, j->out, cap)
			      : 0;
	}
	libdeflate_free_compressor(z);
	return NULL;
}

static int larger_first(const void *a, const void *b)
{
	const haru_zjob *x = a, *y = b;
	return x->n < y->n ? 1 : x->n > y->n ? -1 : 0;
}

/* The page contents queued (see above), then every job run. */
static void run_jobs(haru *c)
{
	for (HPDF_UINT i = 0; i < c->pdf->page_list->count; i++) {
		HPDF_Page pg = HPDF_List_ItemAt(c->pdf->page_list, i);
		HPDF_PageAttr attr = pg ? pg->attr : NULL;
		HPDF_Dict d = attr ? attr->contents : NULL;
		if (!d || d->filter != HPDF_STREAM_FILTER_FLATE_DECODE || d->write_fn ||
		    attr->gmode != HPDF_GMODE_PAGE_DESCRIPTION ||
		    (attr->gstate && attr->gstate->prev))
			continue;
		size_t n;
		unsigned char *in = gather(d->stream, &n);
		if (in)
			queue_deflate(c, d, in, n, in, 0);
	}
	if (c->n_jobs == 0)
		return;
	qsort(c->jobs, (size_t)c->n_jobs, sizeof *c->jobs, larger_first);
	zqueue q = {c->jobs, c->n_jobs, 0};
	int nt = dl_jobs() - 1;
	if (nt > c->n_jobs - 1)
		nt = c->n_jobs - 1;
	pthread_t t[64];
	int started = 0;
	while (started < nt && pthread_create(&t[started], NULL, zworker, &q) == 0)
		started++;
	zworker(&q);
	for (int i = 0; i < started; i++)
		pthread_join(t[i], NULL);
	for (int i = 0; i < c->n_jobs; i++) {
		haru_zjob *j = &c->jobs[i];
		if ((!j->out || put_deflated(j->d, j->out, j->m) < 0) && j->fill && j->n)
			HPDF_Stream_Write(j->d->stream, j->in, (HPDF_UINT)j->n);
		free(j->out);
		free(j->own);
	}
	free(c->jobs);
	c->jobs = NULL;
	c->n_jobs = 0;
}

/* ---- ToUnicode ---------------------------------------------------------- */

/*
 * libharu 2.3.0 gives each UTF-8 font a /ToUnicode stream that is not a
 * ToUnicode CMap: it is its encoding CMap (CMapType 1, "1 begincidrange
 * <0000> <FFFF> 0", which maps codes to CIDs, not to text) with a
 * notdefrange of one-byte codes in a two-byte code space.  Poppler warns
 * "Invalid 'begincidrange' operator in ToUnicode CMap" for every font.
 * With that encoding a shown code is the character's UTF-16 code unit
 * (BMP only), so the stream is rewritten as the identity over the codes
 * the document shows in that font: bfranges of consecutive codes, within
 * one high byte, at most 100 to a block.
 */
static void mark_used(haru_font *hf, const char *s, size_t n)
{
	const char *end = s + n;
	while (s < end) {
		gunichar u = g_utf8_get_char_validated(s, end - s);
		if (u == (gunichar)-1 || u == (gunichar)-2)
			break;
		if (u < 0x10000)
			hf->used[u >> 3] |= (unsigned char)(1u << (u & 7));
		s = g_utf8_next_char(s);
	}
}

static int is_used(const haru_font *hf, unsigned u)
{
	return hf->used[u >> 3] >> (u & 7) & 1;
}

static int to_unicode(haru *c, haru_font *hf)
{
	HPDF_Dict tu = HPDF_Dict_GetItem(hf->font, "ToUnicode", HPDF_OCLASS_DICT);
	if (!tu || !tu->stream)
		return failed(c, "finding the ToUnicode CMap of '%s'", hf->file);
	wh_buf b = {0};
	wh_buf_printf(&b, "/CIDInit /ProcSet findresource begin\n12 dict begin\n"
		    "begincmap\n/CIDSystemInfo << /Registry (Adobe) /Ordering (UCS) "
		    "/Supplement 0 >> def\n/CMapName /Adobe-Identity-UCS def\n"
		    "/CMapType 2 def\n1 begincodespacerange\n<0000> <FFFF>\n"
		    "endcodespacerange\n");
	unsigned lo[100], hi[100];
	int n = 0;
	for (unsigned u = 0; u <= 0x10000; u++) {
		int in = u < 0x10000 && is_used(hf, u);
		if (in && (n == 0 || hi[n - 1] != u - 1 || (u & 0xFF) == 0)) {
			if (n == 100) {
				wh_buf_printf(&b, "100 beginbfrange\n");
				for (int i = 0; i < n; i++)
					wh_buf_printf(&b, "<%04X> <%04X> <%04X>\n", lo[i], hi[i], lo[i]);
				wh_buf_printf(&b, "endbfrange\n");
				n = 0;
			}
			lo[n] = hi[n] = u;
			n++;
		} else if (in) {
			hi[n - 1] = u;
		}
	}
	if (n > 0) {
		wh_buf_printf(&b, "%d beginbfrange\n", n);
		for (int i = 0; i < n; i++)
			wh_buf_printf(&b, "<%04X> <%04X> <%04X>\n", lo[i], hi[i], lo[i]);
		wh_buf_printf(&b, "endbfrange\n");
	}
	wh_buf_printf(&b, "endcmap\nCMapName currentdict /CMap defineresource pop\n"
		    "end\nend\n");
	HPDF_Stream ns = HPDF_MemStream_New(tu->mmgr, (HPDF_UINT)b.len);
	if (ns && HPDF_Stream_Write(ns, (const HPDF_BYTE *)b.data, (HPDF_UINT)b.len) == HPDF_OK) {
		HPDF_Stream_Free(tu->stream);
		tu->stream = ns;
	} else if (ns) {
		HPDF_Stream_Free(ns);
	}
	wh_buf_free(&b);
	/* the encoding CMap's own entries; a ToUnicode stream has none */
	static const char *const keys[] = {"Type", "CMapName", "CIDSystemInfo", "WMode"};
	for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++)
		HPDF_Dict_RemoveElement(tu, keys[i]);
	return failed(c, "writing the ToUnicode CMap of '%s'", hf->file);
}

/* ---- attachments -------------------------------------------------------- */

static int by_name(const void *a, const void *b)
{
	const dl_attachment *x = *(const dl_attachment *const *)a;
	const dl_attachment *y = *(const dl_attachment *const *)b;
	return strcmp(x->name, y->name);
}

/*
 * Each attachment is a file specification (/Type /Filespec, /F and /UF
 * the name, /Desc) whose /EF /F is an embedded-file stream (/Subtype the
 * MIME type, /Params /Size) holding the bytes deflated once.  libharu's
 * HPDF_AttachFile is not used: it reads a file by its path and writes
 * that path as the name, and its name tree (HPDF_NameTree_Add) both
 * compares keys by length before bytes (HPDF_String_Cmp) and, inserting
 * a key before others, drops the key's value (HPDF_Array_Insert looks the
 * target up through the new object's class, a proxy, so it is never
 * found), which left the report's tree with a key without a value and
 * every later pair shifted.  The EmbeddedFiles tree is one /Names array
 * written here in byte order (strcmp, as the tree's keys must be).
 */
static int attach(haru *c, const dl_haru_opts *o)
{
	if (!o || o->n_attach <= 0)
		return 0;
	const dl_attachment **a = wh_xrealloc(NULL, (size_t)o->n_attach * sizeof *a);
	int rc = -1;
	for (int i = 0; i < o->n_attach; i++) {
		a[i] = &o->attach[i];
		const char *nm = a[i]->name;
		if (!nm || !nm[0] || strchr(nm, '/') || !strcmp(nm, ".") ||
		    !strcmp(nm, "..") || strlen(nm) > 200) {
			wh_diag_error(c->diag, NULL, 0, 0, "cannot attach a file named "
				      "'%s': a name is a file name without folders",
				      nm ? nm : "(null)");
			goto out;
		}
	}
	qsort(a, (size_t)o->n_attach, sizeof *a, by_name);
	for (int i = 1; i < o->n_attach; i++)
		if (!strcmp(a[i]->name, a[i - 1]->name)) {
			wh_diag_error(c->diag, NULL, 0, 0, "two attachments are named '%s'",
				      a[i]->name);
			goto out;
		}
	HPDF_MMgr mm = c->pdf->mmgr;
	HPDF_Xref xref = c->pdf->xref;
	HPDF_NameDict names = HPDF_NameDict_New(mm, xref);
	HPDF_NameTree tree = HPDF_NameTree_New(mm, xref);
	HPDF_Array items = tree ? HPDF_Dict_GetItem(tree, "Names", HPDF_OCLASS_ARRAY)
				: NULL;
	if (names && tree) {
		HPDF_Catalog_SetNames(c->pdf->catalog, names);
		HPDF_NameDict_SetNameTree(names, HPDF_NAME_EMBEDDED_FILES, tree);
	}
	if (failed(c, "making the EmbeddedFiles name tree") < 0)
		goto out;
	if (!items) {
		wh_diag_error(c->diag, NULL, 0, 0, "libharu's name tree has no /Names");
		goto out;
	}
	for (int i = 0; i < o->n_attach; i++) {
		const dl_attachment *at = a[i];
		HPDF_Dict fs = HPDF_Dict_New(mm);
		if (fs)
			HPDF_Xref_Add(xref, fs);
		HPDF_Dict ef = HPDF_Dict_New(mm);
		HPDF_Dict stream = HPDF_DictStream_New(mm, xref);
		if (failed(c, "attaching '%s'", at->name) < 0)
			goto out;
		if (!fs || !ef || !stream) {
			wh_diag_error(c->diag, NULL, 0, 0, "libharu cannot make the "
				      "attachment '%s'", at->name);
			goto out;
		}
		HPDF_Dict_AddName(fs, "Type", "Filespec");
		HPDF_Dict_Add(fs, "F", HPDF_String_New(mm, at->name, NULL));
		HPDF_Dict_Add(fs, "UF", HPDF_String_New(mm, at->name, c->utf8));
		if (at->description)
			HPDF_Dict_Add(fs, "Desc", HPDF_String_New(mm, at->description,
								  c->utf8));
		HPDF_Dict_Add(fs, "EF", ef);
		HPDF_Dict_Add(ef, "F", stream);
		HPDF_Dict_AddName(stream, "Type", "EmbeddedFile");
		if (at->mime)
			HPDF_Dict_AddName(stream, "Subtype", at->mime);
		HPDF_Dict params = HPDF_Dict_New(mm);
		if (params) {
			HPDF_Dict_AddNumber(params, "Size", (HPDF_INT32)at->len);
			HPDF_Dict_Add(stream, "Params", params);
		}
		/* deflated from the caller's bytes (not copied into libharu's
		 * stream first) by run_jobs; failing that, they are copied in
		 * and deflate_before_write or libharu deflates them */
		stream->filter = HPDF_STREAM_FILTER_FLATE_DECODE;
		queue_deflate(c, stream, at->data, at->len, NULL, 1);
		HPDF_Array_Add(items, HPDF_String_New(mm, at->name, NULL));
		HPDF_Array_Add(items, fs);
		if (failed(c, "attaching '%s'", at->name) < 0)
			goto out;
	}
	rc = 0;
out:
	free(a);
	return rc;
}

/* ---- encryption --------------------------------------------------------- */

/*
 * A class submittal must open only with its password and then only
 * print.  In PDF the owner password lifts every restriction, so the given
 * password is the user password (the one the document opens with, print
 * only), and the owner password is 32 random hex digits, never kept: no
 * one can lift the restrictions (the author renders the report again).
 */
static int encrypt(haru *c, const char *password)
{
	unsigned char r[16];
	int fd = open("/dev/urandom", O_RDONLY);
	ssize_t got = fd >= 0 ? read(fd, r, sizeof r) : -1;
	if (fd >= 0)
		close(fd);
	if (got != (ssize_t)sizeof r) {
		wh_diag_error(c->diag, NULL, 0, 0, "cannot read /dev/urandom for "
			      "the owner password");
		return -1;
	}
	char owner[33];
	for (int i = 0; i < 16; i++)
		snprintf(owner + 2 * i, 3, "%02x", r[i]);
	if (!strcmp(owner, password)) /* libharu refuses owner == user */
		owner[0] = owner[0] == 'x' ? 'y' : 'x';
	HPDF_SetPassword(c->pdf, owner, password);
	/* print at full quality too (bit 12, R3's "faithful" printing;
	 * libharu has no name for it but passes it on) */
	HPDF_SetPermission(c->pdf, HPDF_ENABLE_PRINT | HARU_PRINT_HIGH);
	HPDF_SetEncryptionMode(c->pdf, HPDF_ENCRYPT_R3, 16);
	return failed(c, "setting the encryption");
}

/* ---- the document ------------------------------------------------------- */

static int save_to(haru *c, unsigned char **out, size_t *n)
{
	HPDF_SaveToStream(c->pdf);
	if (failed(c, "writing the PDF") < 0)
		return -1;
	HPDF_UINT32 size = HPDF_GetStreamSize(c->pdf);
	unsigned char *b = wh_xrealloc(NULL, size ? size : 1);
	HPDF_UINT32 got = 0;
	while (got < size) {
		HPDF_UINT32 len = size - got;
		HPDF_STATUS st = HPDF_ReadFromStream(c->pdf, b + got, &len);
		got += len;
		if (st == HPDF_STREAM_EOF || len == 0)
			break;
	}
	/* reading to the end "fails" with HPDF_STREAM_EOF; not an error */
	if (c->err == HPDF_STREAM_EOF)
		c->err = 0;
	if (HPDF_GetError(c->pdf) == HPDF_STREAM_EOF)
		HPDF_ResetError(c->pdf);
	if (got != size || failed(c, "reading the PDF back") < 0) {
		if (!c->err)
			wh_diag_error(c->diag, NULL, 0, 0, "libharu gave %u of the "
				      "PDF's %u bytes", (unsigned)got, (unsigned)size);
		free(b);
		return -1;
	}
	*out = b;
	*n = size;
	return 0;
}

int dl_render_haru(const dl_doc *d, const dl_haru_opts *o, unsigned char **out,
		   size_t *n, wh_diag *diag)
{
	*out = NULL;
	*n = 0;
	if (!dl_text_fontmap() || d->n_pages == 0) {
		wh_diag_error(diag, NULL, 0, 0, "nothing to render");
		return -1;
	}
	if (o && o->password && !o->password[0]) {
		wh_diag_error(diag, NULL, 0, 0, "an empty password");
		return -1;
	}
	haru c = {.diag = diag};
	c.pdf = HPDF_New(on_error, &c);
	if (!c.pdf) {
		wh_diag_error(diag, NULL, 0, 0, "libharu cannot make a document");
		return -1;
	}
	c.ctx = pango_font_map_create_context(dl_text_fontmap());
	dl_text_setup_context(c.ctx);
	HPDF_SetCompressionMode(c.pdf, HPDF_COMP_ALL);
	c.deflate = libdeflate_alloc_compressor(HARU_DEFLATE_LEVEL);
	HPDF_UseUTFEncodings(c.pdf);
	c.utf8 = HPDF_GetEncoder(c.pdf, "UTF-8");
	int rc = -1;
	if (failed(&c, "setting up the document") < 0 || make_info(&c, d) < 0 ||
	    make_pages(&c, d) < 0 || make_outline(&c, d) < 0 ||
	    make_labels(&c, d) < 0 || attach(&c, o) < 0 ||
	    (o && o->password && encrypt(&c, o->password) < 0))
		goto out;
	for (int i = 0; i < d->n_pages; i++)
		if (draw_page(&c, i, &d->pages[i]) < 0)
			goto out;
	for (int i = 0; i < c.n_fonts; i++)
		if (to_unicode(&c, c.fonts[i]) < 0)
			goto out;
	run_jobs(&c);
	if (c.deflate)
		hook_streams(&c);
	rc = save_to(&c, out, n);
out:
	HPDF_Free(c.pdf);
	g_object_unref(c.ctx);
	for (int i = 0; i < c.n_fonts; i++) {
		free(c.fonts[i]->file);
		free(c.fonts[i]);
	}
	free(c.fonts);
	if (c.deflate)
		libdeflate_free_compressor(c.deflate);
	for (int i = 0; i < c.n_jobs; i++)
		free(c.jobs[i].own);
	free(c.jobs);
	free(c.dests);
	free(c.pages);
	free(c.stack);
	return rc;
}
