/*
 * guide.h - the ABS Guide's published results the tests hold us to, in
 * one place (include after <cmocka.h>).
 */
#ifndef WH_TEST_GUIDE_H
#define WH_TEST_GUIDE_H

#include <string.h>

#include "assess/assess.h"

/* Appendix 1 Table 11: the sample's ratings and notation. */
static inline void assert_table11(const crit_result *r)
{
	assert_int_equal(r->rtd, 3);
	assert_int_equal(r->rta10, 2);
	assert_int_equal(r->rta20, 3);
	assert_true(r->rta == 2.5);
	assert_int_equal(r->rti, 5);
	assert_int_equal(r->rts, 5);
	assert_true(r->overall == 3.875);
	assert_string_equal(r->notation, "MAN-A");
}

#endif
