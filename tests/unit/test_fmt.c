/*
 * test_fmt.c - wh_fmt_fixed() (core/core.c) against its reference,
 * wh_parse_fixed() against strtod(),
 * snprintf("%.*f") in the C locale with the sign of an all-zero result
 * dropped, and the CSV writer's rows (measure/csv.c) against rows made
 * with that reference.
 *
 * The values are the ones a fixed-point formatter gets wrong: exact ties
 * (odd multiples of 2^-(d+1), which are halfway at d decimals: 0.125 with
 * 2, 2.5 with 0), their neighbours one and two ulps away, the doubles
 * nearest to the decimal rounding boundaries (N + 0.5) / 10^d and theirs,
 * short decimals, random bit patterns over the fast path's range and over
 * every double, subnormals, and the edges of the fast path (2^63, 10^19,
 * 19 and 20 decimals), which must give the same text on either side.
 *
 * About two million cases, deterministic (a fixed seed).  For a longer
 * run: WH_FMT_CASES=200000000 WH_FMT_SEED=7 build/tests/unit/test_fmt.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "measure/measure.h"

/* ---- the reference ----------------------------------------------------- */

/* snprintf's text, "-0.00" as "0.00": what wh_fmt_fixed() promises. */
static void ref(char *out, size_t n, double x, int dec)
{
	snprintf(out, n, "%.*f", dec < 0 ? 0 : dec, x);
	if (out[0] != '-')
		return;
	for (const char *p = out + 1; *p; p++)
		if (*p != '0' && *p != '.')
			return;
	memmove(out, out + 1, strlen(out));
}

static long failures;

/* One value at one precision, both ways; the first few differences shown. */
static void check(double x, int dec)
{
	char want[512], got[512];
	ref(want, sizeof want, x, dec);
	memset(got, 'X', sizeof got);
	size_t len = wh_fmt_fixed(got, sizeof got, x, dec);
	if (strcmp(want, got) == 0 && len == strlen(want))
		return;
	if (failures++ < 10)
		print_error("%a with %d decimals: want \"%s\", got \"%s\" (%zu)\n",
			    x, dec, want, got, len);
}

/* ---- a generator (splitmix64: small, fixed, the same everywhere) ------- */

static uint64_t rng_state;

static uint64_t rnd(void)
{
	uint64_t z = (rng_state += 0x9e3779b97f4a7c15ULL);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
	return z ^ (z >> 31);
}

/* 0 .. n-1 */
static int rnd_int(int n) { return (int)(rnd() % (uint64_t)n); }

static double from_bits(uint64_t b)
{
	double x;
	memcpy(&x, &b, sizeof x);
	return x;
}

static double rnd_sign(double x) { return rnd() & 1 ? -x : x; }

/* x and its neighbours up to k ulps either way, at dec decimals. */
static void around(double x, int k, int dec)
{
	double lo = x, hi = x;
	check(x, dec);
	for (int i = 0; i < k; i++) {
		lo = nextafter(lo, -INFINITY);
		hi = nextafter(hi, INFINITY);
		check(lo, dec);
		check(hi, dec);
	}
}

/* ---- the cases --------------------------------------------------------- */

static const double pow10tab[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7,
	1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19,
	1e20, 1e21, 1e22};

/* One random case of each kind: 15 checks. */
static void one_round(void)
{
	int dec = rnd_int(21);
	/* an odd multiple of 2^-j: a tie at j - 1 decimals, a quarter, ... */
	uint64_t odd = (rnd() >> (11 + rnd_int(53))) | 1;
	int j = rnd_int(70);
	double tie = rnd_sign(ldexp((double)odd, -j));
	check(tie, j > 0 && j <= 20 ? j - 1 : dec);
	around(tie, 1, dec);
	/* the double nearest a rounding boundary (N + 1/2) / 10^d */
	int d = rnd_int(20);
	double N = (double)(rnd() >> rnd_int(64));
	double edge = rnd_sign((N + 0.5) / pow10tab[d]);
	around(edge, 2, d);
	/* a short decimal: what the program prints */
	double dec_val = rnd_sign((double)(rnd() >> rnd_int(64)) /
				  pow10tab[rnd_int(23)]);
	check(dec_val, rnd_int(21));
	/* a random double in the fast path's range (2^-80 .. 2^64) */
	uint64_t b = (rnd() & 0x800fffffffffffffULL) |
		     (uint64_t)(1023 - 80 + rnd_int(145)) << 52;
	check(from_bits(b), dec);
	/* any bit pattern at all: subnormals, huge values, NaN, infinities
	 * (one round in eight: printf is slow on 300-digit numbers) */
	if ((rnd() & 7) == 0)
		check(from_bits(rnd()), rnd_int(25) - 2);
	else
		check(from_bits(rnd() & 0xc3ffffffffffffffULL), rnd_int(25) - 2);
	/* a subnormal */
	check(from_bits(rnd() & 0x800fffffffffffffULL), rnd_int(21));
}

static void test_edges(void **state)
{
	static const double xs[] = {
		0.0, 1.0, 0.5, 1.5, 2.5, 3.5, 0.125, 0.375, 0.0625, 1e-7,
		-1e-7, 5e-8, 4.9999999999999998e-8, 1e15, -1e15, 1e15 + 0.5,
		9007199254740992.0, 9007199254740993.0, 4503599627370495.5,
		0.1, 0.2, 0.3, 0.7, 2.675, 1.005, 1.0005, 999.9995, 0.9999999,
		9.5, 99.5, 123456789.125, 9223372036854775807.0,
		9223372036854775808.0, 9223372036854774784.0,
		18446744073709551616.0, 1e19, 1e20, 1e22, 1e300, DBL_MAX,
		DBL_MIN, DBL_TRUE_MIN, 2.2250738585072009e-308, DBL_EPSILON,
		3.14159265358979312, 2.71828182845904509, 179.99995, 359.99995, 0.00005, 0.0000005,
		0.00000005, 0.000000005, 1e-19, 5e-20, 5e-21, 5.000000000000001e-20};
	failures = 0;
	for (size_t i = 0; i < sizeof xs / sizeof xs[0]; i++)
		for (int dec = -2; dec <= 24; dec++) {
			around(xs[i], 3, dec);
			around(-xs[i], 3, dec);
		}
	for (int dec = -1; dec <= 21; dec++) {
		check(-0.0, dec);
		check(NAN, dec);
		check(-NAN, dec);
		check(INFINITY, dec);
		check(-INFINITY, dec);
	}
	/* every tie odd / 2^(d+1) with a small odd numerator, both signs */
	for (int d = 0; d <= 20; d++)
		for (int odd = 1; odd < 2000; odd += 2) {
			check(ldexp(odd, -(d + 1)), d);
			check(-ldexp(odd, -(d + 1)), d);
		}
	/* around every power of two in the fast path and past it */
	for (int e = -80; e <= 70; e++)
		for (int dec = 0; dec <= 20; dec++)
			around(ldexp(1.0, e), 2, dec);
	assert_int_equal(failures, 0);
}

static void test_random(void **state)
{
	const char *cases = getenv("WH_FMT_CASES");
	const char *seed = getenv("WH_FMT_SEED");
	long n = cases ? atol(cases) : 2000000;
	failures = 0;
	rng_state = seed ? strtoull(seed, NULL, 10) : 20261217;
	for (long i = 0; i < n; i += 15)
		one_round();
	assert_int_equal(failures, 0);
}

/* wh_parse_fixed(s) is strtod(s), bit for bit (the sign of zero too). */
static void parse_is_strtod(const char *s)
{
	double a = wh_parse_fixed(s, strlen(s)), b = strtod(s, NULL);
	if (memcmp(&a, &b, sizeof a)) {
		if (failures++ < 10)
			print_error("wh_parse_fixed(\"%s\") = %.17g, strtod %.17g\n",
				    s, a, b);
	}
}

/* The decimals a CSV holds (wh_fmt_fixed's text of random doubles at
 * 0 to 19 decimals), random digit strings of 1 to 24 digits on each side
 * of the point (past the fast path's 19 digits, 2^53 and 10^22), leading
 * zeros, negative zeros, and the fast path's edges. */
static void test_parse(void **state)
{
	failures = 0;
	rng_state = 20261218;
	static const char *const edges[] = {
		"0", "-0", "0.0", "-0.000", "9007199254740992", "9007199254740993",
		"-9007199254740993", "0.9007199254740993", "1.0000000000000000000001",
		"1234567890123456789", "12345678901234567890", "0.0000000000000000000001",
		"0.00000000000000000000001", "000000000000000000000000123.5",
		"4.35", "0.1", "0.3", "123456.789", "179769313486231570.5",
	};
	for (size_t i = 0; i < sizeof edges / sizeof edges[0]; i++)
		parse_is_strtod(edges[i]);
	char s[96];
	for (long i = 0; i < 500000; i++) {
		uint64_t r = rnd();
		double x = ldexp((double)(r >> 11), (int)(rnd() % 60) - 60 + 20);
		if (r & 1)
			x = -x;
		wh_fmt_fixed(s, sizeof s, x, (int)(rnd() % 20));
		parse_is_strtod(s);
		/* a random digit string */
		int ni = 1 + (int)(rnd() % 24), nf = (int)(rnd() % 25), k = 0;
		if (rnd() & 1)
			s[k++] = '-';
		for (int j = 0; j < ni; j++)
			s[k++] = (char)('0' + rnd() % 10);
		if (nf) {
			s[k++] = '.';
			for (int j = 0; j < nf; j++)
				s[k++] = (char)('0' + rnd() % 10);
		}
		s[k] = 0;
		parse_is_strtod(s);
	}
	assert_int_equal(failures, 0);
}

/* The text is cut to n - 1 bytes, always terminated, its length returned. */
static void test_cut(void **state)
{
	char full[64], s[64];
	static const double xs[] = {1234.5, -0.006, -12.5, 0.0, 1e300, -1e300};
	for (size_t i = 0; i < sizeof xs / sizeof xs[0]; i++)
		for (int dec = 0; dec <= 3; dec++) {
			ref(full, sizeof full, xs[i], dec);
			for (size_t n = 1; n <= 12; n++) {
				memset(s, 'X', sizeof s);
				size_t len = wh_fmt_fixed(s, n, xs[i], dec);
				assert_int_equal(len, strlen(s));
				assert_true(len <= n - 1);
				assert_memory_equal(s, full, len);
				assert_int_equal(len, strlen(full) < n - 1 ?
						 strlen(full) : n - 1);
			}
		}
	s[0] = 'X';
	assert_int_equal(wh_fmt_fixed(s, 0, 1.0, 2), 0);
	assert_int_equal(s[0], 'X'); /* n == 0: nothing written */
}

/* ---- the CSV writer ---------------------------------------------------- */

/*
 * Rows that are hard to print: ties at each column's decimals, negative
 * zeros and values that round to zero from below, numbers near the
 * boundaries.  The writer's rows must be the reference's, byte for byte.
 */
static void test_csv_rows(void **state)
{
	static const int dec[14] = {3, 3, 3, 4, 5, 5, 7, 4, 3, 4, 3, 3, 3, 3};
	meas_traj t;
	meas_traj_init(&t, "turning_starboard");
	rng_state = 42;
	double psi = 0.0;
	for (int i = 0; i < 3000; i++) {
		double pick[8];
		for (int k = 0; k < 8; k++) {
			int d = dec[k + 1]; /* x_m .. rpm */
			switch (rnd_int(5)) {
			case 0: /* a tie */
				pick[k] = ldexp((double)(rnd() >> 40 | 1), -(d + 1));
				break;
			case 1: /* rounds to "0.000" from below */
				pick[k] = -ldexp((double)(rnd() >> 40), -70);
				break;
			case 2: /* next to a rounding boundary */
				pick[k] = nextafter(((double)(rnd() >> 44) + 0.5) /
						    pow10tab[d], rnd() & 1 ? 1e9 : -1e9);
				break;
			case 3:
				pick[k] = -0.0;
				break;
			default:
				pick[k] = ((double)(rnd() >> 20) - 0x1p43) /
					  0x1p32;
			}
		}
		psi += fmod(pick[2], 3.0); /* T2: continuous */
		meas_sample s = {0.125 * i, pick[0], pick[1], psi, pick[3],
				 pick[4], pick[5], pick[6], pick[7]};
		meas_traj_push(&t, &s);
	}
	meas_traj_add_execute(&t, 10);
	char *csv = meas_csv_write(&t, "Ship", "full load", "turning_starboard",
				   160.5, -170.25);
	const char *rows = strstr(csv, "\nt_s,");
	assert_non_null(rows);
	rows = strchr(rows + 1, '\n') + 1;

	wh_buf want = {0};
	double *xb = calloc((size_t)t.n * 4, sizeof *xb);
	assert_non_null(xb);
	double *yb = xb + t.n, *xs = yb + t.n, *ys = xs + t.n;
	meas_point_track(&t, 160.5, xb, yb);
	meas_point_track(&t, -170.25, xs, ys);
	for (int i = 0; i < t.n; i++) {
		const meas_sample *s = &t.s[i];
		double row[14] = {s->t_s, s->x_m, s->y_m, wh_rad2deg(s->psi_rad),
				  s->u_mps, s->v_mps, s->r_rad_s,
				  wh_rad2deg(s->helm_rad), s->rpm,
				  wh_mps2kn(hypot(s->u_mps, s->v_mps)), xb[i],
				  yb[i], xs[i], ys[i]};
		for (int k = 0; k < 14; k++) {
			char f[512];
			ref(f, sizeof f, row[k], dec[k]);
			wh_buf_printf(&want, "%s%c", f, k == 13 ? '\n' : ',');
		}
	}
	assert_int_equal(strlen(rows), want.len);
	assert_memory_equal(rows, want.data, want.len);
	free(xb);
	wh_buf_free(&want);
	free(csv);
	meas_traj_free(&t);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_edges),
		cmocka_unit_test(test_random),
		cmocka_unit_test(test_cut),
		cmocka_unit_test(test_parse),
		cmocka_unit_test(test_csv_rows),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
