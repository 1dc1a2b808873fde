/*
 * log.c - a recording read and located: antennas into the local plane,
 * the heading, the centre of gravity, and the gaps filled.
 *
 * The heading is the gyro's (HDT, THS, or the CSV's heading column) where
 * recorded, else the baseline of two antennas (stern to bow).  With both,
 * their difference is the heading check of the import summary.  The
 * centre of gravity is each antenna's position less its offset turned by
 * the heading (the mean of both antennas where there are two).  Epochs
 * before the first and after the last position are dropped; a value
 * missing between two recorded ones is interpolated linearly in time.
 * Invariants L1, L2: trials.h.
 */
#include "trials/trials.h"

#include <assert.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void trl_log_free(trl_log *l)
{
	free(l->e);
	memset(l, 0, sizeof *l);
}

trl_epoch *trl_log_push(trl_log *l, double t_s, int line)
{
	if (l->n == l->cap) {
		l->cap = l->cap ? 2 * l->cap : 1024;
		l->e = wh_xrealloc(l->e, (size_t)l->cap * sizeof *l->e);
	}
	trl_epoch *e = &l->e[l->n++];
	*e = (trl_epoch){.t_s = t_s, .line = line};
	for (int k = 0; k < TRL_MAX_ANTENNAS; k++)
		e->lat_rad[k] = e->lon_rad[k] = e->ax_m[k] = e->ay_m[k] = NAN;
	e->gx_mps = e->gy_mps = NAN;
	e->x_m = e->y_m = e->psi_rad = e->gyro_rad = NAN;
	e->sog_mps = e->cog_rad = e->stw_mps = e->stw_trans_mps = NAN;
	e->r_rad_s = e->helm_rad = e->rpm = e->wind_mps = e->wind_rad = NAN;
	return e;
}

/* Fill NANs of the field at byte offset off of every epoch by linear
 * interpolation in time (ends held).  Returns how many were finite. */
static int fill(trl_log *l, size_t off)
{
#define F(i) (*(double *)((char *)&l->e[i] + off))
	int prev = -1, found = 0;
	for (int i = 0; i < l->n; i++) {
		if (!isfinite(F(i)))
			continue;
		found++;
		if (prev < 0) {
			for (int k = 0; k < i; k++)
				F(k) = F(i);
		} else {
			double t0 = l->e[prev].t_s, t1 = l->e[i].t_s;
			for (int k = prev + 1; k < i; k++)
				F(k) = F(prev) + (F(i) - F(prev)) * (l->e[k].t_s - t0) / (t1 - t0);
		}
		prev = i;
	}
	for (int k = prev + 1; prev >= 0 && k < l->n; k++)
		F(k) = F(prev);
	return found;
#undef F
}

/* Field off of every epoch averaged over +-half_s in time (prefix sums). */
static void smooth(trl_log *l, size_t off, double half_s)
{
	double *sum = wh_xmalloc((size_t)(l->n + 1) * sizeof *sum);
	sum[0] = 0;
	for (int i = 0; i < l->n; i++)
		sum[i + 1] = sum[i] + *(double *)((char *)&l->e[i] + off);
	int a = 0, b = 0;
	for (int i = 0; i < l->n; i++) {
		while (l->e[a].t_s < l->e[i].t_s - half_s)
			a++;
		while (b < l->n && l->e[b].t_s <= l->e[i].t_s + half_s)
			b++;
		*(double *)((char *)&l->e[i] + off) = (sum[b] - sum[a]) / (b - a);
	}
	free(sum);
}

/* Add sign x the running integral (trapezoids) of the field at rate_off
 * to the field at off. */
static void add_integral(trl_log *l, size_t rate_off, size_t off, double sign)
{
#define R(i) (*(double *)((char *)&l->e[i] + rate_off))
	double a = 0;
	for (int i = 0; i < l->n; i++) {
		if (i)
			a += 0.5 * (l->e[i].t_s - l->e[i - 1].t_s) * (R(i) + R(i - 1));
		*(double *)((char *)&l->e[i] + off) += sign * a;
	}
#undef R
}

/* A heading from the antennas' baseline holds their noise over a short
 * baseline: the rate of turn's integral (ROT) plus the baseline's
 * difference from it averaged over TRL_SMOOTH_S either side, or without
 * ROT the heading averaged over TRL_SMOOTH_BARE_S either side. */
static void baseline_filter(trl_log *l)
{
	if (!l->has_rot) {
		smooth(l, offsetof(trl_epoch, psi_rad), TRL_SMOOTH_BARE_S);
		return;
	}
	size_t r = offsetof(trl_epoch, r_rad_s), p = offsetof(trl_epoch, psi_rad);
	add_integral(l, r, p, -1);
	smooth(l, p, TRL_SMOOTH_S);
	add_integral(l, r, p, 1);
}

/*
 * Without a recorded velocity: position and velocity at every epoch from a
 * least-squares parabola through the positions within TRL_FIT_S either
 * side (a local polynomial fit: unbiased for a steady acceleration, and
 * over +-15 s at 1 Hz it leaves 0.06 m/s of 3 m position noise in the
 * velocity, where a difference over +-5 s left 0.4).  Written into
 * x_m/y_m and gx/gy; the raw positions are read from a copy.
 */
static void fit_positions(trl_log *l)
{
	double *px = wh_xmalloc((size_t)l->n * sizeof *px);
	double *py = wh_xmalloc((size_t)l->n * sizeof *py);
	for (int i = 0; i < l->n; i++)
		px[i] = l->e[i].x_m, py[i] = l->e[i].y_m;
	int a = 0, b = 0;
	for (int i = 0; i < l->n; i++) {
		double ti = l->e[i].t_s;
		while (l->e[a].t_s < ti - TRL_FIT_S)
			a++;
		while (b + 1 < l->n && l->e[b + 1].t_s <= ti + TRL_FIT_S)
			b++;
		/* normal equations of x = c0 + c1 s + c2 s^2, s = t - ti */
		double S[5] = {0}, X[3] = {0}, Y[3] = {0};
		for (int j = a; j <= b; j++) {
			double s = l->e[j].t_s - ti, p = 1;
			for (int k = 0; k < 5; k++, p *= s) {
				S[k] += p;
				if (k < 3)
					X[k] += p * px[j], Y[k] += p * py[j];
			}
		}
		double M[3][3] = {{S[0], S[1], S[2]}, {S[1], S[2], S[3]},
				  {S[2], S[3], S[4]}};
		double det = wh_det3((const double (*)[3])M);
		trl_epoch *e = &l->e[i];
		if (b - a < 3 || !(fabs(det) > 1e-12 * S[0] * S[2] * S[4])) {
			/* too few points: the chord of the neighbours */
			int u = i ? i - 1 : i, w = i + 1 < l->n ? i + 1 : i;
			double dt = l->e[w].t_s - l->e[u].t_s;
			e->gx_mps = dt > 0 ? (px[w] - px[u]) / dt : 0;
			e->gy_mps = dt > 0 ? (py[w] - py[u]) / dt : 0;
			continue;
		}
		/* Cramer's rule for c0 (the position) and c1 (the velocity) */
		double c[2][2];
		for (int q = 0; q < 2; q++) {
			const double *r = q ? Y : X;
			double m0[3][3], m1[3][3];
			memcpy(m0, M, sizeof M);
			memcpy(m1, M, sizeof M);
			for (int k = 0; k < 3; k++)
				m0[k][0] = r[k], m1[k][1] = r[k];
			c[q][0] = wh_det3((const double (*)[3])m0) / det;
			c[q][1] = wh_det3((const double (*)[3])m1) / det;
		}
		e->x_m = c[0][0], e->y_m = c[1][0];
		e->gx_mps = c[0][1], e->gy_mps = c[1][1];
	}
	free(px);
	free(py);
}

/* The velocity over ground of the centre of gravity, and the positions
 * filtered by it (trials.h, trl_log_locate). */
static void ground(trl_log *l, const trl_map *map)
{
	int nv = 0;
	for (int i = 0; i < l->n; i++) {
		trl_epoch *e = &l->e[i];
		e->gx_mps = e->gy_mps = NAN;
		if (!isfinite(e->sog_mps) || !isfinite(e->cog_rad))
			continue;
		/* the offset of the antenna whose speed it is (its talker) */
		int ka = e->sog_ant < map->n_ant ? e->sog_ant : 0;
		double ox = map->n_ant ? map->ant[ka].x_m : 0;
		double oy = map->n_ant ? map->ant[ka].y_m : 0;
		int a = i ? i - 1 : i, b = i + 1 < l->n ? i + 1 : i;
		double r = isfinite(e->r_rad_s) ? e->r_rad_s
			   : (l->e[b].psi_rad - l->e[a].psi_rad) / (l->e[b].t_s - l->e[a].t_s);
		double c = cos(e->psi_rad), s = sin(e->psi_rad);
		/* the antenna's velocity less its turning about the centre */
		e->gx_mps = e->sog_mps * cos(e->cog_rad) + r * (ox * s + oy * c);
		e->gy_mps = e->sog_mps * sin(e->cog_rad) - r * (ox * c - oy * s);
		nv++;
	}
	if (nv >= l->n / 2 && nv >= 2) {
		fill(l, offsetof(trl_epoch, gx_mps));
		fill(l, offsetof(trl_epoch, gy_mps));
		/* residual of the positions from the velocity's integral */
		size_t gx = offsetof(trl_epoch, gx_mps), gy = offsetof(trl_epoch, gy_mps);
		size_t x = offsetof(trl_epoch, x_m), y = offsetof(trl_epoch, y_m);
		add_integral(l, gx, x, -1);
		add_integral(l, gy, y, -1);
		smooth(l, x, TRL_SMOOTH_S);
		smooth(l, y, TRL_SMOOTH_S);
		add_integral(l, gx, x, 1);
		add_integral(l, gy, y, 1);
		return;
	}
	fit_positions(l);
}

/* Unwrap the finite values of the angle at off (NANs kept). */
static void unwrap(trl_log *l, size_t off)
{
	double last = NAN;
	for (int i = 0; i < l->n; i++) {
		double *a = (double *)((char *)&l->e[i] + off);
		if (!isfinite(*a))
			continue;
		if (isfinite(last))
			*a = last + wh_wrap_pi(*a - last);
		last = *a;
	}
}

static int has_pos(const trl_epoch *e)
{
	for (int k = 0; k < TRL_MAX_ANTENNAS; k++)
		if (isfinite(e->ax_m[k]) && isfinite(e->ay_m[k]))
			return 1;
	return 0;
}

int trl_log_locate(trl_log *l, const trl_map *map, wh_diag *d)
{
	int n_ant = map->n_ant ? map->n_ant : 1;
	/* the plane's origin: the first fix */
	int first = -1;
	for (int i = 0; i < l->n && first < 0; i++)
		for (int k = 0; k < n_ant; k++)
			if (isfinite(l->e[i].lat_rad[k])) {
				l->lat0_rad = l->e[i].lat_rad[k];
				l->lon0_rad = l->e[i].lon_rad[k];
				first = i;
				break;
			}
	for (int i = 0; i < l->n; i++)
		for (int k = 0; k < n_ant; k++)
			if (isfinite(l->e[i].lat_rad[k]))
				trl_geo_local(l->lat0_rad, l->lon0_rad, l->e[i].lat_rad[k],
					      l->e[i].lon_rad[k], &l->e[i].ax_m[k],
					      &l->e[i].ay_m[k]);
	/* drop the epochs before the first and after the last position */
	int a = 0, b = l->n;
	while (a < b && !has_pos(&l->e[a]))
		a++;
	while (b > a && !has_pos(&l->e[b - 1]))
		b--;
	if (b - a < 2) {
		if (l->format == TRL_FMT_NMEA)
			wh_diag_error(d, l->path, 0, 0, "no position fix%s in %ld "
				      "sentences (%ld without a fix: GGA quality 0 or "
				      "an estimate, 6 to 8; RMC or GLL status V; "
				      "an estimated, manual or simulated mode)",
				      b > a ? " but one" : "", l->c.sentences, l->c.no_fix);
		else
			wh_diag_error(d, l->path, 0, 0, "fewer than two rows with a "
				      "position");
		return -1;
	}
	double t0 = l->e[a].t_s;
	memmove(l->e, l->e + a, (size_t)(b - a) * sizeof *l->e);
	l->n = b - a;
	for (int i = 0; i < l->n; i++)
		l->e[i].t_s -= t0;
	if (isfinite(l->utc0_s))
		l->utc0_s = fmod(l->utc0_s + t0, 86400.0);
	/* the heading: the gyro, else the baseline */
	l->two_antennas = n_ant == 2;
	int bow = n_ant == 2 && map->ant[1].x_m > map->ant[0].x_m;
	double sum = 0, maxd = 0;
	int nchk = 0, n_gyro = 0;
	for (int i = 0; i < l->n; i++) {
		trl_epoch *e = &l->e[i];
		double base = NAN;
		if (n_ant == 2 && isfinite(e->ax_m[0]) && isfinite(e->ax_m[1])) {
			const trl_antenna *f = &map->ant[bow], *s = &map->ant[!bow];
			double dx = e->ax_m[bow] - e->ax_m[!bow], dy = e->ay_m[bow] - e->ay_m[!bow];
			/* the baseline's own angle on the hull */
			base = atan2(dy, dx) - atan2(f->y_m - s->y_m, f->x_m - s->x_m);
		}
		e->psi_rad = isfinite(e->gyro_rad) ? e->gyro_rad : base;
		n_gyro += isfinite(e->gyro_rad);
		if (isfinite(e->gyro_rad) && isfinite(base)) {
			double diff = wh_wrap_pi(e->gyro_rad - base);
			sum += diff;
			nchk++;
			if (fabs(diff) > fabs(maxd))
				maxd = diff;
		}
	}
	l->n_heading_check = nchk;
	l->heading_check_mean_rad = nchk ? sum / nchk : NAN;
	l->heading_check_max_rad = nchk ? maxd : NAN;
	unwrap(l, offsetof(trl_epoch, psi_rad));
	if (!fill(l, offsetof(trl_epoch, psi_rad))) {
		wh_diag_error(d, l->path, 0, 0, "no heading: the recording needs HDT "
			      "or THS sentences (a heading column in a CSV), or two GPS "
			      "antennas in the map");
		return -1;
	}
	if (l->has_rot)
		fill(l, offsetof(trl_epoch, r_rad_s));
	if (n_gyro < l->n / 2)
		baseline_filter(l);
	/* the centre of gravity, from each antenna's position */
	for (int i = 0; i < l->n; i++) {
		trl_epoch *e = &l->e[i];
		double c = cos(e->psi_rad), s = sin(e->psi_rad), sx = 0, sy = 0;
		int k_n = 0;
		for (int k = 0; k < n_ant; k++) {
			if (!isfinite(e->ax_m[k]) || !isfinite(e->ay_m[k]))
				continue;
			double ox = map->n_ant ? map->ant[k].x_m : 0;
			double oy = map->n_ant ? map->ant[k].y_m : 0;
			sx += e->ax_m[k] - (ox * c - oy * s);
			sy += e->ay_m[k] - (ox * s + oy * c);
			k_n++;
		}
		e->x_m = k_n ? sx / k_n : NAN;
		e->y_m = k_n ? sy / k_n : NAN;
	}
	fill(l, offsetof(trl_epoch, x_m));
	fill(l, offsetof(trl_epoch, y_m));
	ground(l, map);
	if (l->has_helm)
		fill(l, offsetof(trl_epoch, helm_rad));
	if (l->has_rpm)
		fill(l, offsetof(trl_epoch, rpm));
	if (l->has_stw) {
		/* an epoch between two VHW readings is a magnitude too (the
		 * flag of the reading before it, or after it at the start) */
		int flag = -1;
		for (int i = 0; i < l->n; i++)
			if (isfinite(l->e[i].stw_mps)) {
				flag = l->e[i].stw_unsigned;
				break;
			}
		for (int i = 0; i < l->n; i++) {
			if (isfinite(l->e[i].stw_mps))
				flag = l->e[i].stw_unsigned;
			else if (flag >= 0)
				l->e[i].stw_unsigned = flag;
		}
		fill(l, offsetof(trl_epoch, stw_mps));
	}
	double gap = 0;
	int at = 0;
	for (int i = 1; i < l->n; i++)
		if (l->e[i].t_s - l->e[i - 1].t_s > gap) {
			gap = l->e[i].t_s - l->e[i - 1].t_s;
			at = i;
		}
	if (gap > 30)
		wh_diag_warn(d, l->path, l->e[at].line, 1, "no epoch for %.0f s before "
			     "this line: values between are interpolated", gap);
	return 0;
}

int trl_log_index(const trl_log *l, double t_s)
{
	int a = 0, b = l->n - 1;
	while (a < b) {
		int m = (a + b) / 2;
		if (l->e[m].t_s < t_s)
			a = m + 1;
		else
			b = m;
	}
	return a;
}

/* L1 and L2 of a located log. */
static int log_ok(const trl_log *l)
{
	if (l->n < 2 || l->e[0].t_s != 0)
		return 0;
	for (int i = 0; i < l->n; i++) {
		const trl_epoch *e = &l->e[i];
		if (!isfinite(e->x_m) || !isfinite(e->y_m) || !isfinite(e->psi_rad))
			return 0; /* L2 */
		if (i && !(e->t_s > l->e[i - 1].t_s))
			return 0; /* L1 */
		if (i && fabs(e->psi_rad - l->e[i - 1].psi_rad) >= WH_PI)
			return 0; /* L2 */
	}
	return 1;
}

static int ends_with(const char *s, const char *tail)
{
	size_t n = strlen(s), k = strlen(tail);
	return n >= k && !strcmp(s + n - k, tail);
}

int trl_log_read_text(const char *path, const char *text, size_t len,
		      const trl_map *map, trl_log *l, wh_diag *d)
{
	memset(l, 0, sizeof *l);
	snprintf(l->path, sizeof l->path, "%s", path);
	int fmt = map->format;
	if (fmt == TRL_FMT_AUTO)
		fmt = ends_with(path, ".csv") || ends_with(path, ".CSV") ? TRL_FMT_CSV
									 : TRL_FMT_NMEA;
	if (fmt == TRL_FMT_CSV && !map->col[TRL_COL_TIME].name[0]) {
		wh_diag_error(d, path, 0, 0, "a CSV recording needs a map of its "
			      "columns (--map MAP.yaml; docs/trials.md)");
		return -1;
	}
	int rc = fmt == TRL_FMT_CSV ? trl_csvlog_parse(path, text, len, map, l, d)
				    : trl_nmea_parse(path, text, len, map, l, d);
	if (rc == 0)
		rc = trl_log_locate(l, map, d);
	if (rc == 0 && !log_ok(l)) {
		/* a heading step of pi or more between epochs */
		for (int i = 1; i < l->n; i++)
			if (fabs(l->e[i].psi_rad - l->e[i - 1].psi_rad) >= WH_PI) {
				wh_diag_error(d, path, l->e[i].line, 1, "the heading turns "
					      "180 deg or more between two epochs: too few "
					      "samples to follow it");
				break;
			}
		rc = -1;
	}
	assert(rc != 0 || log_ok(l)); /* L1, L2 */
	return rc;
}

int trl_log_read(const char *path, const trl_map *map, trl_log *l, wh_diag *d)
{
	size_t len;
	char *text = wh_read_text(path, &len, d);
	if (!text) {
		memset(l, 0, sizeof *l);
		return -1;
	}
	int rc = trl_log_read_text(path, text, len, map, l, d);
	free(text);
	return rc;
}
