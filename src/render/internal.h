/*
 * internal.h - shared inside render/ only: the font map and the Pango
 * settings that layout (text.c) and drawing (cairo.c) must agree on.
 */
#ifndef DL_INTERNAL_H
#define DL_INTERNAL_H

#include <pango/pangocairo.h>

#include "render/render.h"

/* The calling thread's font map: its own between dl_fonts_thread_begin()
 * and _end() (a rendering thread of files.c), else the program's. */
PangoFontMap *dl_text_fontmap(void);
void dl_fonts_thread_begin(void);
void dl_fonts_thread_end(void);
/* 72 units per inch, hinting and hint metrics off, grey antialias. */
void dl_text_setup_context(PangoContext *ctx);
PangoFontDescription *dl_text_font(dl_face face, double size_pt);
/* Kerning and ligatures off (the haru backend cannot shape). */
void dl_text_no_kerning(PangoLayout *l);
/* dl_png_encode with what the caller knows: grey 1 when every pixel is
 * grey by construction (rgb24 only; no scan then), else -1 (scanned). */
int dl_png_encode_grey(const unsigned char *px, int w, int h, int stride,
		       int rgb24, int grey, double dpi, unsigned char **out,
		       size_t *n, wh_diag *diag);
/* An image operation's PNG bytes as cairo reads them (cairo.c; an error
 * surface when they are not a PNG it can read; caller destroys). */
cairo_surface_t *dl_png_decode(const unsigned char *png, size_t n);
/* A new text operation on the page (text.c fills it). */
dl_op *dl_text_op(dl_page *pg);

#endif
