/*
 * files.c - a document as the files of an output set: which backend
 * renders which format, and how pages are split into files.
 */
#include "render/render.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int dl_parse_formats(const char *s, int *out)
{
	*out = 0;
	char buf[64];
	if (strlen(s) >= sizeof buf)
		return -1;
	snprintf(buf, sizeof buf, "%s", s);
	char *save = NULL;
	for (char *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
		if (!strcmp(tok, "png"))
			*out |= DL_PNG;
		else if (!strcmp(tok, "pdf"))
			*out |= DL_PDF;
		else if (!strcmp(tok, "svg"))
			*out |= DL_SVG;
		else
			return -1;
	}
	return *out ? 0 : -1;
}

int dl_render_files(const dl_doc *doc, const char *dir, const char *base,
		    int formats, double dpi, wh_out *o, wh_diag *d)
{
	static const struct {
		int f;
		const char *ext;
	} kinds[] = {{DL_PNG, "png"}, {DL_PDF, "pdf"}, {DL_SVG, "svg"}};
	for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
		if (!(formats & kinds[k].f))
			continue;
		int pages = kinds[k].f == DL_PDF ? 1 : doc->n_pages;
		for (int pg = 0; pg < pages; pg++) {
			unsigned char *bytes;
			size_t n;
			dl_doc one = *doc; /* page pg alone, for the SVG */
			one.pages = doc->pages + pg;
			one.n_pages = 1;
			int rc = kinds[k].f == DL_PNG
					 ? dl_render_png(doc, pg, dpi, &bytes, &n, d)
				 : kinds[k].f == DL_SVG
					 ? dl_render_vector(&one, DL_SVG, &bytes, &n, d)
					 : dl_render_vector(doc, DL_PDF, &bytes, &n, d);
			if (rc < 0)
				return -1;
			char path[4096];
			if (pages > 1)
				snprintf(path, sizeof path, "%s/%s-%d.%s", dir, base, pg + 1,
					 kinds[k].ext);
			else
				snprintf(path, sizeof path, "%s/%s.%s", dir, base, kinds[k].ext);
			rc = wh_out_add(o, path, base, bytes, n, d);
			free(bytes);
			if (rc < 0)
				return -1;
		}
	}
	return 0;
}
