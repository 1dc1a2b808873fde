/*
 * text.c - fonts and text layout: Pango over a private fontconfig
 * configuration that knows only the fonts in fonts/.
 *
 * Layout happens once, at 72 units per inch, with hinting and hint metrics
 * off and kerning and ligatures off.  Each Pango run of the laid-out text
 * becomes one text operation (string, face, size, x, baseline) in the
 * display list; the Cairo backend shapes each run again on its own, which
 * gives the same glyphs at the same places because the run was shaped on
 * its own in the first place.
 *
 * The font map is the program's only global mutable state (docs/HACKING.md): it
 * is created by dl_fonts_init() and read by everything else.  A thread
 * that renders beside the main one (files.c) draws with a font map of its
 * own over the same fontconfig configuration, made by
 * dl_fonts_thread_begin(): Pango's font maps are one per thread.
 */
#define _XOPEN_SOURCE 700 /* realpath */
#include "render/render.h"
#include "render/internal.h"

#include <cairo.h>
#include <fontconfig/fontconfig.h>
#include <limits.h>
#include <pango/pangocairo.h>
#include <pango/pangofc-fontmap.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static struct {
	FcConfig *config;
	PangoFontMap *map;
	PangoContext *ctx;
	char dir[PATH_MAX];
	char tree_cache[PATH_MAX]; /* build/fontcache when run from a tree */
	char cjk_dir[PATH_MAX];    /* the CJK fallback's folder; "" none */
	_Atomic long unknown_glyphs; /* laid out with no font to draw them
				      (from any thread that lays out) */
} fonts;

/* DejaVu has no CJK ideographs: Droid Sans Fallback (Debian package
 * fonts-droid-fallback, Apache 2.0) supplies them, from
 * $WHEELHOUSE_CJK_FONTS or its Debian folder.  Without it, such text is
 * laid out with empty boxes and counted (dl_fonts_unknown_glyphs). */
#define CJK_FILE "DroidSansFallbackFull.ttf"
#define CJK_DEBIAN_DIR "/usr/share/fonts/truetype/droid"

static void find_cjk(void)
{
	const char *env = getenv("WHEELHOUSE_CJK_FONTS");
	const char *dir = env && *env ? env : CJK_DEBIAN_DIR;
	char p[PATH_MAX + 64];
	snprintf(p, sizeof p, "%.*s/%s", PATH_MAX - 1, dir, CJK_FILE);
	fonts.cjk_dir[0] = 0;
	if (access(p, R_OK) == 0) {
		char *abs = realpath(dir, NULL);
		snprintf(fonts.cjk_dir, sizeof fonts.cjk_dir, "%s", abs ? abs : dir);
		free(abs);
	}
}

/* The face every dl_face maps to (all in fonts/). */
static const struct {
	const char *family;
	PangoWeight weight;
	PangoStyle style;
} faces[DL_N_FACES] = {
	{"DejaVu Sans", PANGO_WEIGHT_NORMAL, PANGO_STYLE_NORMAL},
	{"DejaVu Sans", PANGO_WEIGHT_BOLD, PANGO_STYLE_NORMAL},
	{"DejaVu Sans", PANGO_WEIGHT_NORMAL, PANGO_STYLE_OBLIQUE},
	{"DejaVu Sans", PANGO_WEIGHT_BOLD, PANGO_STYLE_OBLIQUE},
	{"DejaVu Sans Condensed", PANGO_WEIGHT_NORMAL, PANGO_STYLE_NORMAL},
	{"DejaVu Sans Condensed", PANGO_WEIGHT_BOLD, PANGO_STYLE_NORMAL},
};

/* $WHEELHOUSE_FONTS; fonts/ of the tree the executable was built in
 * (build/wheelhouse -> fonts/, build/tests/unit/x -> fonts/), whose cache
 * then lives in the build tree; $(prefix)/share/wheelhouse/fonts. */
static int find_dir(const char *dir, char *out, size_t n)
{
	if (dir) {
		/* fontconfig wants an absolute path */
		char *abs = realpath(dir, NULL);
		snprintf(out, n, "%s", abs ? abs : dir);
		free(abs);
		char p[PATH_MAX + 32];
		snprintf(p, sizeof p, "%.*s/DejaVuSans.ttf", PATH_MAX - 1, out);
		return access(p, R_OK) == 0 ? 0 : -1;
	}
	char exe[PATH_MAX];
	if (wh_data_dir("WHEELHOUSE_FONTS", "fonts", "DejaVuSans.ttf", out, n,
			exe, sizeof exe) < 0)
		return -1;
	/* a build tree keeps its font cache beside the binary */
	if (exe[0])
		snprintf(fonts.tree_cache, sizeof fonts.tree_cache, "%.*s/fontcache",
			 PATH_MAX - 40, exe);
	return 0;
}

static void cache_dir(char *out, size_t n)
{
	const char *env = getenv("WHEELHOUSE_FONT_CACHE");
	const char *xdg = getenv("XDG_CACHE_HOME"), *home = getenv("HOME");
	if (env && *env)
		snprintf(out, n, "%s", env);
	else if (fonts.tree_cache[0])
		snprintf(out, n, "%s", fonts.tree_cache);
	else if (xdg && *xdg)
		snprintf(out, n, "%s/wheelhouse/fontconfig", xdg);
	else if (home && *home)
		snprintf(out, n, "%s/.cache/wheelhouse/fontconfig", home);
	else
		snprintf(out, n, "/tmp/wheelhouse-fontconfig");
}

static PangoFontMap *new_map(void)
{
	PangoFontMap *m = pango_cairo_font_map_new_for_font_type(CAIRO_FONT_TYPE_FT);
	pango_fc_font_map_set_config(PANGO_FC_FONT_MAP(m), fonts.config);
	return m;
}

int dl_fonts_init(const char *dir, wh_diag *d)
{
	if (fonts.map)
		return 0;
	if (find_dir(dir, fonts.dir, sizeof fonts.dir) < 0) {
		wh_diag_error(d, NULL, 0, 0,
			      "cannot find the bundled fonts (DejaVuSans.ttf) in "
			      "'%s'; set WHEELHOUSE_FONTS to the fonts/ folder",
			      dir ? dir : fonts.dir);
		return -1;
	}
	char cache[PATH_MAX], xml[4 * PATH_MAX], cjk[PATH_MAX + 16] = "";
	cache_dir(cache, sizeof cache);
	find_cjk();
	if (fonts.cjk_dir[0])
		snprintf(cjk, sizeof cjk, "<dir>%s</dir>", fonts.cjk_dir);
	snprintf(xml, sizeof xml,
		 "<?xml version=\"1.0\"?><fontconfig><dir>%s</dir>%s"
		 "<cachedir>%s</cachedir></fontconfig>",
		 fonts.dir, cjk, cache);
	fonts.config = FcConfigCreate();
	if (!FcConfigParseAndLoadFromMemory(fonts.config, (const FcChar8 *)xml,
					    FcTrue) ||
	    !FcConfigBuildFonts(fonts.config)) {
		wh_diag_error(d, NULL, 0, 0, "fontconfig cannot load '%s'", fonts.dir);
		FcConfigDestroy(fonts.config);
		fonts.config = NULL;
		return -1;
	}
	fonts.map = new_map();
	fonts.ctx = pango_font_map_create_context(fonts.map);
	dl_text_setup_context(fonts.ctx);
	return 0;
}

const char *dl_fonts_dir(void)
{
	return fonts.dir;
}

const char *dl_fonts_cjk_dir(void)
{
	return fonts.cjk_dir;
}

long dl_fonts_unknown_glyphs(void)
{
	return fonts.unknown_glyphs;
}

static void forget_last(void);

void dl_fonts_done(void)
{
	forget_last(); /* its layout holds the font map */
	if (fonts.ctx)
		g_object_unref(fonts.ctx);
	if (fonts.map)
		g_object_unref(fonts.map);
	if (fonts.config)
		FcConfigDestroy(fonts.config);
	memset(&fonts, 0, sizeof fonts);
}

static _Thread_local PangoFontMap *thread_map; /* a rendering thread's */

void dl_fonts_thread_begin(void)
{
	if (fonts.config && !thread_map)
		thread_map = new_map();
}

void dl_fonts_thread_end(void)
{
	forget_last();
	if (thread_map)
		g_object_unref(thread_map);
	thread_map = NULL;
}

PangoFontMap *dl_text_fontmap(void)
{
	return thread_map ? thread_map : fonts.map;
}

void dl_text_setup_context(PangoContext *ctx)
{
	cairo_font_options_t *o = cairo_font_options_create();
	cairo_font_options_set_hint_style(o, CAIRO_HINT_STYLE_NONE);
	cairo_font_options_set_hint_metrics(o, CAIRO_HINT_METRICS_OFF);
	cairo_font_options_set_antialias(o, CAIRO_ANTIALIAS_GRAY);
	pango_cairo_context_set_font_options(ctx, o);
	pango_cairo_context_set_resolution(ctx, 72);
	/* at 72 units per inch, rounded glyph positions would put every
	 * advance on a whole point: uneven letter spacing */
	pango_context_set_round_glyph_positions(ctx, FALSE);
	cairo_font_options_destroy(o);
}

PangoFontDescription *dl_text_font(dl_face face, double size_pt)
{
	PangoFontDescription *fd = pango_font_description_new();
	pango_font_description_set_family(fd, faces[face].family);
	pango_font_description_set_weight(fd, faces[face].weight);
	pango_font_description_set_style(fd, faces[face].style);
	pango_font_description_set_size(fd, (int)(size_pt * PANGO_SCALE + 0.5));
	return fd;
}

void dl_text_no_kerning(PangoLayout *l)
{
	PangoAttrList *a = pango_layout_get_attributes(l);
	PangoAttrList *own = a ? pango_attr_list_copy(a) : pango_attr_list_new();
	pango_attr_list_insert(own, pango_attr_font_features_new(
					    "-kern,-liga,-clig,-calt,-dlig"));
	pango_layout_set_attributes(l, own);
	pango_attr_list_unref(own);
}

/* The dl_face of a run's font (the closest of ours). */
static dl_face face_of(PangoFont *font, double *size_pt)
{
	PangoFontDescription *fd = pango_font_describe(font);
	const char *fam = pango_font_description_get_family(fd);
	int bold = pango_font_description_get_weight(fd) >= PANGO_WEIGHT_SEMIBOLD;
	int ital = pango_font_description_get_style(fd) != PANGO_STYLE_NORMAL;
	int cond = fam && strstr(fam, "Condensed");
	int stretch = pango_font_description_get_stretch(fd) < PANGO_STRETCH_NORMAL;
	*size_pt = (double)pango_font_description_get_size(fd) / PANGO_SCALE;
	pango_font_description_free(fd);
	if (cond || stretch)
		return bold ? DL_CONDENSED_BOLD : DL_CONDENSED;
	return bold ? (ital ? DL_BOLD_ITALIC : DL_BOLD)
		    : (ital ? DL_ITALIC : DL_REGULAR);
}

static PangoLayout *layout_for(double w, double h, const dl_font *f,
			       const char *markup)
{
	PangoLayout *l = pango_layout_new(fonts.ctx);
	PangoFontDescription *fd = dl_text_font(f->face, f->size_pt);
	pango_layout_set_font_description(l, fd);
	pango_font_description_free(fd);
	pango_layout_set_markup(l, markup, -1);
	dl_text_no_kerning(l);
	if (w > 0)
		pango_layout_set_width(l, (int)(w * PANGO_SCALE));
	pango_layout_set_wrap(l, PANGO_WRAP_WORD_CHAR);
	if (f->line_spacing > 0)
		pango_layout_set_line_spacing(l, (float)f->line_spacing);
	pango_layout_set_alignment(l, f->align == DL_CENTER ? PANGO_ALIGN_CENTER
				   : f->align == DL_RIGHT   ? PANGO_ALIGN_RIGHT
							    : PANGO_ALIGN_LEFT);
	return l;
}

static void extent_of(PangoLayout *l, double h, dl_extent *e)
{
	PangoRectangle ink, log;
	pango_layout_get_extents(l, &ink, &log);
	e->w_pt = (double)log.width / PANGO_SCALE;
	e->h_pt = (double)log.height / PANGO_SCALE;
	e->baseline_pt = (double)pango_layout_get_baseline(l) / PANGO_SCALE;
	e->lines = pango_layout_get_line_count(l);
	e->clipped = h > 0 && e->h_pt > h + 0.01;
}

/* The layout dl_text_measure made last, kept for a dl_text of the same
 * markup, width and font: a title bar or a field that fits measures what
 * it then draws, and a layout is the same laid out once or twice.  Per
 * thread, as the font maps are. */
static _Thread_local struct {
	PangoLayout *l;
	double w;
	dl_font f;
	char *markup;
} last;

static void forget_last(void)
{
	if (last.l)
		g_object_unref(last.l);
	free(last.markup);
	memset(&last, 0, sizeof last);
}

/* What layout_for(w, 0, f, markup) would make: the kept one, taken. */
static PangoLayout *layout_again(double w, const dl_font *f, const char *markup)
{
	if (last.l && last.w == w && last.f.face == f->face &&
	    last.f.size_pt == f->size_pt && last.f.align == f->align &&
	    last.f.line_spacing == f->line_spacing && !strcmp(last.markup, markup)) {
		PangoLayout *l = last.l;
		last.l = NULL;
		forget_last();
		return l;
	}
	return layout_for(w, 0, f, markup);
}

void dl_text_measure(double w, const dl_font *f, const char *markup,
		     dl_extent *ext)
{
	PangoLayout *l = layout_for(w, 0, f, markup);
	extent_of(l, 0, ext);
	forget_last();
	last.l = l;
	last.w = w;
	last.f = *f;
	last.markup = wh_xstrdup(markup);
}

/*
 * One line that fits w: the plain text of `markup`, shortened at a
 * character boundary and ended with an ellipsis when needed.  Done here,
 * not by Pango, so that every run holds its own text.  NULL: it fits.
 */
static char *ellipsized(double w, const dl_font *f, const char *markup)
{
	dl_font one = *f;
	one.ellipsize = 0;
	dl_extent e;
	dl_text_measure(0, &one, markup, &e);
	if (w <= 0 || e.w_pt <= w)
		return NULL;
	char *plain = NULL;
	if (!pango_parse_markup(markup, -1, 0, NULL, &plain, NULL, NULL))
		plain = g_strdup(markup);
	size_t n = strlen(plain);
	char *out = NULL;
	while (n > 0) {
		const char *prev = g_utf8_find_prev_char(plain, plain + n);
		n = prev ? (size_t)(prev - plain) : 0;
		char *cut = g_strndup(plain, n);
		char *esc = g_markup_escape_text(cut, -1);
		char *try = g_strconcat(esc, "\u2026", NULL);
		g_free(cut);
		g_free(esc);
		dl_text_measure(0, &one, try, &e);
		if (e.w_pt <= w || n == 0) {
			out = wh_xstrdup(try);
			g_free(try);
			break;
		}
		g_free(try);
	}
	g_free(plain);
	return out ? out : wh_xstrdup("\u2026");
}

void dl_text(dl_page *pg, double x, double y, double w, double h,
	     const dl_font *f, const char *markup, dl_extent *ext)
{
	char *short_markup = f->ellipsize ? ellipsized(w, f, markup) : NULL;
	PangoLayout *l = layout_again(w, f, short_markup ? short_markup : markup);
	fonts.unknown_glyphs += pango_layout_get_unknown_glyphs_count(l);
	const char *text = pango_layout_get_text(l);
	PangoLayoutIter *it = pango_layout_get_iter(l);
	do {
		PangoLayoutRun *run = pango_layout_iter_get_run_readonly(it);
		if (!run)
			continue;
		PangoRectangle log;
		pango_layout_iter_get_run_extents(it, NULL, &log);
		double base = (double)pango_layout_iter_get_baseline(it) / PANGO_SCALE;
		const PangoItem *item = run->item;
		double size;
		dl_face face = face_of(item->analysis.font, &size);
		/* the run's own text: an ellipsized run is the ellipsis */
		char *s;
		if (run->glyphs->num_glyphs > 0 && item->length > 0)
			s = g_strndup(text + item->offset, (gsize)item->length);
		else
			continue;
		dl_op *o = dl_text_op(pg);
		o->text = wh_xstrdup(s);
		g_free(s);
		o->face = face;
		o->size_pt = size;
		o->x = x + (double)log.x / PANGO_SCALE;
		o->y = y + base - (double)run->y_offset / PANGO_SCALE;
		o->color = f->color;
	} while (pango_layout_iter_next_run(it));
	pango_layout_iter_free(it);
	if (ext) {
		extent_of(l, h, ext);
		ext->clipped |= short_markup != NULL;
	}
	g_object_unref(l);
	free(short_markup);
}

char *dl_escape(const char *text)
{
	char *e = g_markup_escape_text(text ? text : "", -1);
	char *out = wh_xstrdup(e);
	g_free(e);
	return out;
}
