/*
 * exact.c - the band edges of Section 2 compared in exact decimal
 * arithmetic.
 *
 * An edge such as (3.63 - 1.62e-6 D) L or 10.04 + 2.22 Cb, computed in
 * binary floating point, lands a rounding step off the decimal the Guide
 * means, so a value exactly on the edge could get the worse rating.  Here
 * every number is taken as the decimal it was given as (the shortest
 * decimal of 15 significant digits that reads back as the same double:
 * a form's value as written, a simulated one at its printed precision,
 * the Guide's constants as printed), and edges and values are added,
 * multiplied and compared exactly, in 128-bit integers scaled by powers of
 * ten.
 *
 * Invariant of a dec: D1. |m| < 10^36 and 0 <= e <= CRIT_DEC_MAX_E; the
 * value is m / 10^e.
 */
#include "assess/assess.h"

#include <assert.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

__extension__ typedef __int128 i128;

typedef struct dec {
	i128 m;
	int e;
} dec;

#define DEC_MAX_E 36
#define DEC_LIMIT ((i128)1000000000000000000 * (i128)1000000000000000000) /* 1e36 */

static int dec_ok(dec a)
{
	return a.m < DEC_LIMIT && -a.m < DEC_LIMIT && a.e >= 0 && a.e <= DEC_MAX_E; /* D1 */
}

static i128 pow10_i(int n)
{
	i128 p = 1;
	while (n-- > 0)
		p *= 10;
	return p;
}

static dec norm(dec a)
{
	while (a.e > 0 && a.m % 10 == 0)
		a.m /= 10, a.e--;
	assert( dec_ok(a) );
	return a;
}

/* The decimal text s ("-1.62e-6", "349.8"). */
static dec dec_text(const char *s)
{
	dec a = {0, 0};
	int neg = *s == '-';
	if (*s == '-' || *s == '+')
		s++;
	int frac = -1;
	for (; *s && *s != 'e' && *s != 'E'; s++) {
		if (*s == '.') {
			frac = 0;
			continue;
		}
		a.m = 10 * a.m + (*s - '0');
		if (frac >= 0)
			frac++;
	}
	a.e = frac > 0 ? frac : 0;
	if (*s == 'e' || *s == 'E') {
		int x = atoi(s + 1);
		if (x > 0) {
			int down = x < a.e ? x : a.e;
			a.e -= down;
			a.m *= pow10_i(x - down);
		} else {
			a.e -= x;
		}
	}
	if (neg)
		a.m = -a.m;
	return norm(a);
}

/* x as the decimal it was given as (finite x only). */
static dec dec_of(double x)
{
	assert(isfinite(x));
	char b[40];
	snprintf(b, sizeof b, "%.15g", x);
	return dec_text(b);
}

/* a and b scaled to one exponent. */
static void align(dec *a, dec *b)
{
	if (a->e < b->e)
		a->m *= pow10_i(b->e - a->e), a->e = b->e;
	else if (b->e < a->e)
		b->m *= pow10_i(a->e - b->e), b->e = a->e;
	assert( dec_ok(*a) && dec_ok(*b) );
}

static dec add(dec a, dec b)
{
	align(&a, &b);
	return norm((dec){a.m + b.m, a.e});
}

static dec mul(dec a, dec b)
{
	return norm((dec){a.m * b.m, a.e + b.e});
}

static int cmp(dec a, dec b)
{
	align(&a, &b);
	return (a.m > b.m) - (a.m < b.m);
}

/* The nearest double of a (through its decimal text). */
static double dec_double(dec a)
{
	char buf[80], digits[48];
	i128 m = a.m < 0 ? -a.m : a.m;
	int n = 0;
	do
		digits[n++] = (char)('0' + (int)(m % 10)), m /= 10;
	while (m);
	while (n <= a.e)
		digits[n++] = '0';
	int k = 0;
	if (a.m < 0)
		buf[k++] = '-';
	for (int i = n - 1; i >= 0; i--) {
		buf[k++] = digits[i];
		if (i == a.e && a.e > 0)
			buf[k++] = '.';
	}
	buf[k] = 0;
	return strtod(buf, NULL);
}

/* The comparison of x with (a + b y) l, exactly: -1, 0, 1; x and the
 * edge must be finite. */
static int against(double x, const char *a, const char *b, double y, double l)
{
	dec edge = mul(add(dec_text(a), mul(dec_text(b), dec_of(y))), dec_of(l));
	return cmp(dec_of(x), edge);
}

int crit_exact_lt(double x, const char *a, const char *b, double y, double l)
{
	if (isnan(x) || isnan(y) || isnan(l))
		return 0;
	if (isinf(x))
		return x < 0;
	return against(x, a, b, y, l) < 0;
}

int crit_exact_le(double x, const char *a, const char *b, double y, double l)
{
	if (isnan(x) || isnan(y) || isnan(l))
		return 0;
	if (isinf(x))
		return x < 0;
	return against(x, a, b, y, l) <= 0;
}

int crit_exact_lt_x(double x, double y)
{
	if (isnan(x) || isnan(y))
		return 0;
	if (isinf(x) || isinf(y))
		return x < y;
	return cmp(dec_of(x), dec_of(y)) < 0;
}

double crit_exact_mean(double a, double b)
{
	if (!isfinite(a) || !isfinite(b))
		return 0.5 * (a + b); /* NAN or INFINITY stays so */
	dec s = add(dec_of(a), dec_of(b));
	s = norm((dec){s.m * 5, s.e + 1}); /* / 2 */
	return dec_double(s);
}
