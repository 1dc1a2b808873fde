/*
 * edit.h - text edits for the loader tests (test_yaml.c, test_form.c).
 *
 * Those tests write a small valid text, then change it one edit at a time
 * and check what the loader says.  Include after <cmocka.h>: a failed edit
 * fails the test.
 */
#ifndef WH_TEST_EDIT_H
#define WH_TEST_EDIT_H

#include <stdlib.h>
#include <string.h>

#include "core/core.h"

/* The messages in d, "" when there are none. */
static inline const char *text_of(const wh_diag *d)
{
	return d->text ? d->text : "";
}

/* A malloc'd copy of text with the first `from` replaced by `to` ("" as
 * `from` appends `to`). */
static inline char *replaced(const char *text, const char *from,
			     const char *to)
{
	const char *at = *from ? strstr(text, from) : text + strlen(text);
	if (!at) {
		print_error("edit: '%s' is not in the text\n", from);
		fail();
	}
	size_t head = (size_t)(at - text), fl = strlen(from), tl = strlen(to);
	char *s = malloc(strlen(text) + tl + 1);
	assert_non_null(s);
	memcpy(s, text, head);
	memcpy(s + head, to, tl);
	strcpy(s + head + tl, at + fl);
	return s;
}

#endif
