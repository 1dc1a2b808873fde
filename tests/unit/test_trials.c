/*
 * test_trials.c - unit tests of the sea-trial import in trials/: the NMEA
 * parser against sentences of known values (their checksums computed here,
 * independently), time from the sentences across midnight, the local plane
 * against Vincenty's inverse geodesic on WGS-84, the Appendix 6 current
 * from its formulas (A6.1)-(A6.6) at the 720 deg boundary, the map's and
 * the segments file's messages, and the Beaufort scale at its limits.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "trials/trials.h"

/* "$body*hh" with the checksum made here: XOR of the body's bytes. */
static void sentence(char *out, size_t n, const char *body)
{
	unsigned x = 0;
	for (const char *p = body; *p; p++)
		x ^= (unsigned char)*p;
	snprintf(out, n, "$%s*%02X\r\n", body, x);
}

/* Text of the bodies given, one sentence a line. */
static char *log_of(const char *const *bodies)
{
	static char text[8192];
	text[0] = 0;
	for (; *bodies; bodies++) {
		char s[256];
		if ((*bodies)[0] == '!') /* as written: a broken line */
			snprintf(s, sizeof s, "%s\r\n", *bodies + 1);
		else
			sentence(s, sizeof s, *bodies);
		strcat(text, s);
	}
	return text;
}

static int parse(const char *text, trl_log *l, wh_diag *d)
{
	trl_map m;
	trl_map_default(&m);
	memset(l, 0, sizeof *l);
	snprintf(l->path, sizeof l->path, "t.nmea");
	wh_diag_init(d);
	return trl_nmea_parse("t.nmea", text, strlen(text), &m, l, d);
}

static void test_checksum(void **state)
{
	(void)state;
	/* a published GGA sentence and its checksum */
	const char *s = "GPGGA,092750.000,5321.6802,N,00630.3372,W,1,8,1.03,61.7,M,55.2,M,,";
	assert_int_equal(trl_nmea_checksum(s, strlen(s)), 0x76);
}

static void test_sentences(void **state)
{
	(void)state;
	const char *b[] = {
		"HEHDT,12.5,T",                       /* before any time: dropped */
		"GPZDA,092750.00,14,03,2026,00,00",
		"GPGGA,092750.000,5321.6802,N,00630.3372,W,1,8,1.03,61.7,M,55.2,M,,",
		"GPVTG,45.0,T,,M,10.0,N,18.52,K,A",
		"HEHDT,44.25,T",
		"TIROT,-30.0,A",
		"AGRSA,-10.5,A,,V",
		"ERRPM,S,1,87.5,100.0,A",
		"WIMWV,30.0,R,20.0,N,A",
		"VWVHW,44.0,T,,M,9.5,N,17.6,K",
		"!$GPGGA,092751.000,5321.6802,N,00630.3372,W,1,8,1.03,61.7,M,55.2,M,,*00",
		"!$GPGGA,092751.000,5321.6802,N,00630.3372,W,1,8,1.03,61.7,M,55.2,M,,",
		"GPXYZ,1,2,3",
		"GPGGA,092752.000,5321.6802,N,00630.3372,W,0,0,,,M,,M,,",
		NULL};
	trl_log l;
	wh_diag d;
	assert_int_equal(parse(log_of(b), &l, &d), 0);
	assert_int_equal(l.n, 2); /* 09:27:50 and 09:27:52 (the fix-less one) */
	const trl_epoch *e = &l.e[0];
	assert_true(fabs(wh_rad2deg(e->lat_rad[0]) - (53 + 21.6802 / 60)) < 1e-12);
	assert_true(fabs(wh_rad2deg(e->lon_rad[0]) + (6 + 30.3372 / 60)) < 1e-12);
	assert_true(fabs(e->sog_mps - 10 * 1852.0 / 3600) < 1e-12);
	assert_true(fabs(wh_rad2deg(e->cog_rad) - 45) < 1e-12);
	assert_true(fabs(wh_rad2deg(e->gyro_rad) - 44.25) < 1e-12);
	assert_true(fabs(wh_rad2deg(e->r_rad_s) * 60 + 30) < 1e-9);
	assert_true(fabs(wh_rad2deg(e->helm_rad) + 10.5) < 1e-12);
	assert_true(fabs(e->rpm - 87.5) < 1e-12);
	assert_true(fabs(e->wind_mps - 20 * 1852.0 / 3600) < 1e-12 && !e->wind_true);
	assert_true(fabs(e->stw_mps - 9.5 * 1852.0 / 3600) < 1e-12);
	assert_true(fabs(l.utc0_s - (9 * 3600 + 27 * 60 + 50)) < 1e-9);
	assert_string_equal(l.date, "2026-03-14");
	assert_true(fabs(l.e[1].t_s - 2) < 1e-9);
	assert_true(isnan(l.e[1].lat_rad[0]));
	assert_int_equal(l.c.before_time, 1);
	assert_int_equal(l.c.bad_checksum, 1);
	assert_int_equal(l.c.no_checksum, 1);
	assert_int_equal(l.c.unknown, 1);
	assert_int_equal(l.c.no_fix, 1);
	assert_int_equal(l.c.sentences, 14);
	trl_log_free(&l);
	wh_diag_free(&d);
}

/* Positions the receiver did not measure are no fix: GGA quality 6
 * (estimated, dead reckoning), 7 (manual), 8 (simulator); RMC, GLL and VTG
 * with the NMEA 2.3 mode E, N, M or S.  Quality 2 (DGPS) and mode D are
 * measured. */
static void test_estimated_is_no_fix(void **state)
{
	(void)state;
	const char *b[] = {
		"GPZDA,100000.00,14,03,2026,00,00",
		"GPGGA,100000.00,5321.6802,N,00630.3372,W,6,8,1.03,61.7,M,55.2,M,,",
		"GPGGA,100001.00,5321.6802,N,00630.3372,W,7,8,1.03,61.7,M,55.2,M,,",
		"GPGGA,100002.00,5321.6802,N,00630.3372,W,8,8,1.03,61.7,M,55.2,M,,",
		"GPRMC,100003.00,A,5321.6802,N,00630.3372,W,10.0,45.0,140326,,,E",
		"GPGLL,5321.6802,N,00630.3372,W,100004.00,A,N",
		"GPGGA,100005.00,5321.6802,N,00630.3372,W,2,8,1.03,61.7,M,55.2,M,,",
		"GPVTG,45.0,T,,M,10.0,N,18.52,K,E",
		"GPRMC,100006.00,A,5321.6802,N,00630.3372,W,10.0,45.0,140326,,,D",
		NULL};
	trl_log l;
	wh_diag d;
	assert_int_equal(parse(log_of(b), &l, &d), 0);
	assert_int_equal(l.c.no_fix, 6);
	int fixes = 0;
	for (int i = 0; i < l.n; i++)
		fixes += isfinite(l.e[i].lat_rad[0]);
	assert_int_equal(fixes, 2); /* the DGPS GGA and the mode-D RMC */
	for (int i = 0; i < l.n; i++)
		assert_true(isnan(l.e[i].sog_mps) || fabs(l.e[i].t_s - 6) < 1e-9);
	trl_log_free(&l);
	wh_diag_free(&d);
}

/* A sentence without a time belongs to the epoch open when it arrives; of
 * several in one epoch (a 10 Hz gyro, a 1 Hz fix) the first is kept, the
 * nearest the epoch's time; VBW's signed speed is preferred to VHW's
 * magnitude, and a speed over ground is its talker's antenna's. */
static void test_first_of_the_epoch(void **state)
{
	(void)state;
	const char *b[] = {
		"GPZDA,100000.00,14,03,2026,00,00",
		"GPGGA,100000.00,5321.6802,N,00630.3372,W,1,8,1.03,61.7,M,55.2,M,,",
		"HEHDT,10.0,T", "HEHDT,11.0,T", "HEHDT,12.0,T",
		"AGRSA,5.0,A,,V", "AGRSA,6.0,A,,V",
		"VWVHW,,T,,M,9.5,N,17.6,K",
		"VWVBW,-0.5,0.1,A",
		"GNVTG,45.0,T,,M,10.0,N,18.52,K,A",
		"GPVTG,45.0,T,,M,11.0,N,20.37,K,A",
		NULL};
	trl_log l;
	wh_diag d;
	assert_int_equal(parse(log_of(b), &l, &d), 0);
	assert_int_equal(l.n, 1);
	const trl_epoch *e = &l.e[0];
	assert_true(fabs(wh_rad2deg(e->gyro_rad) - 10) < 1e-12);
	assert_true(fabs(wh_rad2deg(e->helm_rad) - 5) < 1e-12);
	assert_true(fabs(e->stw_mps + 0.5 * 1852.0 / 3600) < 1e-12 && !e->stw_unsigned);
	assert_true(fabs(e->sog_mps - 10 * 1852.0 / 3600) < 1e-12);
	trl_log_free(&l);
	wh_diag_free(&d);
}

/* A date that is no day of its month is a malformed sentence, not the
 * day it would run on to: 2026-02-31 is refused, 2028-02-29 taken. */
static void test_day_of_month(void **state)
{
	(void)state;
	const char *b[] = {
		"GPZDA,100000.00,31,02,2026,00,00",
		"GPZDA,100000.00,29,02,2028,00,00",
		"GPGGA,100000.00,5321.6802,N,00630.3372,W,1,8,1.03,61.7,M,55.2,M,,",
		NULL};
	trl_log l;
	wh_diag d;
	assert_int_equal(parse(log_of(b), &l, &d), 0);
	assert_int_equal(l.c.malformed, 1);
	assert_string_equal(l.date, "2028-02-29");
	trl_log_free(&l);
	wh_diag_free(&d);
}

static void test_midnight(void **state)
{
	(void)state;
	const char *b[] = {
		"GPGGA,235959.00,3500.0000,N,12900.0000,E,1,8,1.0,0,M,0,M,,",
		"GPGGA,000001.50,3500.0000,N,12900.0000,E,1,8,1.0,0,M,0,M,,",
		"GPRMC,000002.50,A,3500.0000,N,12900.0000,E,1.0,90.0,150326,,,A",
		NULL};
	trl_log l;
	wh_diag d;
	assert_int_equal(parse(log_of(b), &l, &d), 0);
	assert_int_equal(l.n, 3);
	assert_true(fabs(l.e[1].t_s - 2.5) < 1e-9);
	assert_true(fabs(l.e[2].t_s - 3.5) < 1e-9);
	assert_string_equal(l.date, ""); /* the first date is of the next day */
	trl_log_free(&l);
	wh_diag_free(&d);
}

static void test_time_back(void **state)
{
	(void)state;
	const char *b[] = {
		"GPGGA,120000.00,3500.0000,N,12900.0000,E,1,8,1.0,0,M,0,M,,",
		"GPGGA,120005.00,3500.0000,N,12900.0000,E,1,8,1.0,0,M,0,M,,",
		"GPGGA,120003.00,3500.0000,N,12900.0000,E,1,8,1.0,0,M,0,M,,",
		NULL};
	trl_log l;
	wh_diag d;
	assert_int_equal(parse(log_of(b), &l, &d), -1);
	assert_non_null(strstr(d.text, "t.nmea:3:1: time must not go back: "
				       "12:00:03.00 after 12:00:05.00 at line 2"));
	trl_log_free(&l);
	wh_diag_free(&d);
}

static void test_truncated(void **state)
{
	(void)state;
	const char *text = "$GPGGA,120000.00,3500.0000,N,12900.0000,E,1,8,1.0,0,M,0,M,,*4A\r\n"
			   "$GPGGA,1200";
	trl_log l;
	wh_diag d;
	assert_int_equal(parse(text, &l, &d), -1);
	assert_non_null(strstr(d.text, "t.nmea:2:1: the file ends inside a sentence"));
	trl_log_free(&l);
	wh_diag_free(&d);
}

/* ---- the local plane against Vincenty's inverse ---------------------------- */

/* Geodesic distance on WGS-84 (Vincenty 1975, inverse). */
static double vincenty(double p1, double l1, double p2, double l2)
{
	const double a = 6378137.0, f = 1 / 298.257223563, b = a * (1 - f);
	double L = l2 - l1, U1 = atan((1 - f) * tan(p1)), U2 = atan((1 - f) * tan(p2));
	double sU1 = sin(U1), cU1 = cos(U1), sU2 = sin(U2), cU2 = cos(U2);
	double lam = L, prev, ss, cs, sig, ca2, c2m;
	do {
		double sl = sin(lam), cl = cos(lam);
		ss = sqrt(pow(cU2 * sl, 2) + pow(cU1 * sU2 - sU1 * cU2 * cl, 2));
		cs = sU1 * sU2 + cU1 * cU2 * cl;
		sig = atan2(ss, cs);
		double sa = cU1 * cU2 * sl / ss;
		ca2 = 1 - sa * sa;
		c2m = ca2 > 0 ? cs - 2 * sU1 * sU2 / ca2 : 0; /* on the equator */
		double C = f / 16 * ca2 * (4 + f * (4 - 3 * ca2));
		prev = lam;
		lam = L + (1 - C) * f * sa *
			  (sig + C * ss * (c2m + C * cs * (-1 + 2 * c2m * c2m)));
	} while (fabs(lam - prev) > 1e-13);
	double u2 = ca2 * (a * a - b * b) / (b * b);
	double A = 1 + u2 / 16384 * (4096 + u2 * (-768 + u2 * (320 - 175 * u2)));
	double B = u2 / 1024 * (256 + u2 * (-128 + u2 * (74 - 47 * u2)));
	double ds = B * ss * (c2m + B / 4 * (cs * (-1 + 2 * c2m * c2m) -
					    B / 6 * c2m * (-3 + 4 * ss * ss) *
						    (-3 + 4 * c2m * c2m)));
	return b * A * (sig - ds);
}

static void test_plane(void **state)
{
	(void)state;
	const double lats[] = {0.0, 35.0, 60.0, -45.0};
	for (size_t k = 0; k < sizeof lats / sizeof lats[0]; k++) {
		double p0 = wh_deg2rad(lats[k]), l0 = wh_deg2rad(129.0);
		double xs[8], ys[8], ps[8], ls[8];
		for (int i = 0; i < 8; i++) {
			/* points about 10 km away in eight directions */
			double az = i * WH_PI / 4;
			ps[i] = p0 + 10000.0 / 6371000 * cos(az);
			ls[i] = l0 + 10000.0 / 6371000 * sin(az) / cos(p0);
			trl_geo_local(p0, l0, ps[i], ls[i], &xs[i], &ys[i]);
			double g = vincenty(p0, l0, ps[i], ls[i]);
			assert_true(fabs(hypot(xs[i], ys[i]) - g) < 0.1);
			/* north is north, east is east */
			assert_true(fabs(atan2(ys[i], xs[i]) - wh_wrap_pi(az)) < 0.01 ||
				    fabs(fabs(atan2(ys[i], xs[i])) - WH_PI) < 0.01);
		}
		for (int i = 0; i < 4; i++) { /* chords between two points */
			double g = vincenty(ps[i], ls[i], ps[i + 3], ls[i + 3]);
			assert_true(fabs(hypot(xs[i] - xs[i + 3], ys[i] - ys[i + 3]) - g) < 0.1);
		}
	}
}

/* ---- Appendix 6 ---------------------------------------------------------- */

/* A steady turn of radius R at yaw rate w (to starboard), turned `deg`
 * degrees from its execute at 0, in a current (cx, cy) + (ax, ay) t:
 * position of the centre in still water plus the drift. */
static void turn(meas_traj *t, double deg, double cx, double cy, double ax,
		 double ay)
{
	const double R = 500, w = 0.005;
	meas_traj_init(t, "turning_starboard");
	double end = wh_deg2rad(deg) / w;
	int n = (int)ceil(end);
	for (int i = 0; i <= n; i++) {
		double ts = i < n ? i : end;
		meas_sample s = {0};
		s.t_s = ts;
		s.x_m = R * sin(w * ts) + cx * ts + 0.5 * ax * ts * ts;
		s.y_m = R * (1 - cos(w * ts)) + cy * ts + 0.5 * ay * ts * ts;
		s.psi_rad = w * ts;
		s.u_mps = R * w;
		s.r_rad_s = w;
		meas_traj_push(t, &s);
	}
	meas_traj_add_execute(t, 0);
}

static void test_current_720(void **state)
{
	(void)state;
	meas_traj t;
	turn(&t, 720, 0.2, -0.15, 0, 0);
	const meas_traj *tt = &t;
	trl_current c;
	char why[200];
	assert_int_equal(trl_current_of(&tt, 1, &c, why, sizeof why), 0);
	/* every pair is 360 deg apart, so (A6.1) gives the current exactly
	 * (but for the interpolation of Q(t2) between samples) */
	assert_true(fabs(c.vx_mps - 0.2) < 1e-4 && fabs(c.vy_mps + 0.15) < 1e-4);
	assert_true(fabs(c.speed_mps - 0.25) < 1e-4);               /* (A6.4) */
	assert_true(fabs(wh_rad2deg(c.dir_rad) - (360 - 36.8699)) < 0.05);
	assert_true(c.rms_mps < 1e-3);                              /* (A6.5) */
	/* pairs from 180 to 360 deg: one per sample */
	assert_true(abs(c.n - (int)(WH_PI / 0.005)) <= 2);
	meas_traj_free(&t);

	turn(&t, 719, 0.2, -0.15, 0, 0);
	tt = &t;
	assert_int_equal(trl_current_of(&tt, 1, &c, why, sizeof why), -1);
	assert_string_equal(why, "turning_starboard turned 719.0 deg: the current "
				 "needs a turning circle of at least 720 deg (Appendix 6)");
	assert_int_equal(c.found, 0);
	meas_traj_free(&t);
}

static void test_current_rms(void **state)
{
	(void)state;
	/* a current growing in time, (A6.1)-(A6.5) written out here: over
	 * one turn of period P from t1, Vi = c + a (t1 + P/2) */
	const double ax = 1e-4, ay = 2e-4, w = 0.005, P = 2 * WH_PI / w;
	meas_traj t;
	turn(&t, 900, 0.1, 0.1, ax, ay);
	const meas_traj *tt = &t;
	trl_current c;
	char why[200];
	assert_int_equal(trl_current_of(&tt, 1, &c, why, sizeof why), 0);
	double sx = 0, sy = 0, s2 = 0;
	int n = 0;
	for (int i = 0; i < t.n; i++) {
		double t1 = t.s[i].t_s;
		if (t1 < WH_PI / w || t1 + P > t.s[t.n - 1].t_s + 1e-9)
			continue;
		double vx = 0.1 + ax * (t1 + P / 2), vy = 0.1 + ay * (t1 + P / 2);
		sx += vx;
		sy += vy;
		n++;
	}
	double mx = sx / n, my = sy / n;
	for (int i = 0; i < t.n; i++) {
		double t1 = t.s[i].t_s;
		if (t1 < WH_PI / w || t1 + P > t.s[t.n - 1].t_s + 1e-9)
			continue;
		double vx = 0.1 + ax * (t1 + P / 2), vy = 0.1 + ay * (t1 + P / 2);
		s2 += (vx - mx) * (vx - mx) + (vy - my) * (vy - my);
	}
	assert_true(abs(c.n - n) <= 1);
	assert_true(fabs(c.vx_mps - mx) < 1e-3 && fabs(c.vy_mps - my) < 1e-3);
	assert_true(fabs(c.rms_mps - sqrt(s2 / n)) < 1e-3);
	meas_traj_free(&t);
}

/* (A6.6) on a located log: a ship at rest in a current of 1 m/s north is
 * corrected back to rest, Q1 = Q at the segment's start, the origin. */
static void test_correction(void **state)
{
	(void)state;
	trl_log l;
	memset(&l, 0, sizeof l);
	l.n = l.cap = 100;
	l.e = calloc(100, sizeof *l.e);
	for (int i = 0; i < 100; i++) {
		trl_epoch *e = &l.e[i];
		e->t_s = i;
		e->x_m = 100 + i;
		e->y_m = 50;
		e->psi_rad = 0;
		e->gx_mps = 1;
		e->gy_mps = 0;
		e->r_rad_s = e->helm_rad = e->rpm = 0;
		e->stw_mps = e->stw_trans_mps = NAN;
	}
	trl_segment s = {.m = meas_manoeuvre_named("crash_stop"), .start_s = 10,
			 .execute_s = 20, .end_s = 90};
	snprintf(s.name, sizeof s.name, "crash_stop");
	trl_current c = {.found = 1, .vx_mps = 1, .vy_mps = 0};
	meas_traj t;
	wh_diag d;
	wh_diag_init(&d);
	assert_int_equal(trl_trajectory(&l, &s, &c, &t, &d), 0); /* at rest: stopped */
	assert_true(t.n == 81);
	for (int i = 0; i < t.n; i++) {
		assert_true(fabs(t.s[i].x_m) < 1e-12 && fabs(t.s[i].y_m) < 1e-12);
		assert_true(fabs(t.s[i].u_mps) < 1e-12);
	}
	meas_traj_free(&t);
	wh_diag_free(&d);
	free(l.e);
}

/* ---- files of the import ------------------------------------------------ */

static void test_map(void **state)
{
	(void)state;
	const char *text = "format: csv\n"
			   "columns:\n"
			   "  time: {column: t, unit: s}\n"
			   "  x: {column: n, unit: m}\n"
			   "  y: {column: e, unit: m}\n"
			   "  heading: {column: hdg}\n"
			   "  sog: {column: v, unit: knots}\n";
	trl_map m;
	wh_diag d;
	wh_diag_init(&d);
	assert_int_equal(trl_map_load_text("m.yaml", text, strlen(text), &m, &d), -1);
	assert_non_null(strstr(d.text, "m.yaml:6:12: columns.heading.unit is required"));
	assert_non_null(strstr(d.text, "m.yaml:7:26: columns.sog.unit: unknown unit 'knots' for a speed"));
	assert_null(strstr(d.text, "columns.heading is required"));
	wh_diag_free(&d);
	const char *ok = "format: csv\n"
			 "columns:\n"
			 "  time: {column: t, unit: min}\n"
			 "  lat: {column: la, unit: deg}\n"
			 "  lon: {column: lo, unit: deg}\n"
			 "  heading: {column: hdg, unit: rad}\n"
			 "  rudder: {column: rud, unit: deg, positive: port}\n";
	wh_diag_init(&d);
	assert_int_equal(trl_map_load_text("m.yaml", ok, strlen(ok), &m, &d), 0);
	assert_true(fabs(m.col[TRL_COL_TIME].scale - 60) < 1e-12);
	assert_true(fabs(m.col[TRL_COL_HEADING].scale - 1) < 1e-12);
	assert_true(m.col[TRL_COL_RUDDER].sign == -1);
	wh_diag_free(&d);
}

static void test_segments(void **state)
{
	(void)state;
	trl_log l;
	memset(&l, 0, sizeof l);
	l.n = 2;
	l.e = calloc(2, sizeof *l.e);
	l.e[1].t_s = 3600;
	l.utc0_s = 10 * 3600;
	const char *text = "trial: {date: 2026-03-14, depth: 80 m, beaufort: 3}\n"
			   "manoeuvres:\n"
			   "  - {run: turning_starboard, execute: \"10:01:00\"}\n"
			   "  - {run: zigzag_10_port, execute: 1800 s}\n"
			   "  - {run: spiral_port, execute: 2000}\n"
			   "  - {run: crash_stop, execute: 4000}\n";
	trl_plan p;
	wh_diag d;
	wh_diag_init(&d);
	assert_int_equal(trl_plan_load_text("s.yaml", text, strlen(text), &l, &p, &d), -1);
	assert_non_null(strstr(d.text, "s.yaml:5:11: manoeuvres[2].run must be a run a "
				       "trial records"));
	assert_non_null(strstr(d.text, "s.yaml:6:32: manoeuvres[3].execute must be "
				       "within the recording, 0 to 3600.0 s"));
	assert_int_equal(p.n, 2);
	assert_true(fabs(p.seg[0].execute_s - 60) < 1e-9);
	assert_true(fabs(p.seg[0].start_s - 0) < 1e-9);
	assert_true(fabs(p.seg[0].end_s - (1800 - TRL_APPROACH_S)) < 1e-9);
	assert_true(fabs(p.depth_m - 80) < 1e-9 && p.beaufort == 3);
	wh_diag_free(&d);
	free(l.e);
}

static void test_beaufort(void **state)
{
	(void)state;
	/* WMO code 1100: force 5 is 8.0 to 10.7 m/s, force 6 from 10.8 */
	assert_int_equal(trl_beaufort(0.0), 0);
	assert_int_equal(trl_beaufort(0.3), 1);
	assert_int_equal(trl_beaufort(10.7), 5);
	assert_int_equal(trl_beaufort(10.8), 6);
	assert_int_equal(trl_beaufort(8.0), 5);
	assert_int_equal(trl_beaufort(7.9), 4);
	assert_int_equal(trl_beaufort(40), 12);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_checksum),
		cmocka_unit_test(test_sentences),
		cmocka_unit_test(test_estimated_is_no_fix),
		cmocka_unit_test(test_first_of_the_epoch),
		cmocka_unit_test(test_day_of_month),
		cmocka_unit_test(test_midnight),
		cmocka_unit_test(test_time_back),
		cmocka_unit_test(test_truncated),
		cmocka_unit_test(test_plane),
		cmocka_unit_test(test_current_720),
		cmocka_unit_test(test_current_rms),
		cmocka_unit_test(test_correction),
		cmocka_unit_test(test_map),
		cmocka_unit_test(test_segments),
		cmocka_unit_test(test_beaufort),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
