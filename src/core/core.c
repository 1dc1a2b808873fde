/*
 * core.c - diagnostics, units, atomic file output and small maths.
 *
 * This file is the floor every other module stands on.  It collects
 * messages (wh_diag) so that loaders and solvers never print, turns the
 * quantities a naval architect writes ("15 kn", "7 min", "8.0 m2") into SI,
 * and reads whole files.  (The output set, written all or nothing, is
 * outset.c.)  It knows nothing about ships.
 *
 * Message layout.  A collected message is one line of wh_diag.text:
 *
 *     [file:][line:[col:]] [warning: ]message\n
 *
 * Positions that are 0 are left out, and so is the file when it is NULL.
 * Warnings carry their "warning: " marker after the position, inside the
 * stored text, so the text reads the same in a test as on a terminal and
 * wh_diag_print() only has to put "wheelhouse: " in front of each line:
 *
 *     wheelhouse: samples/x.yaml:12:5: rudder.area must be > 0 (got -3)
 *     wheelhouse: samples/x.yaml:21:3: warning: particulars.displacement ...
 *
 * Numbers are read and written in the C locale.  wheelhouse never calls
 * setlocale(), so strtod() and printf() already use "C"; should a library
 * switch LC_NUMERIC anyway, the number routines here notice a decimal point
 * other than '.' and switch the calling thread to the C locale (uselocale)
 * for the one conversion.  wh_fmt_fixed() makes the digits of nearly every
 * number itself, with '.' whatever the locale, and asks printf (so the
 * locale) only for the rare rest ("fixed-point numbers" below).
 *
 * Invariants:
 *   C1. wh_diag.text and wh_buf.data, once allocated, are NUL-terminated and
 *       len < cap.
 */
#define _XOPEN_SOURCE 700 /* realpath */
#include "core/core.h"

#include <assert.h>
#include <errno.h>
#include <limits.h>
#include <fcntl.h>
#include <locale.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

/* ---- memory ------------------------------------------------------------ */

void *wh_xmalloc(size_t n)
{
	void *p = malloc(n ? n : 1);
	if (!p)
		wh_die(WH_EXIT_SOFTWARE, "out of memory (%zu bytes)", n);
	return p;
}

void *wh_xcalloc(size_t n, size_t size)
{
	void *p = calloc(n ? n : 1, size ? size : 1);
	if (!p)
		wh_die(WH_EXIT_SOFTWARE, "out of memory (%zu x %zu bytes)", n,
		       size);
	return p;
}

void *wh_xrealloc(void *p, size_t n)
{
	void *q = realloc(p, n ? n : 1);
	if (!q)
		wh_die(WH_EXIT_SOFTWARE, "out of memory (%zu bytes)", n);
	return q;
}

char *wh_xstrdup(const char *s)
{
	size_t n = strlen(s) + 1;
	return memcpy(wh_xmalloc(n), s, n);
}

void *wh_xmemdup(const void *p, size_t n)
{
	return memcpy(wh_xmalloc(n), p, n);
}

/* ---- growable text ----------------------------------------------------- */

/* Make room for `more` bytes plus the terminating NUL (C1). */
static void grow(char **data, size_t len, size_t *cap, size_t more)
{
	size_t need = len + more + 1;
	if (need <= *cap)
		return;
	size_t c = *cap ? *cap : 128;
	while (c < need)
		c *= 2;
	*data = wh_xrealloc(*data, c);
	*cap = c;
}

/* Append printf output to a (data, len, cap) string. */
static void vappend(char **data, size_t *len, size_t *cap, const char *fmt,
		    va_list ap)
{
	va_list aq;
	va_copy(aq, ap);
	int n = vsnprintf(NULL, 0, fmt, aq);
	va_end(aq);
	if (n < 0)
		wh_die(WH_EXIT_SOFTWARE, "bad format string '%s'", fmt);
	grow(data, *len, cap, (size_t)n);
	vsnprintf(*data + *len, (size_t)n + 1, fmt, ap);
	*len += (size_t)n;
}

static void append(char **data, size_t *len, size_t *cap, const char *fmt,
		   ...) __attribute__((format(printf, 4, 5)));
static void append(char **data, size_t *len, size_t *cap, const char *fmt,
		   ...)
{
	va_list ap;
	va_start(ap, fmt);
	vappend(data, len, cap, fmt, ap);
	va_end(ap);
}

void wh_buf_printf(wh_buf *b, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vappend(&b->data, &b->len, &b->cap, fmt, ap);
	va_end(ap);
}

void wh_buf_add(wh_buf *b, const char *s, size_t n)
{
	grow(&b->data, b->len, &b->cap, n);
	memcpy(b->data + b->len, s, n);
	b->len += n;
	b->data[b->len] = '\0';
}

void wh_buf_free(wh_buf *b)
{
	free(b->data);
	b->data = NULL;
	b->len = b->cap = 0;
}

/* ---- diagnostics ------------------------------------------------------- */

void wh_diag_init(wh_diag *d)
{
	memset(d, 0, sizeof *d);
}

void wh_diag_free(wh_diag *d)
{
	free(d->text);
	wh_diag_init(d);
}

/* Append one message; see the layout at the top of the file. */
static void diag_add(wh_diag *d, const char *file, int line, int col,
		     int warning, const char *fmt, va_list ap)
{
	if (!d) { /* no collector: say it now rather than lose it */
		fprintf(stderr, "wheelhouse: %s", warning ? "warning: " : "");
		vfprintf(stderr, fmt, ap);
		fputc('\n', stderr);
		return;
	}
	int said = d->errors + d->warnings;
	if (warning)
		d->warnings++;
	else
		d->errors++;
	if (said == WH_DIAG_MAX) /* a hostile file: counted, no longer said */
		append(&d->text, &d->len, &d->cap, "more than %d problems: "
		       "only the first %d are shown\n", WH_DIAG_MAX,
		       WH_DIAG_MAX);
	if (said >= WH_DIAG_MAX)
		return;
	if (file)
		append(&d->text, &d->len, &d->cap, "%s:", file);
	if (line > 0)
		append(&d->text, &d->len, &d->cap, "%d:", line);
	if (line > 0 && col > 0)
		append(&d->text, &d->len, &d->cap, "%d:", col);
	if (file || line > 0)
		append(&d->text, &d->len, &d->cap, " ");
	if (warning)
		append(&d->text, &d->len, &d->cap, "warning: ");
	vappend(&d->text, &d->len, &d->cap, fmt, ap);
	append(&d->text, &d->len, &d->cap, "\n");
}

void wh_diag_error(wh_diag *d, const char *file, int line, int col,
		   const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	diag_add(d, file, line, col, 0, fmt, ap);
	va_end(ap);
}

void wh_diag_warn(wh_diag *d, const char *file, int line, int col,
		  const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	diag_add(d, file, line, col, 1, fmt, ap);
	va_end(ap);
}

void wh_diag_take(wh_diag *d, wh_diag *from)
{
	if (from->len)
		append(&d->text, &d->len, &d->cap, "%s", from->text);
	d->errors += from->errors;
	d->warnings += from->warnings;
	d->unreadable += from->unreadable;
	wh_diag_free(from);
	wh_diag_init(from);
}

void wh_diag_print(const wh_diag *d, FILE *f)
{
	const char *p = d->text;
	if (!p)
		return;
	while (*p) {
		const char *nl = strchr(p, '\n');
		size_t n = nl ? (size_t)(nl - p) : strlen(p);
		fprintf(f, "wheelhouse: %.*s\n", (int)n, p);
		p += n + (nl != NULL);
	}
}

static void vreport(const char *kind, const char *fmt, va_list ap)
{
	fprintf(stderr, "wheelhouse: %s", kind);
	vfprintf(stderr, fmt, ap);
	fputc('\n', stderr);
}

void wh_error(const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vreport("", fmt, ap);
	va_end(ap);
}

void wh_warn(const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vreport("warning: ", fmt, ap);
	va_end(ap);
}

void wh_die(int code, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vreport("", fmt, ap);
	va_end(ap);
	/* from any thread (a render or simulation worker runs out of memory
	 * too): no atexit handler or stdio flush racing the other threads;
	 * nothing of the output set is in place before its commit, and the
	 * lock is the descriptor's */
	fflush(stdout);
	fflush(stderr);
	_exit(code);
}

/* ---- C locale for numbers ---------------------------------------------- */

/* The calling thread's locale, switched to "C" only if it is not. */
typedef struct c_numeric {
	locale_t c, saved;
} c_numeric;

static void c_numeric_enter(c_numeric *s)
{
	const char *dp = localeconv()->decimal_point;
	s->c = (locale_t)0;
	if (dp[0] == '.' && dp[1] == '\0')
		return;
	s->c = newlocale(LC_ALL_MASK, "C", (locale_t)0);
	if (s->c)
		s->saved = uselocale(s->c);
}

static void c_numeric_leave(c_numeric *s)
{
	if (!s->c)
		return;
	uselocale(s->saved);
	freelocale(s->c);
}

/* ---- units ------------------------------------------------------------- */

/* One accepted unit spelling and its size in SI. */
typedef struct unit {
	wh_dim dim;
	const char *name;
	double si;
} unit;

static const unit units[] = {
	{WH_DIM_LENGTH, "m", 1.0},
	{WH_DIM_LENGTH, "mm", 1e-3},
	{WH_DIM_LENGTH, "ft", 0.3048},
	{WH_DIM_LENGTH, "cable", WH_CABLE_M},
	{WH_DIM_LENGTH, "nmi", 1852.0},
	{WH_DIM_AREA, "m2", 1.0},
	{WH_DIM_AREA, "m^2", 1.0},
	{WH_DIM_AREA, "m\xc2\xb2", 1.0}, /* m² */
	{WH_DIM_SPEED, "kn", WH_KN_MPS},
	{WH_DIM_SPEED, "m/s", 1.0},
	{WH_DIM_ANGLE, "deg", WH_DEG_RAD},
	{WH_DIM_ANGLE, "\xc2\xb0", WH_DEG_RAD}, /* ° */
	{WH_DIM_ANGLE, "rad", 1.0},
	{WH_DIM_RATE, "deg/s", WH_DEG_RAD},
	{WH_DIM_RATE, "\xc2\xb0/s", WH_DEG_RAD},
	{WH_DIM_RATE, "rad/s", 1.0},
	{WH_DIM_RATE, "deg/min", WH_DEG_RAD / 60.0},
	{WH_DIM_TIME, "s", 1.0},
	{WH_DIM_TIME, "min", 60.0},
	{WH_DIM_TIME, "h", 3600.0},
	{WH_DIM_MASS, "t", 1000.0},
	{WH_DIM_MASS, "kg", 1.0},
	{WH_DIM_ROTATION, "rpm", 1.0},
	{WH_DIM_POWER, "W", 1.0},
	{WH_DIM_POWER, "kW", 1e3},
	{WH_DIM_POWER, "MW", 1e6},
};

/* What a dimension is called in messages, and the units to suggest. */
static const struct {
	const char *what;
	const char *use;
} dim_names[] = {
	[WH_DIM_NONE] = {"a pure number", "no unit"},
	[WH_DIM_LENGTH] = {"a length", "m, mm, ft, cable or nmi"},
	[WH_DIM_AREA] = {"an area", "m2"},
	[WH_DIM_SPEED] = {"a speed", "kn or m/s"},
	[WH_DIM_ANGLE] = {"an angle", "deg or rad"},
	[WH_DIM_RATE] = {"an angular rate", "deg/s, deg/min or rad/s"},
	[WH_DIM_TIME] = {"a time", "s, min or h"},
	[WH_DIM_MASS] = {"a mass", "t or kg"},
	[WH_DIM_ROTATION] = {"a shaft speed", "rpm"},
	[WH_DIM_POWER] = {"a power", "kW, MW or W"},
};

static const unit *find_unit(const char *name, size_t n, int any_dim,
			     wh_dim dim)
{
	for (size_t i = 0; i < sizeof units / sizeof units[0]; i++)
		if ((any_dim || units[i].dim == dim) &&
		    strlen(units[i].name) == n &&
		    memcmp(units[i].name, name, n) == 0)
			return &units[i];
	return NULL;
}

static int is_digit(char c) { return c >= '0' && c <= '9'; }
static int is_space(char c) { return c == ' ' || c == '\t'; }

/*
 * Length of the decimal number at s: [+-] digits [. digits] [e [+-] digits]
 * with at least one digit in the mantissa; 0 if there is none.  Hex floats,
 * "inf" and "nan", which strtod would take, are not numbers here.
 */
static size_t scan_number(const char *s)
{
	size_t i = 0, digits = 0;
	if (s[i] == '+' || s[i] == '-')
		i++;
	for (; is_digit(s[i]); i++)
		digits++;
	if (s[i] == '.')
		for (i++; is_digit(s[i]); i++)
			digits++;
	if (!digits)
		return 0;
	if (s[i] == 'e' || s[i] == 'E') {
		size_t j = i + 1;
		if (s[j] == '+' || s[j] == '-')
			j++;
		if (is_digit(s[j])) {
			while (is_digit(s[j]))
				j++;
			i = j;
		}
	}
	return i;
}

/* Does s spell a YAML or C infinity or NaN (".inf", "-Infinity", "nan")? */
static int is_nonfinite_word(const char *s)
{
	static const char *const words[] = {"inf", "infinity", "nan"};
	if (*s == '+' || *s == '-')
		s++;
	if (*s == '.')
		s++;
	for (size_t i = 0; i < 3; i++) {
		size_t n = strlen(words[i]);
		if (strncasecmp(s, words[i], n) == 0 &&
		    (s[n] == '\0' || is_space(s[n])))
			return 1;
	}
	return 0;
}

/* strtod of exactly n bytes of a scanned number, in the C locale. */
static double to_double(const char *s, size_t n)
{
	char tmp[128];
	if (n >= sizeof tmp)
		return HUGE_VAL; /* 127 digits: not a measurement */
	memcpy(tmp, s, n);
	tmp[n] = '\0';
	c_numeric loc;
	c_numeric_enter(&loc);
	double x = strtod(tmp, NULL);
	c_numeric_leave(&loc);
	return x;
}

/* The SI factor for a unit written after the number (or the default). */
static int unit_factor(const char *u, size_t n, wh_dim dim,
		       const char *default_unit, double *factor, char *why,
		       size_t why_len)
{
	const char *what = dim_names[dim].what, *use = dim_names[dim].use;
	if (n == 0 && dim == WH_DIM_NONE) {
		*factor = 1.0;
		return 0;
	}
	if (n == 0 && !default_unit) {
		*factor = 1.0; /* bare number: already SI */
		return 0;
	}
	if (n == 0) {
		u = default_unit;
		n = strlen(u);
	}
	if (dim == WH_DIM_NONE) {
		snprintf(why, why_len, "this value takes no unit (got '%.*s')",
			 (int)n, u);
		return -1;
	}
	const unit *k = find_unit(u, n, 0, dim);
	if (k) {
		*factor = k->si;
		return 0;
	}
	const unit *other = find_unit(u, n, 1, dim);
	if (u[0] == ',' && n > 1 && is_digit(u[1]))
		snprintf(why, why_len, "use a decimal point, not a comma");
	else if (other)
		snprintf(why, why_len, "'%.*s' is for %s, not %s (use %s)",
			 (int)n, u, dim_names[other->dim].what, what, use);
	else
		snprintf(why, why_len, "unknown unit '%.*s' for %s (use %s)",
			 (int)n, u, what, use);
	return -1;
}

int wh_parse_quantity(const char *text, wh_dim dim, const char *default_unit,
		      double *si_out, char *why, size_t why_len)
{
	char spare[8];
	if (!why || why_len == 0) {
		why = spare;
		why_len = sizeof spare;
	}
	why[0] = '\0';
	assert((unsigned)dim < sizeof dim_names / sizeof dim_names[0]);
	const char *p = text;
	while (is_space(*p))
		p++;
	if (*p == '\0') {
		snprintf(why, why_len, "no value");
		return -1;
	}
	size_t n = scan_number(p);
	if (n == 0) {
		if (is_nonfinite_word(p))
			snprintf(why, why_len, "not a finite number");
		else
			snprintf(why, why_len, "'%.40s' is not a number", p);
		return -1;
	}
	double x = to_double(p, n);
	const char *u = p + n;
	while (is_space(*u))
		u++;
	size_t un = strlen(u);
	while (un > 0 && is_space(u[un - 1]))
		un--;
	double factor;
	if (dim == WH_DIM_NONE && default_unit && un > 0) {
		snprintf(why, why_len, "values in %s are pure numbers (got "
			 "'%.*s')", default_unit, (int)(u + un - p), p);
		return -1;
	}
	if (unit_factor(u, un, dim, default_unit, &factor, why, why_len))
		return -1;
	x *= factor;
	if (!isfinite(x)) {
		snprintf(why, why_len, "not a finite number");
		return -1;
	}
	*si_out = x;
	return 0;
}

/* ---- files ------------------------------------------------------------- */

size_t wh_text_bad(const char *text, size_t n)
{
	const unsigned char *s = (const unsigned char *)text;
	size_t i = 0;
	while (i < n) {
		unsigned c = s[i];
		if (c == 0)
			return i;
		if (c < 0x80) {
			i++;
			continue;
		}
		/* the length of the sequence and the range of its second byte
		 * (RFC 3629 section 4), which excludes overlong forms,
		 * surrogates and code points beyond U+10FFFF */
		size_t k;
		unsigned lo = 0x80, hi = 0xBF;
		if (c >= 0xC2 && c <= 0xDF)
			k = 2;
		else if (c >= 0xE0 && c <= 0xEF) {
			k = 3;
			lo = c == 0xE0 ? 0xA0 : 0x80;
			hi = c == 0xED ? 0x9F : 0xBF;
		} else if (c >= 0xF0 && c <= 0xF4) {
			k = 4;
			lo = c == 0xF0 ? 0x90 : 0x80;
			hi = c == 0xF4 ? 0x8F : 0xBF;
		} else
			return i;
		if (i + k > n || s[i + 1] < lo || s[i + 1] > hi)
			return i;
		for (size_t j = 2; j < k; j++)
			if ((s[i + j] & 0xC0) != 0x80)
				return i;
		i += k;
	}
	return n;
}

void wh_text_pos(const char *s, size_t off, int *line, int *col)
{
	*line = 1;
	*col = 1;
	for (size_t i = 0; i < off; i++) {
		if (s[i] == '\n') {
			++*line;
			*col = 1;
		} else if (((unsigned char)s[i] & 0xC0) != 0x80) {
			++*col; /* a character, not a continuation byte */
		}
	}
}

/* The whole of fd in a malloc'd buffer, up to max bytes: NULL with errno
 * set on failure (EFBIG: more than max). */
static char *read_all(int fd, size_t max, size_t *len_out)
{
	size_t len = 0, cap = 16384;
	char *buf = wh_xmalloc(cap);
	for (;;) {
		if (len == cap - 1) {
			if (len > max)
				break;
			cap *= 2;
			buf = wh_xrealloc(buf, cap);
		}
		ssize_t r = read(fd, buf + len, cap - 1 - len);
		if (r < 0 && errno == EINTR)
			continue;
		if (r < 0) {
			int e = errno;
			free(buf);
			errno = e;
			return NULL;
		}
		if (r == 0)
			break;
		len += (size_t)r;
	}
	if (len > max) {
		free(buf);
		errno = EFBIG;
		return NULL;
	}
	buf[len] = '\0';
	*len_out = len;
	return buf;
}

char *wh_read_text_max(const char *path, size_t max, size_t *len,
		       wh_diag *d)
{
	int fd = open(path, O_RDONLY | O_CLOEXEC);
	char *text = fd >= 0 ? read_all(fd, max, len) : NULL;
	int e = errno;
	if (fd >= 0)
		close(fd);
	if (!text && e == EFBIG) {
		wh_diag_error(d, path, 0, 0, "larger than %zu %s, the most "
			      "wheelhouse reads from a file of its kind",
			      max >= (1u << 20) ? max >> 20 : max,
			      max >= (1u << 20) ? "MiB" : "bytes");
	} else if (!text) {
		wh_diag_error(d, NULL, 0, 0, "cannot read '%s': %s", path,
			      strerror(e));
		d->unreadable++;
	}
	return text;
}

char *wh_read_text(const char *path, size_t *len, wh_diag *d)
{
	return wh_read_text_max(path, WH_MAX_FILE_BYTES, len, d);
}

/* ---- small maths ------------------------------------------------------- */

double wh_det3(const double a[3][3])
{
	return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
	       a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
	       a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
}

double wh_wrap_pi(double a_rad)
{
	if (!isfinite(a_rad))
		return NAN;
	double a = fmod(a_rad + WH_PI, 2.0 * WH_PI);
	if (a <= 0.0)
		a += 2.0 * WH_PI;
	return a - WH_PI;
}

/* ---- fixed-point numbers ---------------------------------------------- */

/*
 * wh_fmt_fixed() writes what snprintf("%.*f") writes in the C locale, but
 * without printf or a locale check for the numbers it can prove exact,
 * which are all the CSV writer and the documents print (a time history is
 * some 80,000 rows of 14 numbers).
 *
 * The fast path.  A finite double is m * 2^e with m < 2^53.  For
 * decimals d <= 19 (10^d < 2^64) the scaled value x * 10^d = m * 10^d *
 * 2^e is computed exactly in 128-bit integers: m * 10^d < 2^117; for e >= 0
 * it is shifted left (taken only while e <= 10, so |x| < 2^63 and the
 * product stays below 2^127); for e < 0 it is divided by 2^-e, and the
 * quotient rounded by its exact remainder, a tie to even -- glibc's printf
 * rounds the exact binary value the same way (round-to-nearest, the only
 * rounding mode wheelhouse runs in).  The integer's digits with a point d
 * from the right, at least one before it, are the text.  Anything else
 * (NaN, infinities, |x| >= 2^63, d > 19) goes to snprintf in the C locale,
 * as every number did before; tests/unit/test_fmt.c compares the two on
 * millions of values.
 *
 * The sign is written only when the rounded digits are not all zero, so
 * -0.0 and -0.004 with 2 decimals are "0.00" (snprintf writes "-0.00").
 */

__extension__ typedef unsigned __int128 fmt_u128;

static const uint64_t fmt_pow10[20] = {
	1ULL, 10ULL, 100ULL, 1000ULL, 10000ULL, 100000ULL, 1000000ULL,
	10000000ULL, 100000000ULL, 1000000000ULL, 10000000000ULL,
	100000000000ULL, 1000000000000ULL, 10000000000000ULL,
	100000000000000ULL, 1000000000000000ULL, 10000000000000000ULL,
	100000000000000000ULL, 1000000000000000000ULL,
	10000000000000000000ULL};

static const char fmt_pairs[201] =
	"00010203040506070809101112131415161718192021222324252627282930313233"
	"34353637383940414243444546474849505152535455565758596061626364656667"
	"6869707172737475767778798081828384858687888990919293949596979899";

/*
 * |x| * 10^dec rounded half-even to an integer, exactly, into *q and its
 * sign into *neg: 1, or 0 when the fast path does not cover x.
 */
static int fmt_scaled(double x, int dec, fmt_u128 *q, int *neg)
{
	uint64_t bits;
	memcpy(&bits, &x, sizeof bits);
	int be = (int)((bits >> 52) & 0x7ff);
	uint64_t m = bits & ((1ULL << 52) - 1);
	*neg = (int)(bits >> 63);
	if (be == 0x7ff || dec > 19)
		return 0;
	int e = be ? be - 1075 : -1074; /* subnormals: no hidden bit */
	if (be)
		m |= 1ULL << 52;
	fmt_u128 num = (fmt_u128)m * fmt_pow10[dec]; /* < 2^117 */
	if (e >= 0) {
		if (e > 10) /* |x| >= 2^63: leave it to printf */
			return 0;
		*q = num << e;
		return 1;
	}
	int k = -e;
	if (k < 64) { /* the same in 64-bit halves, which is cheaper */
		uint64_t hi = (uint64_t)(num >> 64), lo = (uint64_t)num;
		uint64_t wlo = lo >> k | hi << (64 - k);
		uint64_t rest = lo & ((1ULL << k) - 1), half = 1ULL << (k - 1);
		fmt_u128 whole = (fmt_u128)(hi >> k) << 64 | wlo;
		if (rest > half || (rest == half && (wlo & 1)))
			whole++;
		*q = whole;
		return 1;
	}
	if (k > 117) { /* num < 2^117 <= 2^(k-1): below one half */
		*q = 0;
		return 1;
	}
	fmt_u128 whole = num >> k;
	fmt_u128 rest = num - (whole << k);
	fmt_u128 half = (fmt_u128)1 << (k - 1);
	if (rest > half || (rest == half && (whole & 1)))
		whole++;
	*q = whole;
	return 1;
}

/* The decimal digits of v, written backwards ending before `end`: the first. */
static char *fmt_digits(char *end, fmt_u128 v)
{
	char *p = end;
	while (v >> 64) { /* 19 digits at a time from the top */
		uint64_t low = (uint64_t)(v % fmt_pow10[19]);
		v /= fmt_pow10[19];
		for (int i = 0; i < 19; i++, low /= 10)
			*--p = (char)('0' + low % 10);
	}
	uint64_t u = (uint64_t)v;
	while (u >= 10000) { /* four at a time, split in 32 bits */
		uint32_t four = (uint32_t)(u % 10000);
		u /= 10000;
		p -= 4;
		memcpy(p, fmt_pairs + 2 * (four / 100), 2);
		memcpy(p + 2, fmt_pairs + 2 * (four % 100), 2);
	}
	if (u >= 100) {
		unsigned two = (unsigned)(u % 100);
		u /= 100;
		p -= 2;
		memcpy(p, fmt_pairs + 2 * two, 2);
	}
	if (u >= 10) {
		p -= 2;
		memcpy(p, fmt_pairs + 2 * u, 2);
	} else {
		*--p = (char)('0' + u);
	}
	return p;
}

/* printf in "C" for what fmt_scaled() does not cover; the sign of an
 * all-zero result dropped before the text is cut to n - 1 bytes. */
static void fmt_printf(char *out, size_t n, double x, int decimals)
{
	c_numeric loc;
	c_numeric_enter(&loc);
	int len = snprintf(out, n, "%.*f", decimals, x);
	char *full = out;
	if (len >= 0 && (size_t)len >= n && out[0] == '-') { /* cut: see all */
		full = wh_xmalloc((size_t)len + 1);
		snprintf(full, (size_t)len + 1, "%.*f", decimals, x);
	}
	c_numeric_leave(&loc);
	if (full[0] != '-')
		return;
	const char *p = full + 1;
	while (*p == '0' || *p == '.')
		p++;
	if (!*p) { /* "-0.00" is "0.00" */
		size_t k = strlen(full + 1);
		k = k < n - 1 ? k : n - 1;
		memmove(out, full + 1, k);
		out[k] = '\0';
	}
	if (full != out)
		free(full);
}

double wh_parse_fixed(const char *s, size_t n)
{
	static const double p10[23] = {
		1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
		1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
	size_t i = s[0] == '-';
	uint64_t m = 0;
	int digits = 0, frac = -1;
	for (; i < n; i++) {
		if (s[i] == '.') {
			frac = 0;
			continue;
		}
		assert(s[i] >= '0' && s[i] <= '9'); /* the caller's syntax */
		if (m == 0 && s[i] == '0') { /* leading zeros cost nothing */
			frac += frac >= 0;
			continue;
		}
		if (++digits > 19)
			break;
		m = 10 * m + (uint64_t)(s[i] - '0');
		frac += frac >= 0;
	}
	int k = frac < 0 ? 0 : frac;
	if (digits <= 19 && m <= (UINT64_C(1) << 53) && k <= 22) {
		double x = (double)m / p10[k];
		return s[0] == '-' ? -x : x;
	}
	return to_double(s, n); /* strtod in the C locale, whatever is set */
}

size_t wh_fmt_fixed(char *out, size_t n, double x, int decimals)
{
	if (n == 0)
		return 0;
	int dec = decimals < 0 ? 0 : decimals;
	fmt_u128 q;
	int neg;
	if (!fmt_scaled(x, dec, &q, &neg)) {
		fmt_printf(out, n, x, dec);
		return strlen(out);
	}
	/* digits right-aligned at end (39 at most, or dec + 1), with room
	 * after them for the fixed-size copies below */
	char tmp[96];
	memset(tmp, '0', sizeof tmp);
	char *end = tmp + 64;
	char *p = fmt_digits(end, q);
	if (end - p < dec + 1)
		p = end - (dec + 1); /* leading zeros: tmp is all '0' */
	size_t nd = (size_t)(end - p), ni = nd - (size_t)dec;
	size_t sign = neg && q;
	size_t len = sign + ni + (dec > 0) + (size_t)dec;
	if (n >= 48 && ni <= 20) { /* the usual case, straight into out */
		char *o = out;
		*o = '-';
		o += sign;
		memcpy(o, p, 20); /* the whole part, and more */
		o += ni;
		*o = '.';
		memcpy(o + 1, p + ni, 20); /* the decimals, and more */
		out[len] = '\0'; /* len <= 1 + 20 + 1 + 19 < 48 */
		return len;
	}
	char text[64]; /* sign, whole part, point, decimals: cut to fit */
	text[0] = '-';
	memcpy(text + sign, p, ni);
	text[sign + ni] = '.';
	memcpy(text + sign + ni + 1, p + ni, (size_t)dec);
	size_t k = len < n - 1 ? len : n - 1;
	memcpy(out, text, k);
	out[k] = '\0';
	return k;
}

/* ---- data folders ------------------------------------------------------ */

static int has_file(const char *dir, const char *probe)
{
	char p[PATH_MAX + 64];
	snprintf(p, sizeof p, "%.*s/%s", PATH_MAX - 1, dir, probe);
	return access(p, R_OK) == 0;
}

int wh_data_dir(const char *env, const char *sub, const char *probe,
		char *out, size_t n, char *exe_dir, size_t en)
{
	const char *e = env ? getenv(env) : NULL;
	if (exe_dir && en)
		exe_dir[0] = 0;
	if (e && *e) {
		char *abs = realpath(e, NULL);
		snprintf(out, n, "%s", abs ? abs : e);
		free(abs);
		return has_file(out, probe) ? 0 : -1;
	}
	char exe[PATH_MAX];
	ssize_t k = readlink("/proc/self/exe", exe, sizeof exe - 1);
	if (k <= 0)
		return -1;
	exe[k] = 0;
	char *slash = strrchr(exe, '/');
	if (!slash)
		return -1;
	*slash = 0;
	/* build/wheelhouse, build/asan/wheelhouse, build/tests/unit/x,
	 * build/asan/tests/unit/x */
	static const char *const rel[] = {"/..", "/../..", "/../../..", "/../../../..",
					  "/../share/wheelhouse"};
	for (size_t i = 0; i < sizeof rel / sizeof rel[0]; i++) {
		snprintf(out, n, "%.*s%s/%s", PATH_MAX - 64, exe, rel[i], sub);
		if (has_file(out, probe)) {
			if (i < 4 && exe_dir)
				snprintf(exe_dir, en, "%s", exe);
			return 0;
		}
	}
	return -1;
}
