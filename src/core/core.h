/*
 * core.h - diagnostics, units, atomic file output and small maths.
 *
 * Everything here is ship-agnostic: other modules build on it, it builds on
 * nothing but libc.  Messages follow the git style the project agreed on:
 *
 *     wheelhouse: samples/x.yaml:12:5: rudder.area must be > 0 (got -3)
 *
 * lower case, no full stop, user text quoted.
 */
#ifndef WH_CORE_H
#define WH_CORE_H

#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

#define WH_VERSION "0.1.0"

/* Exit codes (sysexits.h values, see DESIGN.md). */
enum {
	WH_EXIT_OK = 0,
	WH_EXIT_CRITERION = 1, /* ran, but a mandatory criterion failed */
	WH_EXIT_USAGE = 64,
	WH_EXIT_DATA = 65,
	WH_EXIT_NOINPUT = 66,
	WH_EXIT_SOFTWARE = 70, /* solver or internal failure */
	WH_EXIT_CANTCREAT = 73,
	WH_EXIT_IOERR = 74
};

/* ---- diagnostics ------------------------------------------------------- */

/*
 * A diagnostics collector.  Loaders and solvers report into one of these
 * instead of printing, so tests can read what was said and the command line
 * decides where it goes.  Each message is one line, already prefixed
 * "file:line:col: " when a position is known (line and col 1-based; 0 means
 * unknown).
 */
typedef struct wh_diag {
	char *text;   /* all messages, each ending in '\n'; NUL-terminated */
	size_t len, cap;
	int errors;
	int warnings;
} wh_diag;

void wh_diag_init(wh_diag *d);
void wh_diag_free(wh_diag *d);
void wh_diag_error(wh_diag *d, const char *file, int line, int col,
		   const char *fmt, ...) __attribute__((format(printf, 5, 6)));
void wh_diag_warn(wh_diag *d, const char *file, int line, int col,
		  const char *fmt, ...) __attribute__((format(printf, 5, 6)));
/* Print every message as "wheelhouse: <message>" (warnings get "warning: "). */
void wh_diag_print(const wh_diag *d, FILE *f);

/* Immediate messages on stderr, "wheelhouse: ...". */
void wh_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
void wh_warn(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
_Noreturn void wh_die(int code, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

/* malloc/realloc/strdup that die with WH_EXIT_SOFTWARE on failure. */
void *wh_xmalloc(size_t n);
void *wh_xcalloc(size_t n, size_t size);
void *wh_xrealloc(void *p, size_t n);
char *wh_xstrdup(const char *s);

/* A growable string buffer (for CSV and JSON text). */
typedef struct wh_buf {
	char *data;
	size_t len, cap;
} wh_buf;
void wh_buf_printf(wh_buf *b, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
void wh_buf_add(wh_buf *b, const char *s, size_t n);
void wh_buf_free(wh_buf *b);

/* ---- units ------------------------------------------------------------- */

/* Physical dimensions a vessel-file value may have. */
typedef enum wh_dim {
	WH_DIM_NONE,    /* a pure number: Cb, counts, coefficients */
	WH_DIM_LENGTH,  /* m, ft, cable, nmi */
	WH_DIM_AREA,    /* m2, m^2 */
	WH_DIM_SPEED,   /* kn, m/s */
	WH_DIM_ANGLE,   /* deg, rad */
	WH_DIM_RATE,    /* angular rate: deg/s, rad/s */
	WH_DIM_TIME,    /* s, min, h */
	WH_DIM_MASS,    /* t, kg */
	WH_DIM_ROTATION, /* rpm */
	WH_DIM_POWER    /* kW, MW */
} wh_dim;

/*
 * Parse "15 kn", "7.7 m/s", "-3.5", "2.3 deg/s" into SI (m, m^2, m/s, rad,
 * rad/s, s, kg, rpm, W).  A bare number takes `default_unit` (a unit name
 * valid for `dim`, or NULL for WH_DIM_NONE).  Returns 0 on success; on
 * failure returns -1 and sets *why to a static message such as
 * "unknown unit 'knots' for a speed (use kn or m/s)" or "not a number".
 * NaN and infinities are refused ("not a finite number").  C locale.
 */
int wh_parse_quantity(const char *text, wh_dim dim, const char *default_unit,
		      double *si_out, char *why, size_t why_len);

/* Conversion constants (NOTES.md section 6). */
#define WH_KN_MPS (1852.0 / 3600.0)   /* 1 knot in m/s */
#define WH_CABLE_M 185.2              /* 1 cable = 0.1 nautical mile */
#define WH_G_MPS2 9.807               /* (2.16) */
#define WH_PI 3.14159265358979323846
#define WH_DEG_RAD (WH_PI / 180.0)

static inline double wh_deg2rad(double deg) { return deg * WH_DEG_RAD; }
static inline double wh_rad2deg(double rad) { return rad / WH_DEG_RAD; }
static inline double wh_kn2mps(double kn) { return kn * WH_KN_MPS; }
static inline double wh_mps2kn(double mps) { return mps / WH_KN_MPS; }

/* ---- atomic output ----------------------------------------------------- */

/*
 * An output set: every file of one run is first written to a temporary file
 * beside its final name, and only when all of them were written does
 * wh_out_commit() rename them into place.  wh_out_abort() (or a failure in
 * commit) removes the temporaries, leaving whatever was there before intact.
 */
typedef struct wh_out {
	char **final_paths;
	char **temp_paths;
	size_t n, cap;
} wh_out;

void wh_out_init(wh_out *o);
/* Create DIR (and parents) if needed. 0 ok, -1 with a message in *d. */
int wh_mkdirs(const char *dir, wh_diag *d);
/* Queue `n` bytes for `path`. 0 ok, -1 with a message in *d. */
int wh_out_add(wh_out *o, const char *path, const void *data, size_t n,
	       wh_diag *d);
int wh_out_commit(wh_out *o, wh_diag *d);
void wh_out_abort(wh_out *o);

/* ---- small maths ------------------------------------------------------- */

static inline double wh_clamp(double x, double lo, double hi)
{
	return x < lo ? lo : (x > hi ? hi : x);
}
static inline double wh_sign(double x) { return (x > 0) - (x < 0); }
/* Wrap an angle to (-pi, pi]. */
double wh_wrap_pi(double a_rad);
/* Format a double with %.*f in the C locale, "-0" printed as "0". */
void wh_fmt_fixed(char *out, size_t n, double x, int decimals);

#endif
