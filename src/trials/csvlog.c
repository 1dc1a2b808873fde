/*
 * csvlog.c - a CSV recording into the epochs of a trl_log, by its map.
 *
 * The first line that is not empty or a comment (#) names the columns;
 * each row after it is one epoch.  Values are decimal numbers in the units
 * the map gives (an empty field is "not recorded"); time must increase
 * strictly, row after row.  Positions are x north and y east in metres, or
 * latitude and longitude in degrees (then taken to the local plane as an
 * NMEA log's are).
 */
#include "trials/trials.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The field at index k of line s (split at delim), as a number in the
 * file's unit; NAN empty, -INFINITY not a number. */
static double field(const char *s, size_t n, char delim, int k)
{
	size_t i = 0;
	for (int f = 0; f < k; f++) {
		const char *c = memchr(s + i, delim, n - i);
		if (!c)
			return NAN;
		i = (size_t)(c - s) + 1;
	}
	const char *c = memchr(s + i, delim, n - i);
	size_t e = c ? (size_t)(c - s) : n;
	while (i < e && (s[i] == ' ' || s[i] == '"'))
		i++;
	while (e > i && (s[e - 1] == ' ' || s[e - 1] == '\r' || s[e - 1] == '"'))
		e--;
	if (i == e)
		return NAN;
	char buf[48];
	if (e - i >= sizeof buf)
		return -INFINITY;
	memcpy(buf, s + i, e - i);
	buf[e - i] = 0;
	char *end;
	double x = strtod(buf, &end);
	if (*end || !isfinite(x) || strspn(buf, "+-.0123456789eE") != e - i)
		return -INFINITY;
	return x;
}

/* Index of column `name` in the header line, or -1. */
static int column(const char *s, size_t n, char delim, const char *name)
{
	size_t i = 0, len = strlen(name);
	for (int k = 0; i <= n; k++) {
		const char *c = memchr(s + i, delim, n - i);
		size_t e = c ? (size_t)(c - s) : n, b = i;
		while (b < e && (s[b] == ' ' || s[b] == '"'))
			b++;
		while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\r' || s[e - 1] == '"'))
			e--;
		if (e - b == len && !memcmp(s + b, name, len))
			return k;
		if (!c)
			break;
		i = (size_t)(c - s) + 1;
	}
	return -1;
}

int trl_csvlog_parse(const char *path, const char *text, size_t len,
		     const trl_map *map, trl_log *l, wh_diag *d)
{
	l->format = TRL_FMT_CSV;
	l->utc0_s = NAN;
	int idx[TRL_N_COLS], header = 0, line = 0, bad = 0;
	double t0 = NAN, last = NAN;
	for (size_t i = 0; i < len && bad < 20;) {
		const char *nl = memchr(text + i, '\n', len - i);
		size_t e = nl ? (size_t)(nl - text) : len, n = e - i;
		const char *s = text + i;
		i = e + 1;
		line++;
		l->c.lines++;
		if (n == 0 || s[0] == '#' || (n == 1 && s[0] == '\r'))
			continue;
		if (!header) {
			header = line;
			for (int k = 0; k < TRL_N_COLS; k++) {
				idx[k] = -1;
				if (!map->col[k].name[0])
					continue;
				idx[k] = column(s, n, map->delimiter, map->col[k].name);
				if (idx[k] < 0) {
					wh_diag_error(d, path, line, 1, "no column '%s' (the "
						      "map's %s) in the header", map->col[k].name,
						      k == TRL_COL_TIME ? "time" : "columns");
					bad++;
				}
			}
			continue;
		}
		if (bad)
			break;
		if (!nl && len) {
			/* a last line without its end: cut off? */
			int want = 0;
			for (int k = 0; k < TRL_N_COLS; k++)
				if (idx[k] > want)
					want = idx[k];
			if (!isfinite(field(s, n, map->delimiter, want))) {
				wh_diag_error(d, path, line, 1, "the file ends inside a row "
					      "(truncated?)");
				return -1;
			}
		}
		double v[TRL_N_COLS];
		for (int k = 0; k < TRL_N_COLS; k++) {
			v[k] = NAN;
			if (idx[k] < 0)
				continue;
			double x = field(s, n, map->delimiter, idx[k]);
			if (x == -INFINITY) {
				wh_diag_error(d, path, line, 1, "column '%s' must be a number "
					      "(in row %d)", map->col[k].name, line);
				bad++;
				break;
			}
			v[k] = x * map->col[k].scale * map->col[k].sign;
		}
		if (bad)
			break;
		/* what no position on the earth is (radians, after the map's
		 * units): a latitude beyond the poles, a longitude beyond a
		 * turn (a heading may be continuous over many turns) */
		static const struct {
			int col;
			double lim_deg;
			const char *what;
		} range[] = {{TRL_COL_LAT, 90, "a latitude is within -90 and 90 deg"},
			     {TRL_COL_LON, 360, "a longitude is within -360 and 360 deg"}};
		for (size_t k = 0; k < sizeof range / sizeof range[0]; k++) {
			double x = v[range[k].col];
			if (isfinite(x) && fabs(wh_rad2deg(x)) > range[k].lim_deg) {
				wh_diag_error(d, path, line, 1, "column '%s' is %.6g deg: %s",
					      map->col[range[k].col].name, wh_rad2deg(x),
					      range[k].what);
				bad++;
				break;
			}
		}
		if (bad)
			break;
		double t = v[TRL_COL_TIME];
		if (!isfinite(t)) {
			wh_diag_error(d, path, line, 1, "column '%s' (time) must not be "
				      "empty", map->col[TRL_COL_TIME].name);
			return -1;
		}
		if (isfinite(last) && !(t > last)) {
			wh_diag_error(d, path, line, 1, "time must increase: %.3f s after "
				      "%.3f s", t / map->col[TRL_COL_TIME].scale,
				      last / map->col[TRL_COL_TIME].scale);
			return -1;
		}
		if (!isfinite(t0))
			t0 = t;
		last = t;
		trl_epoch *ep = trl_log_push(l, t - t0, line);
		ep->wind_true = map->wind_true;
		ep->lat_rad[0] = v[TRL_COL_LAT];
		ep->lon_rad[0] = v[TRL_COL_LON];
		ep->ax_m[0] = v[TRL_COL_X];
		ep->ay_m[0] = v[TRL_COL_Y];
		ep->gyro_rad = v[TRL_COL_HEADING];
		ep->sog_mps = v[TRL_COL_SOG];
		ep->cog_rad = v[TRL_COL_COG];
		ep->stw_mps = v[TRL_COL_STW];
		ep->helm_rad = v[TRL_COL_RUDDER];
		ep->rpm = v[TRL_COL_RPM];
		ep->r_rad_s = v[TRL_COL_YAW_RATE];
		ep->wind_mps = v[TRL_COL_WIND_SPEED];
		ep->wind_rad = v[TRL_COL_WIND_ANGLE];
		l->has_stw |= isfinite(ep->stw_mps);
		l->has_rot |= isfinite(ep->r_rad_s);
		l->has_helm |= isfinite(ep->helm_rad);
		l->has_rpm |= isfinite(ep->rpm);
		l->has_wind |= isfinite(ep->wind_mps);
		l->c.used++;
	}
	if (!header) {
		wh_diag_error(d, path, 0, 0, "no header line naming the columns");
		return -1;
	}
	return bad ? -1 : 0;
}
