/*
 * fuzz_template.c - a document template (wheelhouse-template(5)), read
 * as a poster's and as a pilot card's, from a file in a folder that holds
 * the bundled templates too, so that `inherit: poster.yaml` finds its
 * base.  A template that loads also gets its page size (doc_template_page)
 * and the frame of every part on it.
 */
#include "fuzz.h"

#include "docs/docs.h"

static void one(const char *path, const char *kind,
		const doc_block_spec *specs, int max_pages)
{
	wh_diag d;
	wh_diag_init(&d);
	doc_template *t = doc_template_load(path, kind, specs, max_pages, &d);
	double w, h, scale, r[4];
	if (t && doc_template_page(t, &w, &h, &scale, &d) == 0)
		for (int i = 0; i < t->n_parts; i++)
			doc_part_rect(t, &t->parts[i], w, h, scale, r);
	doc_template_free(t);
	wh_diag_free(&d);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const char *path = fuzz_file("input.yaml", data, size);
	one(path, "poster", doc_poster_blocks, 1);
	one(path, "pilot_card", doc_card_blocks, 2);
	return 0;
}
