/*
 * nmea.c - an NMEA 0183 log into the epochs of a trl_log.
 *
 * A line holds at most one sentence, "$TTSSS,f1,f2,...*hh"; anything before
 * the '$' (a logger's own time stamp) is ignored.  The checksum (the XOR of
 * every byte between '$' and '*', two hex digits) must be there and right:
 * a sentence without one or with a wrong one is counted and skipped, never
 * trusted.  A sentence of a type not read here is counted as unknown.
 *
 * Time comes from the sentences: GGA, GLL and RMC carry the time of day,
 * RMC and ZDA the date as well.  A new time of day opens a new epoch; the
 * sentences without a time (HDT, THS, VTG, ROT, RSA, RPM, MWV, VHW, VBW)
 * belong to the epoch open when they arrive.  Sentences before the first
 * time are counted and dropped.  Past midnight the time of day starts
 * again: a time more than 12 h earlier than the last is the next day (a
 * date, when given, says so directly); any other step back in time is an
 * error, at its line.
 *
 * Read: GGA, RMC, GLL (position; a fix of quality 0 or status V is not a
 * position), VTG and RMC (speed and course over ground), HDT and THS
 * (heading), ROT (rate of turn, deg/min, - to port), RSA (rudder, the
 * starboard or single sensor, - to port), RPM (shaft S or engine E, the
 * first one seen), MWV (wind, relative R or true T), VHW (speed through
 * the water) and VBW (longitudinal and transverse speed through the water),
 * ZDA (date and time).
 */
#include "trials/trials.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define MAX_FIELDS 32

unsigned trl_nmea_checksum(const char *body, size_t n)
{
	unsigned x = 0;
	for (size_t i = 0; i < n; i++)
		x ^= (unsigned char)body[i];
	return x;
}

/* Fields of a sentence body (after the address), split in place. */
typedef struct fields {
	char *f[MAX_FIELDS];
	int n;
} fields;

static int hexval(int ch)
{
	if (ch >= '0' && ch <= '9')
		return ch - '0';
	ch = tolower(ch);
	return ch >= 'a' && ch <= 'f' ? ch - 'a' + 10 : -1;
}

/* A decimal number, all of the field; NAN when empty or not a number. */
static double num(const char *s)
{
	if (!s || !*s)
		return NAN;
	const char *p = s;
	if (*p == '-' || *p == '+')
		p++;
	int digits = 0;
	for (; *p; p++) {
		if (isdigit((unsigned char)*p))
			digits++;
		else if (*p != '.')
			return NAN;
	}
	if (!digits)
		return NAN;
	double x = strtod(s, NULL);
	return isfinite(x) ? x : NAN;
}

/* "hhmmss.ss" as seconds of the day; NAN if not a time. */
static double tod(const char *s)
{
	if (!s || strlen(s) < 6)
		return NAN;
	for (int i = 0; i < 6; i++)
		if (!isdigit((unsigned char)s[i]))
			return NAN;
	double h = (s[0] - '0') * 10 + (s[1] - '0'), m = (s[2] - '0') * 10 + (s[3] - '0');
	double sec = num(s + 4);
	if (h > 23 || m > 59 || !(sec >= 0 && sec < 61))
		return NAN;
	return 3600 * h + 60 * m + sec;
}

/* "ddmm.mmmm" / "dddmm.mmmm" with hemisphere, in radians; NAN if bad. */
static double angle(const char *s, const char *hemi, int deg_digits)
{
	double x = num(s);
	if (!isfinite(x) || x < 0 || !hemi || strlen(hemi) != 1)
		return NAN;
	double deg = floor(x / 100), min = x - 100 * deg;
	if (min >= 60 || (int)strcspn(s, ".") != deg_digits + 2)
		return NAN;
	double v = deg + min / 60;
	char h = hemi[0];
	if (deg_digits == 2 ? (h != 'N' && h != 'S') : (h != 'E' && h != 'W'))
		return NAN;
	if (h == 'S' || h == 'W')
		v = -v;
	if (fabs(v) > (deg_digits == 2 ? 90 : 180))
		return NAN;
	return wh_deg2rad(v);
}

/* Days from 1970-01-01 of a civil date (Howard Hinnant's algorithm). */
static long days_from_civil(long y, unsigned m, unsigned dd)
{
	y -= m <= 2;
	long era = (y >= 0 ? y : y - 399) / 400;
	unsigned yoe = (unsigned)(y - era * 400);
	unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + dd - 1;
	unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
	return era * 146097 + (long)doe - 719468;
}

/* Is dd a day of month mo of year y (1 <= mo <= 12): 2026-02-31 is not. */
static int day_of_month(long y, int mo, int dd)
{
	long first = days_from_civil(y, (unsigned)mo, 1);
	long next = mo == 12 ? days_from_civil(y + 1, 1, 1)
			     : days_from_civil(y, (unsigned)mo + 1, 1);
	return dd >= 1 && dd <= next - first;
}

typedef struct parser {
	const char *path;
	const trl_map *map;
	trl_log *l;
	wh_diag *d;
	int line;
	double last_abs_s;   /* absolute time of the open epoch, NAN none */
	long day;            /* day number of the open epoch */
	int have_day;        /* the day is known from a date */
	long base_day;       /* civil day number of day 0 */
	double abs0_s;       /* absolute time of epoch 0 */
	int rpm_source_set;
	char rpm_source[8];
	int bad;
} parser;

/* The time of day sec (and, when y > 0, the date) of a sentence: the
 * epoch it opens or continues, or NULL (an error said, or no time).  Days
 * count from the log's first; the first date fixes which civil day that
 * was. */
static trl_epoch *at_time(parser *p, double sec, long y, int mo, int dd)
{
	if (!isfinite(sec))
		return NULL;
	/* the day by the clock alone: the next one when the time of day
	 * fell back by more than 12 h */
	long day = p->day;
	if (isfinite(p->last_abs_s) && day * 86400.0 + sec < p->last_abs_s - 43200)
		day++;
	if (y > 0) {
		long civil = days_from_civil(y, (unsigned)mo, (unsigned)dd);
		if (!p->have_day) {
			p->base_day = civil - day;
			p->have_day = 1;
			if (day == 0)
				snprintf(p->l->date, sizeof p->l->date, "%04d-%02d-%02d", (int)(y % 10000),
					 mo % 100, dd % 100);
		}
		day = civil - p->base_day;
	}
	double abs_s = day * 86400.0 + sec;
	if (isfinite(p->last_abs_s) && abs_s < p->last_abs_s - 1e-6) {
		double last = fmod(p->last_abs_s, 86400.0);
		if (last < 0)
			last += 86400;
		wh_diag_error(p->d, p->path, p->line, 1, "time must not go back: "
			      "%02d:%02d:%05.2f after %02d:%02d:%05.2f at line %d",
			      (int)(sec / 3600), (int)fmod(sec / 60, 60), fmod(sec, 60),
			      (int)(last / 3600), (int)fmod(last / 60, 60), fmod(last, 60),
			      p->l->n ? p->l->e[p->l->n - 1].line : 0);
		p->bad = 1;
		return NULL;
	}
	p->day = day;
	if (!isfinite(p->last_abs_s)) {
		p->abs0_s = abs_s;
		p->l->utc0_s = sec;
	} else if (abs_s - p->last_abs_s < 1e-6) {
		return &p->l->e[p->l->n - 1]; /* the same epoch */
	}
	p->last_abs_s = abs_s;
	return trl_log_push(p->l, abs_s - p->abs0_s, p->line);
}

/* The open epoch, for a sentence without a time of its own. */
static trl_epoch *current(parser *p)
{
	if (!p->l->n) {
		p->l->c.before_time++;
		return NULL;
	}
	return &p->l->e[p->l->n - 1];
}

/* Which antenna a talker is: its index, or -1 (not one of the map's). */
static int antenna(const parser *p, const char *talker)
{
	if (p->map->n_ant == 0)
		return 0;
	for (int k = 0; k < p->map->n_ant; k++)
		if (!p->map->ant[k].talker[0] || !strncmp(p->map->ant[k].talker, talker, 2))
			return k;
	return -1;
}

static int set_pos(parser *p, trl_epoch *e, const char *talker, double lat,
		   double lon)
{
	if (!e)
		return 0;
	int k = antenna(p, talker);
	if (k < 0 || !isfinite(lat) || !isfinite(lon))
		return -1;
	if (isfinite(e->lat_rad[k]))
		return 0; /* the first position of the epoch wins */
	e->lat_rad[k] = lat;
	e->lon_rad[k] = lon;
	return 0;
}

/* A position the receiver measured: GGA quality 1 (GPS), 2 (DGPS), 3 (PPS),
 * 4 (RTK), 5 (float RTK) or 9 (SBAS); not 0 (invalid), 6 (estimated, dead
 * reckoning), 7 (manual) or 8 (simulator). */
static int measured_quality(const char *q)
{
	return q[0] && !q[1] && strchr("123459", q[0]) != NULL;
}

/* The NMEA 2.3 mode indicator of RMC, GLL and VTG (absent in older
 * talkers: accepted): A autonomous, D differential, P precise, R and F
 * RTK; not E (estimated), N (not valid), M (manual) or S (simulator). */
static int measured_mode(const fields *f, int k)
{
	return f->n <= k || !f->f[k][0] || strchr("EeNnMmSs", f->f[k][0]) == NULL;
}

/* One sentence of type ty from talker, fields f: 0 used, 1 unknown type,
 * -1 malformed, -2 no fix. */
static int sentence(parser *p, const char *talker, const char *ty, fields *f)
{
	trl_epoch *e;
	char **v = f->f;
#define NEED(k) do { if (f->n < (k)) return -1; } while (0)
	if (!strcmp(ty, "GGA")) {
		NEED(6);
		double lat = angle(v[1], v[2], 2), lon = angle(v[3], v[4], 3);
		e = at_time(p, tod(v[0]), 0, 0, 0);
		if (!e)
			return isfinite(tod(v[0])) ? 0 : -1;
		if (!measured_quality(v[5]))
			return -2;
		return set_pos(p, e, talker, lat, lon);
	}
	if (!strcmp(ty, "RMC")) {
		NEED(9);
		double t = tod(v[0]);
		const char *dt = v[8];
		long y = 0;
		int mo = 0, dd = 0;
		if (strlen(dt) == 6 && strspn(dt, "0123456789") == 6) {
			dd = (dt[0] - '0') * 10 + (dt[1] - '0');
			mo = (dt[2] - '0') * 10 + (dt[3] - '0');
			y = 2000 + (dt[4] - '0') * 10 + (dt[5] - '0');
			if (y >= 2080)
				y -= 100;
			if (mo < 1 || mo > 12 || !day_of_month(y, mo, dd))
				return -1;
		}
		e = at_time(p, t, y, mo, dd);
		if (!e)
			return isfinite(t) ? 0 : -1;
		if (strcmp(v[1], "A") || !measured_mode(f, 11))
			return -2;
		if (set_pos(p, e, talker, angle(v[2], v[3], 2), angle(v[4], v[5], 3)) < 0)
			return -1;
		if (!isfinite(e->sog_mps) && isfinite(num(v[6]))) {
			int k = antenna(p, talker);
			e->sog_ant = k < 0 ? 0 : k;
			e->sog_mps = wh_kn2mps(num(v[6]));
			e->cog_rad = wh_deg2rad(num(v[7]));
		}
		return 0;
	}
	if (!strcmp(ty, "GLL")) {
		NEED(6);
		e = at_time(p, tod(v[4]), 0, 0, 0);
		if (!e)
			return isfinite(tod(v[4])) ? 0 : -1;
		if (strcmp(v[5], "A") || !measured_mode(f, 6))
			return -2;
		return set_pos(p, e, talker, angle(v[0], v[1], 2), angle(v[2], v[3], 3));
	}
	if (!strcmp(ty, "ZDA")) {
		NEED(4);
		double yd = num(v[3]), dd_d = num(v[1]), mo_d = num(v[2]);
		/* checked as doubles: a NAN or a huge one has no integer */
		if (!(mo_d >= 1 && mo_d <= 12 && dd_d >= 1 && dd_d <= 31 && yd >= 1980 &&
		      yd <= 2200))
			return -1;
		long y = (long)yd;
		int dd = (int)dd_d, mo = (int)mo_d;
		if (!day_of_month(y, mo, dd))
			return -1;
		return at_time(p, tod(v[0]), y, mo, dd) || p->bad ? 0 : -1;
	}
	if (!strcmp(ty, "VTG")) {
		NEED(5);
		if (!(e = current(p)))
			return 0;
		if (!measured_mode(f, 8))
			return -2;
		double cog = num(v[0]), sog = num(v[4]);
		if (!isfinite(sog) && f->n >= 7 && isfinite(num(v[6])))
			sog = num(v[6]) / 1.852;
		if (!isfinite(sog))
			return -1;
		if (isfinite(e->sog_mps))
			return 0; /* the first of the epoch: nearest its time */
		int k = antenna(p, talker);
		e->sog_ant = k < 0 ? 0 : k;
		e->sog_mps = wh_kn2mps(sog);
		e->cog_rad = isfinite(cog) ? wh_deg2rad(cog) : NAN;
		return 0;
	}
	if (!strcmp(ty, "HDT") || !strcmp(ty, "THS")) {
		NEED(2);
		if (!(e = current(p)))
			return 0;
		double h = num(v[0]);
		if (!isfinite(h) || h < 0 || h > 360)
			return -1;
		if (ty[0] == 'T' && strcmp(v[1], "A") && strcmp(v[1], "E"))
			return -2; /* THS mode V (invalid), M, S */
		if (!isfinite(e->gyro_rad)) /* the first of the epoch */
			e->gyro_rad = wh_deg2rad(h);
		return 0;
	}
	if (!strcmp(ty, "ROT")) {
		NEED(2);
		if (!(e = current(p)))
			return 0;
		if (strcmp(v[1], "A") || !measured_mode(f, 11))
			return -2;
		double r = num(v[0]);
		if (!isfinite(r))
			return -1;
		if (!isfinite(e->r_rad_s))
			e->r_rad_s = wh_deg2rad(r) / 60;
		p->l->has_rot = 1;
		return 0;
	}
	if (!strcmp(ty, "RSA")) {
		NEED(2);
		if (!(e = current(p)))
			return 0;
		double a = num(v[0]);
		if (!isfinite(a) || strcmp(v[1], "A") || fabs(a) > 90)
			return -1;
		if (!isfinite(e->helm_rad))
			e->helm_rad = wh_deg2rad(a);
		p->l->has_helm = 1;
		return 0;
	}
	if (!strcmp(ty, "RPM")) {
		NEED(5);
		if (!(e = current(p)))
			return 0;
		char src[8];
		snprintf(src, sizeof src, "%.1s%.5s", v[0], v[1]);
		if (!p->rpm_source_set) {
			snprintf(p->rpm_source, sizeof p->rpm_source, "%s", src);
			p->rpm_source_set = 1;
		}
		if (strcmp(src, p->rpm_source))
			return 0; /* another shaft or engine */
		double n = num(v[2]);
		if (!isfinite(n) || strcmp(v[4], "A"))
			return -1;
		if (!isfinite(e->rpm))
			e->rpm = n;
		p->l->has_rpm = 1;
		return 0;
	}
	if (!strcmp(ty, "MWV")) {
		NEED(5);
		if (!(e = current(p)))
			return 0;
		double a = num(v[0]), s = num(v[2]);
		if (!isfinite(a) || !isfinite(s) || strcmp(v[4], "A"))
			return -1;
		double k = !strcmp(v[3], "N") ? WH_KN_MPS : !strcmp(v[3], "M") ? 1
			   : !strcmp(v[3], "K") ? 1 / 3.6 : NAN;
		if (!isfinite(k) || (strcmp(v[1], "R") && strcmp(v[1], "T")))
			return -1;
		e->wind_mps = s * k;
		e->wind_rad = wh_deg2rad(a);
		e->wind_true = v[1][0] == 'T';
		p->l->has_wind = 1;
		return 0;
	}
	if (!strcmp(ty, "VHW")) {
		NEED(5);
		if (!(e = current(p)))
			return 0;
		double s = num(v[4]);
		if (!isfinite(s))
			return -1;
		if (!isfinite(e->stw_mps)) {
			e->stw_mps = wh_kn2mps(s);
			e->stw_unsigned = 1; /* VHW's speed is a magnitude */
		}
		p->l->has_stw = 1;
		return 0;
	}
	if (!strcmp(ty, "VBW")) {
		NEED(3);
		if (!(e = current(p)))
			return 0;
		double a = num(v[0]), b = num(v[1]);
		if (strcmp(v[2], "A"))
			return -2;
		if (!isfinite(a) || !isfinite(b))
			return -1;
		/* signed, and preferred to VHW's magnitude */
		e->stw_mps = wh_kn2mps(a);
		e->stw_trans_mps = wh_kn2mps(b);
		e->stw_unsigned = 0;
		p->l->has_stw = 1;
		return 0;
	}
#undef NEED
	return 1;
}

/* One line s[0..n): a sentence counted, checked and used. */
static void one_line(parser *p, char *s, size_t n)
{
	trl_counts *c = &p->l->c;
	char *dollar = memchr(s, '$', n);
	if (!dollar) {
		if (memchr(s, '!', n))
			c->unknown++; /* AIS and other encapsulated sentences */
		return;
	}
	c->sentences++;
	n -= (size_t)(dollar - s);
	s = dollar;
	while (n && (s[n - 1] == '\r' || s[n - 1] == ' ' || s[n - 1] == '\t'))
		n--;
	s[n] = 0;
	char *star = strrchr(s, '*');
	if (!star || star + 3 != s + n) {
		c->no_checksum++;
		return;
	}
	int h1 = hexval(star[1]), h2 = hexval(star[2]);
	if (h1 < 0 || h2 < 0 ||
	    trl_nmea_checksum(s + 1, (size_t)(star - s - 1)) != (unsigned)(16 * h1 + h2)) {
		c->bad_checksum++;
		return;
	}
	*star = 0;
	char *comma = strchr(s, ',');
	if (!comma || comma - s != 6) {
		c->malformed++;
		return;
	}
	char talker[3] = {s[1], s[2], 0}, ty[4] = {s[3], s[4], s[5], 0};
	fields f = {{0}, 0};
	for (char *q = comma + 1; f.n < MAX_FIELDS;) {
		f.f[f.n++] = q;
		char *k = strchr(q, ',');
		if (!k)
			break;
		*k = 0;
		q = k + 1;
	}
	int rc = sentence(p, talker, ty, &f);
	if (rc == 0)
		c->used++;
	else if (rc == 1)
		c->unknown++;
	else if (rc == -2)
		c->no_fix++;
	else
		c->malformed++;
}

int trl_nmea_parse(const char *path, const char *text, size_t len,
		   const trl_map *map, trl_log *l, wh_diag *d)
{
	parser p = {.path = path, .map = map, .l = l, .d = d, .last_abs_s = NAN};
	l->format = TRL_FMT_NMEA;
	l->utc0_s = NAN;
	char buf[512];
	size_t i = 0;
	while (i < len && !p.bad) {
		const char *nl = memchr(text + i, '\n', len - i);
		size_t end = nl ? (size_t)(nl - text) : len;
		size_t n = end - i;
		p.line++;
		l->c.lines++;
		if (!nl && n) {
			/* the last line has no end: a file cut off in a sentence? */
			char *star = memchr(text + i, '*', n);
			if (!star || (size_t)(text + end - star) < 3) {
				wh_diag_error(d, path, p.line, 1, "the file ends inside a "
					      "sentence (truncated?)");
				return -1;
			}
		}
		if (n >= sizeof buf) {
			if (memchr(text + i, '$', n))
				l->c.sentences++, l->c.malformed++;
		} else {
			memcpy(buf, text + i, n);
			buf[n] = 0;
			one_line(&p, buf, n);
		}
		i = end + 1;
	}
	return p.bad ? -1 : 0;
}
