/*
 * png.c - a rendered page as a PNG, encoded for documents by libspng.
 *
 * A page is black, grey and a few colours on white, and is written once:
 * the encoder is set for speed, not the last byte.  No row is filtered
 * (no per-row search among the five filters) and zlib deflates at level 3,
 * the best of its fast levels; the table below gives the measurements.
 * When every pixel is grey (R == G == B) the PNG is 8-bit greyscale, a
 * third of the RGB data; otherwise 8-bit RGB.  There is never an alpha
 * channel: the pixels come opaque (cairo's RGB24) or are checked to be so.
 * The resolution goes in a pHYs chunk through the encoder.  The same
 * pixels give the same bytes.
 */
#include "render/render.h"
#include "render/internal.h"

#include <math.h>
#include <spng.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/*
 * The encoding alone of the sample's A2 poster at 150 dpi (3508 x 2481
 * pixels, all grey), in callgrind instructions, and its size:
 *
 *   cairo_surface_write_to_png_stream (libpng: RGB, adaptive filter,
 *   level 6)                                         3961 M   857 kB
 *   grey, all five filters tried per row, level 1    2038 M   495 kB
 *   grey, UP, level 1 / 2 / 3 / 6          508 / 510 / 519 / 865 M
 *                                          499 / 491 / 483 / 418 kB
 *   grey, SUB, level 1                               509 M    522 kB
 *   grey, UP, level 1, Z_RLE                         511 M    600 kB
 *   grey, none, level 1 / 2 / 3            298 / 299 / 310 M
 *                                          478 / 462 / 450 kB
 *   grey, none, level 1, Z_RLE / Z_HUFFMAN_ONLY    312 / 806 M
 *                                          620 / 1617 kB
 *   RGB, UP, level 1                                 1428 M   916 kB
 *   dl_png_encode as set here (the grey scan, rows converted, none,
 *   level 3)                                          341 M   450 kB
 *
 * Black-on-white antialiased lines and text deflate best unfiltered: the
 * white runs are matched as they are, and filtering costs a pass.
 */
#define PNG_FILTER SPNG_FILTER_CHOICE_NONE
#define PNG_LEVEL 3
#define PNG_STRATEGY 0 /* Z_DEFAULT_STRATEGY */

static uint32_t px_at(const unsigned char *row, int x)
{
	uint32_t v;
	memcpy(&v, row + 4 * (size_t)x, 4);
	return v;
}

/* 1 when every pixel is grey, 0 when some is coloured; -1 when some is
 * not opaque (only looked at when rgb24 is 0).  Two pixels at a time:
 * v ^ v >> 8 has B ^ G and G ^ R in the two low bytes of each half. */
static int page_kind(const unsigned char *px, int w, int h, int stride,
		     int rgb24)
{
	const uint64_t colour = 0x0000ffff0000ffffu;
	uint64_t diff = 0, alpha = ~(uint64_t)0;
	for (int y = 0; y < h; y++) {
		const unsigned char *row = px + (size_t)y * (size_t)stride;
		int x = 0;
		for (; x + 2 <= w; x += 2) {
			uint64_t v;
			memcpy(&v, row + 4 * (size_t)x, 8);
			diff |= v ^ v >> 8;
			alpha &= v;
		}
		if (x < w) {
			uint32_t v = px_at(row, x);
			diff |= v ^ v >> 8;
			alpha &= (uint64_t)v | 0xffffffff00000000u;
		}
		if (rgb24 && diff & colour)
			return 0; /* the rest need not be looked at */
	}
	if (!rgb24 && (alpha & 0xff000000ff000000u) != 0xff000000ff000000u)
		return -1;
	return !(diff & colour);
}

/* A row's grey values: one byte of each pixel (all three are equal), the
 * blue one, first in memory on a little-endian host.  A strided copy that
 * GCC vectorises when asked (about 1 instruction a pixel, not 5). */
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
#define BLUE_BYTE 3
#else
#define BLUE_BYTE 0
#endif
#if defined(__GNUC__) && !defined(__clang__)
__attribute__((optimize("tree-vectorize")))
#endif
static void grey_row(const unsigned char *restrict row, int w,
		     unsigned char *restrict line)
{
	for (int x = 0; x < w; x++)
		line[x] = row[4 * (size_t)x + BLUE_BYTE];
}

int dl_png_encode(const unsigned char *px, int w, int h, int stride,
		  int rgb24, double dpi, unsigned char **out, size_t *n,
		  wh_diag *diag)
{
	return dl_png_encode_grey(px, w, h, stride, rgb24, -1, dpi, out, n, diag);
}

int dl_png_encode_grey(const unsigned char *px, int w, int h, int stride,
		       int rgb24, int grey, double dpi, unsigned char **out,
		       size_t *n, wh_diag *diag)
{
	*out = NULL;
	*n = 0;
	double ppm = dpi / 0.0254; /* PNG: pixels per metre, an integer */
	if (w < 1 || h < 1 || stride < 4 * w || !(ppm >= 1 && ppm <= 2147483647.0)) {
		wh_diag_error(diag, NULL, 0, 0, "cannot make the PNG of %d x %d "
			      "pixels at %g dpi", w, h, dpi);
		return -1;
	}
	if (grey != 1 || !rgb24)
		grey = page_kind(px, w, h, stride, rgb24);
	if (grey < 0) {
		/* the pages are painted white first; a transparent pixel
		 * would need un-premultiplying and an alpha channel */
		wh_diag_error(diag, NULL, 0, 0, "cannot make the PNG: the page "
			      "is not opaque");
		return -1;
	}
	size_t bpp = grey ? 1 : 3, len = bpp * (size_t)w;
	unsigned char *line = malloc(len);
	spng_ctx *ctx = spng_ctx_new(SPNG_CTX_ENCODER);
	struct spng_ihdr ihdr = {
		.width = (uint32_t)w,
		.height = (uint32_t)h,
		.bit_depth = 8,
		.color_type = grey ? SPNG_COLOR_TYPE_GRAYSCALE : SPNG_COLOR_TYPE_TRUECOLOR,
	};
	struct spng_phys phys = {
		.ppu_x = (uint32_t)lround(ppm),
		.ppu_y = (uint32_t)lround(ppm),
		.unit_specifier = 1, /* the metre */
	};
	int err = !line || !ctx ? SPNG_EMEM : 0;
	if (!err)
		err = spng_set_option(ctx, SPNG_ENCODE_TO_BUFFER, 1);
	if (!err)
		err = spng_set_option(ctx, SPNG_FILTER_CHOICE, PNG_FILTER);
	if (!err)
		err = spng_set_option(ctx, SPNG_IMG_COMPRESSION_LEVEL, PNG_LEVEL);
	if (!err)
		err = spng_set_option(ctx, SPNG_IMG_COMPRESSION_STRATEGY, PNG_STRATEGY);
	if (!err)
		err = spng_set_ihdr(ctx, &ihdr);
	if (!err)
		err = spng_set_phys(ctx, &phys);
	if (!err)
		err = spng_encode_image(ctx, NULL, 0, SPNG_FMT_PNG,
					SPNG_ENCODE_PROGRESSIVE | SPNG_ENCODE_FINALIZE);
	/* row by row, so that only one converted row is held */
	for (int y = 0; y < h && !err; y++) {
		const unsigned char *row = px + (size_t)y * (size_t)stride;
		if (grey)
			grey_row(row, w, line);
		else
			for (int x = 0; x < w; x++) {
				uint32_t v = px_at(row, x);
				line[3 * x] = (unsigned char)(v >> 16);
				line[3 * x + 1] = (unsigned char)(v >> 8);
				line[3 * x + 2] = (unsigned char)v;
			}
		err = spng_encode_row(ctx, line, len);
		if (err == SPNG_EOI)
			err = y == h - 1 ? 0 : SPNG_EOI;
	}
	if (!err) {
		*out = spng_get_png_buffer(ctx, n, &err);
		if (!*out && !err)
			err = SPNG_EMEM;
	}
	spng_ctx_free(ctx);
	free(line);
	if (err) {
		wh_diag_error(diag, NULL, 0, 0, "cannot make the PNG: %s",
			      spng_strerror(err));
		free(*out);
		*out = NULL;
		*n = 0;
		return -1;
	}
	return 0;
}
