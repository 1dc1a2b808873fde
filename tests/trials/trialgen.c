/*
 * trialgen.c - a sea trial rendered as an NMEA 0183 log, for the tests of
 * `wheelhouse import` (never part of the product).
 *
 *   trialgen [options] RUN.csv ... > trial.nmea
 *
 * Each RUN.csv is a time history as `wheelhouse simulate` writes it (its
 * approach, execute and manoeuvre).  The runs are placed one after the
 * other: each starts where and on the heading where the one before ended.
 * Then the trial's instruments are simulated: a current set towards a
 * direction is added to every position and to the velocity over ground
 * from the start of the log; GPS positions get Gaussian noise (a seeded
 * generator: the same log every time); sentences are dropped or corrupted
 * (a character changed after the checksum was made) at the rates given.
 *
 * Options:
 *   -r HZ        sampling rate, 1 (default) or 0.2 ...
 *   -c KN,DEG    the current, speed and the direction it sets towards
 *   -n M         GPS noise, standard deviation per axis (m)
 *   -s SEED      the noise generator's seed (1)
 *   -d P, -x P   the probability of dropping, of corrupting a sentence
 *   -t HHMMSS    UTC at the start (100000), -D DDMMYY the date (140326)
 *   -L LAT,LON   the first position (35.0,129.0 degrees)
 *   -2 XB,XS     two antennas, XB forward and XS (negative) aft of the
 *                centre of gravity, talkers GP (bow) and GN (stern)
 *   -a XA        one antenna XA forward of the centre of gravity
 *   -N           no gyro (HDT): the heading from the antennas alone
 *   -w           speed through the water (VHW)
 *   -g FILE      also write the segments file of the runs to FILE
 *   -e S         stop S seconds after the start; -T cut the last
 *                sentence in the middle (a truncated file)
 *   -k S         time goes back by S seconds after half the -e time
 *   -F           no fix: every GGA of quality 0 (the receiver lost it)
 *
 * The projection back to latitude and longitude is WGS-84 through
 * earth-centred coordinates, each point refined until the forward
 * transform (written again here) gives its plane position to 0.1 mm.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define PI 3.14159265358979323846
#define KN 0.514444444444444
#define A_M 6378137.0
#define FL (1 / 298.257223563)

typedef struct row {
	double t, x, y, psi, u, v, r, helm, rpm;
} row;

typedef struct run {
	char name[64];
	double execute;
	row *s;
	int n;
} run;

static unsigned long long rng = 1;
static double uniform(void)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return ((rng >> 11) + 0.5) / 9007199254740992.0;
}
static double gauss(void)
{
	return sqrt(-2 * log(uniform())) * cos(2 * PI * uniform());
}

static int read_run(const char *path, run *r)
{
	FILE *f = fopen(path, "r");
	if (!f)
		return -1;
	char line[1024];
	int cap = 0;
	memset(r, 0, sizeof *r);
	while (fgets(line, sizeof line, f)) {
		char *m = strstr(line, "manoeuvre: ");
		if (line[0] == '#' && m)
			sscanf(m + 11, "%63s", r->name);
		m = strstr(line, "execute times (s):");
		if (line[0] == '#' && m)
			r->execute = strtod(m + 18, NULL);
		if (line[0] < '0' || line[0] > '9')
			continue;
		if (r->n == cap) {
			cap = cap ? 2 * cap : 4096;
			r->s = realloc(r->s, (size_t)cap * sizeof *r->s);
		}
		row *w = &r->s[r->n];
		if (sscanf(line, "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &w->t, &w->x, &w->y,
			   &w->psi, &w->u, &w->v, &w->r, &w->helm, &w->rpm) == 9)
			r->n++;
	}
	fclose(f);
	if (r->n < 2)
		return -1;
	/* 30 s more, extrapolated from the last two rows: a log goes on after
	 * a manoeuvre's last figure (a crash stop's speed through zero) */
	r->s = realloc(r->s, (size_t)(r->n + 30) * sizeof *r->s);
	row p = r->s[r->n - 2], q = r->s[r->n - 1];
	for (int k = 1; k <= 30; k++) {
		row *w = &r->s[r->n + k - 1];
		double fr = k / (q.t - p.t);
		double *pw = &w->t;
		const double *pp = &p.t, *pq = &q.t;
		for (int i = 0; i < 9; i++)
			pw[i] = pq[i] + fr * (pq[i] - pp[i]);
		w->x = q.x + k * (q.u * cos(q.psi * PI / 180) - q.v * sin(q.psi * PI / 180));
		w->y = q.y + k * (q.u * sin(q.psi * PI / 180) + q.v * cos(q.psi * PI / 180));
		w->t = q.t + k;
		w->helm = q.helm;
		w->rpm = q.rpm;
	}
	r->n += 30;
	return 0;
}

/* Linear interpolation of run r at time t. */
static row at(const run *r, double t)
{
	int a = 0, b = r->n - 1;
	while (b - a > 1) {
		int m = (a + b) / 2;
		if (r->s[m].t <= t)
			a = m;
		else
			b = m;
	}
	const row *p = &r->s[a], *q = &r->s[b];
	double f = q->t > p->t ? (t - p->t) / (q->t - p->t) : 0;
	f = f < 0 ? 0 : f > 1 ? 1 : f;
	row o;
	double *po = &o.t;
	const double *pp = &p->t, *pq = &q->t;
	for (int i = 0; i < 9; i++)
		po[i] = pp[i] + f * (pq[i] - pp[i]);
	return o;
}

static void ecef(double lat, double lon, double h, double o[3])
{
	double e2 = FL * (2 - FL), s = sin(lat), nu = A_M / sqrt(1 - e2 * s * s);
	o[0] = (nu + h) * cos(lat) * cos(lon);
	o[1] = (nu + h) * cos(lat) * sin(lon);
	o[2] = (nu * (1 - e2) + h) * s;
}

static void forward(double lat0, double lon0, double lat, double lon, double *n,
		    double *e)
{
	double o[3], p[3];
	ecef(lat0, lon0, 0, o);
	ecef(lat, lon, 0, p);
	double d[3] = {p[0] - o[0], p[1] - o[1], p[2] - o[2]};
	*e = -sin(lon0) * d[0] + cos(lon0) * d[1];
	*n = -sin(lat0) * cos(lon0) * d[0] - sin(lat0) * sin(lon0) * d[1] +
	     cos(lat0) * d[2];
}

/* (north, east) to latitude and longitude: a first guess from the
 * earth-centred point, refined by the forward transform. */
static void inverse(double lat0, double lon0, double n, double e, double *lat,
		    double *lon)
{
	double e2 = FL * (2 - FL);
	double o[3];
	ecef(lat0, lon0, 0, o);
	double p[3] = {o[0] - sin(lon0) * e - sin(lat0) * cos(lon0) * n,
		       o[1] + cos(lon0) * e - sin(lat0) * sin(lon0) * n, o[2] + cos(lat0) * n};
	*lon = atan2(p[1], p[0]);
	double rho = hypot(p[0], p[1]);
	*lat = atan2(p[2], rho * (1 - e2));
	for (int i = 0; i < 5; i++) {
		double s = sin(*lat), nu = A_M / sqrt(1 - e2 * s * s);
		*lat = atan2(p[2] + e2 * nu * s, rho);
	}
	for (int i = 0; i < 10; i++) {
		double fn, fe;
		forward(lat0, lon0, *lat, *lon, &fn, &fe);
		if (hypot(fn - n, fe - e) < 1e-4)
			break;
		*lat += (n - fn) / 6367000.0;
		*lon += (e - fe) / (6367000.0 * cos(*lat));
	}
}

static double drop_p, corrupt_p;
static int stop_cut;

/* One sentence: checksum made, then maybe dropped or corrupted. */
static void emit(const char *body)
{
	if (uniform() < drop_p)
		return;
	unsigned x = 0;
	for (const char *p = body; *p; p++)
		x ^= (unsigned char)*p;
	char s[256];
	snprintf(s, sizeof s, "$%s*%02X", body, x);
	if (uniform() < corrupt_p) {
		size_t k = 7 + (size_t)(uniform() * (double)(strlen(s) - 10));
		s[k] = s[k] == '1' ? '7' : '1';
	}
	printf("%s\r\n", s);
}

static void latlon(double lat, double lon, char *out, size_t n)
{
	double la = fabs(lat) * 180 / PI, lo = fabs(lon) * 180 / PI;
	double lam = (la - floor(la)) * 60, lom = (lo - floor(lo)) * 60;
	snprintf(out, n, "%02d%08.5f,%c,%03d%08.5f,%c", (int)floor(la), lam,
		 lat < 0 ? 'S' : 'N', (int)floor(lo), lom, lon < 0 ? 'W' : 'E');
}

/* Days from 1970-01-01 of a civil date, and back (proleptic Gregorian;
 * H. Hinnant's algorithms). */
static long days_from_civil(int y, int m, int d)
{
	y -= m <= 2;
	long era = (y >= 0 ? y : y - 399) / 400;
	long yoe = y - era * 400;
	long doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
	long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
	return era * 146097 + doe - 719468;
}

static void civil_from_days(long z, int *y, int *m, int *d)
{
	z += 719468;
	long era = (z >= 0 ? z : z - 146096) / 146097;
	long doe = z - era * 146097;
	long yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
	long doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
	long mp = (5 * doy + 2) / 153;
	*d = (int)(doy - (153 * mp + 2) / 5 + 1);
	*m = (int)(mp < 10 ? mp + 3 : mp - 9);
	*y = (int)(yoe + era * 400 + (*m <= 2));
}

/* DDMMYY plus `days`. */
static void date_after(const char *ddmmyy, long days, int *dd, int *mo, int *yy)
{
	int d = (ddmmyy[0] - '0') * 10 + (ddmmyy[1] - '0');
	int m = (ddmmyy[2] - '0') * 10 + (ddmmyy[3] - '0');
	int y = 2000 + (ddmmyy[4] - '0') * 10 + (ddmmyy[5] - '0');
	civil_from_days(days_from_civil(y, m, d) + days, yy, mo, dd);
}

int main(int argc, char **argv)
{
	double hz = 1, cur_kn = 0, cur_deg = 0, noise = 0, lat0d = 35, lon0d = 129;
	double xb = NAN, xs = NAN, xa = 0, stop_s = INFINITY, back_s = 0;
	int t0 = 100000, gyro = 1, stw = 0, nofix = 0, ch;
	const char *date = "140326", *segfile = NULL;
	while ((ch = getopt(argc, argv, "r:c:n:s:d:x:t:D:L:2:a:Nwg:e:Tk:F")) != -1) {
		switch (ch) {
		case 'r': hz = atof(optarg); break;
		case 'c': sscanf(optarg, "%lf,%lf", &cur_kn, &cur_deg); break;
		case 'n': noise = atof(optarg); break;
		case 's': rng = strtoull(optarg, NULL, 10) * 2654435761u + 1; break;
		case 'd': drop_p = atof(optarg); break;
		case 'x': corrupt_p = atof(optarg); break;
		case 't': t0 = atoi(optarg); break;
		case 'D': date = optarg; break;
		case 'L': sscanf(optarg, "%lf,%lf", &lat0d, &lon0d); break;
		case '2': sscanf(optarg, "%lf,%lf", &xb, &xs); break;
		case 'a': xa = atof(optarg); break;
		case 'N': gyro = 0; break;
		case 'w': stw = 1; break;
		case 'g': segfile = optarg; break;
		case 'e': stop_s = atof(optarg); break;
		case 'T': stop_cut = 1; break;
		case 'k': back_s = atof(optarg); break;
		case 'F': nofix = 1; break;
		default:
			fprintf(stderr, "usage: trialgen [options] RUN.csv ...\n");
			return 64;
		}
	}
	int nr = argc - optind;
	if (nr < 1 || !(hz > 0)) {
		fprintf(stderr, "usage: trialgen [options] RUN.csv ...\n");
		return 64;
	}
	run *runs = calloc((size_t)nr, sizeof *runs);
	for (int i = 0; i < nr; i++)
		if (read_run(argv[optind + i], &runs[i]) < 0) {
			fprintf(stderr, "trialgen: cannot read %s\n", argv[optind + i]);
			return 66;
		}
	FILE *seg = segfile ? fopen(segfile, "w") : NULL;
	if (seg)
		fprintf(seg, "# the runs of a trialgen log\ntrial:\n  date: 20%c%c-%c%c-%c%c\n"
			"  place: \"test area, %.3f N %.3f E\"\n  depth: 120 m\n  sea_state: 2\n"
			"  beaufort: 3\nmanoeuvres:\n", date[4], date[5], date[2], date[3],
			date[0], date[1], lat0d, lon0d);
	double lat0 = lat0d * PI / 180, lon0 = lon0d * PI / 180;
	double cx = cur_kn * KN * cos(cur_deg * PI / 180), cy = cur_kn * KN * sin(cur_deg * PI / 180);
	double dt = 1 / hz, T = 0, X = 0, Y = 0, PSI = 0;
	int first = 1;
	long k_total = 0;
	for (int i = 0; i < nr; i++) {
		const run *r = &runs[i];
		double span = r->s[r->n - 1].t;
		if (seg)
			fprintf(seg, "  - {run: %s, execute: %.3f s}\n", r->name, T + r->execute);
		double c = cos(PSI), s = sin(PSI);
		row end = at(r, span);
		for (double tr = 0; tr <= span + 1e-9; tr += dt, k_total++) {
			double tl = T + tr;
			if (tl > stop_s)
				goto done;
			row w = at(r, tr);
			double psi = w.psi * PI / 180 + PSI;
			/* the run's frame turned onto the heading it starts on */
			double xw = X + c * w.x - s * w.y, yw = Y + s * w.x + c * w.y;
			double xg = xw + cx * tl, yg = yw + cy * tl;
			double vx = w.u * cos(psi) - w.v * sin(psi) + cx;
			double vy = w.u * sin(psi) + w.v * cos(psi) + cy;
			int two = isfinite(xb);
			double tt = tl - (back_s > 0 && tl > stop_s / 2 ? back_s : 0);
			int sec = (t0 / 10000) * 3600 + (t0 / 100 % 100) * 60 + t0 % 100;
			double ut = fmod(sec + tt, 86400.0);
			char tod[16], body[200], pos[64];
			snprintf(tod, sizeof tod, "%02d%02d%05.2f", (int)(ut / 3600),
				 (int)fmod(ut / 60, 60), fmod(ut, 60));
			if (first || fmod(tl, 60) < dt / 2) {
				/* the date of this second: the start's, plus the
				 * midnights passed */
				int dd, mo, yy;
				date_after(date, (long)floor((sec + tt) / 86400.0), &dd, &mo, &yy);
				snprintf(body, sizeof body, "GPZDA,%s,%02d,%02d,%04d,00,00", tod,
					 dd, mo, yy);
				emit(body);
				first = 0;
			}
			for (int a = 0; a < (two ? 2 : 1); a++) {
				double off = two ? (a ? xs : xb) : xa;
				double an = xg + off * cos(psi) + noise * gauss();
				double ae = yg + off * sin(psi) + noise * gauss();
				double lat, lon;
				inverse(lat0, lon0, an, ae, &lat, &lon);
				latlon(lat, lon, pos, sizeof pos);
				snprintf(body, sizeof body, "%sGGA,%s,%s,%s,15.0,M,27.0,M,,",
					 a ? "GN" : "GP", tod, pos, nofix ? "0,00,99.9" : "1,12,0.7");
				emit(body);
			}
			/* VTG is the first antenna's: the centre's velocity and the
			 * antenna's turning about it */
			double o0 = two ? xb : xa, rr = w.r;
			double avx = vx - rr * o0 * sin(psi), avy = vy + rr * o0 * cos(psi);
			double sog = hypot(avx, avy) / KN + 0.02 * gauss();
			double cog = fmod(atan2(avy, avx) * 180 / PI + 0.2 * gauss() + 720, 360);
			snprintf(body, sizeof body, "GPVTG,%.2f,T,,M,%.3f,N,%.3f,K,A", cog, sog,
				 sog * 1.852);
			emit(body);
			double hdg = fmod(psi * 180 / PI + 3600, 360);
			if (gyro) {
				snprintf(body, sizeof body, "HEHDT,%.2f,T", hdg);
				emit(body);
			}
			snprintf(body, sizeof body, "TIROT,%.2f,A", w.r * 180 / PI * 60);
			emit(body);
			snprintf(body, sizeof body, "AGRSA,%.2f,A,,V", w.helm);
			emit(body);
			snprintf(body, sizeof body, "ERRPM,S,1,%.1f,100.0,A", w.rpm);
			emit(body);
			if (stw) {
				snprintf(body, sizeof body, "VWVHW,%.2f,T,,M,%.3f,N,%.3f,K", hdg,
					 w.u / KN, w.u / KN * 1.852);
				emit(body);
			}
			if (k_total % 5 == 0) {
				/* a true wind of 8 kn from 200 deg, as the ship feels it */
				double wd = 200 * PI / 180, ws = 8 * KN;
				double ax = -ws * cos(wd) - vx, ay = -ws * sin(wd) - vy;
				double from = atan2(-ay, -ax) - psi;
				double rel = fmod(from * 180 / PI + 7200, 360);
				snprintf(body, sizeof body, "WIMWV,%.1f,R,%.2f,N,A", rel,
					 hypot(ax, ay) / KN);
				emit(body);
			}
		}
		/* the next run starts one step on, from where this one ended */
		double ex = X + c * end.x - s * end.y, ey = Y + s * end.x + c * end.y;
		PSI += end.psi * PI / 180;
		X = ex + end.u * dt * cos(PSI);
		Y = ey + end.u * dt * sin(PSI);
		T += span + dt;
	}
done:
	if (stop_cut) /* a sentence cut in the middle, no end of line */
		printf("$GPGGA,1200");
	if (seg)
		fclose(seg);
	for (int i = 0; i < nr; i++)
		free(runs[i].s);
	free(runs);
	return 0;
}
