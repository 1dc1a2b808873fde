/*
 * segment.c - the manoeuvres of a recording: listed in a segments file, or
 * found from the rudder and the shaft.
 *
 * A trial log holds many manoeuvres, each an approach, an execute and what
 * follows until the next approach.  The segments file (--segments) lists
 * them by run name and execute time, a number of seconds from the first
 * epoch or a UTC time of day "hh:mm:ss"; it also holds the conditions of
 * the trial (Section 4/2: depth, sea state, Beaufort) and its date and
 * place (docs/trials.md "Segments").  Without one, trl_detect finds:
 *   - an execute where the rudder leaves its approach angle (the median of
 *     the approach) by more than the threshold, timed back to where the
 *     rudder began to move; a rudder that reverses about the approach
 *     angle is a zig-zag (10/10 or 20/20, by the angle it holds), one that
 *     stays over is a turning circle;
 *   - a crash stop where the shaft slows by more than 10 % and goes on
 *     to astern, executed where its speed began to fall.
 * A manoeuvre ends when the rudder has been back at its approach angle for
 * the approach time (the next approach), when the shaft goes ahead again
 * after a crash stop, or at the end of the log.
 */
#include "trials/trials.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const top_keys[] = {"trial", "approach", "helm_threshold",
				       "manoeuvres", NULL};
static const char *const trial_keys[] = {"date", "place", "depth", "sea_state",
					 "beaufort", "remarks", NULL};
static const char *const item_keys[] = {"run", "execute", "end", NULL};

void trl_plan_default(trl_plan *p)
{
	memset(p, 0, sizeof *p);
	p->approach_s = TRL_APPROACH_S;
	p->helm_threshold_rad = wh_deg2rad(TRL_HELM_THRESHOLD_DEG);
	p->depth_m = NAN;
	p->sea_state = p->beaufort = -1;
}

/* Is row m a manoeuvre a trial records as one run? */
static int recordable(const meas_manoeuvre *m)
{
	return m->kind == MEAS_TURNING || m->kind == MEAS_ZIGZAG ||
	       m->kind == MEAS_PULLOUT || m->kind == MEAS_WILLIAMSON ||
	       m->kind == MEAS_CRASH_STOP;
}

typedef struct plan_ctx {
	trl_plan *p;
	const trl_log *log;
} plan_ctx;

/* A time of the log: seconds from its start, or "hh:mm:ss" UTC. */
static int read_time(const wh_ysect *s, const char *key, const trl_log *log,
		     double *out)
{
	wh_ynode *v = wh_yaml_value(s, key, 0);
	*out = NAN;
	if (!v)
		return 0;
	const char *txt = wh_yaml_scalar(v, NULL);
	if (txt && strchr(txt, ':')) {
		int h, m;
		double sec;
		char tail;
		if (sscanf(txt, "%d:%d:%lf%c", &h, &m, &sec, &tail) != 3 || h < 0 ||
		    h > 23 || m < 0 || m > 59 || sec < 0 || sec >= 60) {
			wh_yaml_err(s, v, key, " must be a time hh:mm:ss (UTC) or "
				    "seconds from the start (got '%s')", txt);
			return -1;
		}
		if (!isfinite(log->utc0_s)) {
			wh_yaml_err(s, v, key, " is a time of day, but the recording "
				    "has no UTC time: give seconds from its start");
			return -1;
		}
		double t = 3600.0 * h + 60.0 * m + sec - log->utc0_s;
		if (t < -43200)
			t += 86400; /* past midnight */
		*out = t;
		return 0;
	}
	return wh_yaml_read_num(s, key, v, WH_DIM_TIME, "s", out);
}

static void load_root(wh_ydoc *doc, void *obj)
{
	plan_ctx *x = obj;
	trl_plan *p = x->p;
	const trl_log *log = x->log;
	wh_ysect top, tr;
	if (wh_yaml_open_root(&top, doc, top_keys, "a segments file needs "
			      "manoeuvres", "a segments file must be a mapping "
			      "(trial, approach, manoeuvres)") < 0)
		return;
	if (wh_yaml_child(&top, "trial", 0, trial_keys, &tr) == 0) {
		wh_yaml_str(&tr, "date", 0, p->date, sizeof p->date);
		wh_yaml_str(&tr, "place", 0, p->place, sizeof p->place);
		wh_yaml_str(&tr, "remarks", 0, p->remarks, sizeof p->remarks);
		wh_ynum depth = {"depth", WH_DIM_LENGTH, "m", WH_YGT, 0, 0};
		wh_yaml_num(&tr, &depth, &p->depth_m);
		wh_ynum ss = {"sea_state", WH_DIM_NONE, NULL, WH_YINT | WH_YGE | WH_YLE,
			      0, 9};
		wh_ynum bf = {"beaufort", WH_DIM_NONE, NULL, WH_YINT | WH_YGE | WH_YLE,
			      0, 12};
		double v = NAN;
		if (wh_yaml_num(&tr, &ss, &v) && isfinite(v))
			p->sea_state = (int)v;
		v = NAN;
		if (wh_yaml_num(&tr, &bf, &v) && isfinite(v))
			p->beaufort = (int)v;
	}
	wh_ynum ap = {"approach", WH_DIM_TIME, "s", WH_YGT | WH_YLE, 0, 3600};
	wh_yaml_num(&top, &ap, &p->approach_s);
	wh_ynum th = {"helm_threshold", WH_DIM_ANGLE, "deg", WH_YGT | WH_YLE, 0, 20};
	wh_yaml_num(&top, &th, &p->helm_threshold_rad);
	wh_ynode *seq = wh_yaml_seq(&top, "manoeuvres", 1, "manoeuvres");
	if (!seq)
		return;
	size_t n = wh_yaml_len(seq);
	if (n > TRL_MAX_SEGMENTS) {
		wh_yaml_err(&top, seq, "manoeuvres", " must list at most %d (got %zu)",
			    TRL_MAX_SEGMENTS, n);
		return;
	}
	double span = log->e[log->n - 1].t_s;
	for (size_t i = 0; i < n; i++) {
		wh_ysect it;
		wh_ynode *node = wh_yaml_item(doc, seq, i);
		if (wh_yaml_open_item(&it, &top, "manoeuvres", i, node, item_keys) < 0)
			continue;
		trl_segment *s = &p->seg[p->n];
		memset(s, 0, sizeof *s);
		s->line = wh_yaml_line(node);
		wh_ynode *rn = wh_yaml_str(&it, "run", 1, s->name, sizeof s->name);
		int ok = rn != NULL;
		if (rn && (meas_run_parse(s->name, &s->m, &s->side, &s->param_rad) < 0 ||
			   !recordable(s->m))) {
			wh_yaml_err(&it, rn, "run", " must be a run a trial records: "
				    "turning_starboard, turning_port, zigzag_10_starboard, "
				    "zigzag_10_port, zigzag_20_starboard, zigzag_20_port, "
				    "pullout_starboard, pullout_port, williamson_starboard, "
				    "williamson_port or crash_stop (got '%s')", s->name);
			ok = 0;
		}
		if (read_time(&it, "execute", log, &s->execute_s) < 0)
			ok = 0;
		else if (!isfinite(s->execute_s)) {
			wh_yaml_err(&it, NULL, "execute", " is required");
			ok = 0;
		} else if (s->execute_s < 0 || s->execute_s >= span) {
			wh_yaml_err(&it, wh_yaml_value(&it, "execute", 0), "execute",
				    " must be within the recording, 0 to %.1f s from its "
				    "start (got %.1f s)", span, s->execute_s);
			ok = 0;
		}
		if (read_time(&it, "end", log, &s->end_s) < 0)
			ok = 0;
		if (ok && i && p->n && s->execute_s <= p->seg[p->n - 1].execute_s) {
			wh_yaml_err(&it, wh_yaml_value(&it, "execute", 0), "execute",
				    " must be after the execute of the manoeuvre before "
				    "(%.1f s)", p->seg[p->n - 1].execute_s);
			ok = 0;
		}
		if (ok)
			p->n++;
	}
	/* starts and ends: from the end of the one before to the next's approach */
	for (int i = 0; i < p->n; i++) {
		trl_segment *s = &p->seg[i];
		double prev_end = i ? p->seg[i - 1].end_s : 0;
		if (!isfinite(s->end_s))
			s->end_s = i + 1 < p->n ? fmax(s->execute_s, p->seg[i + 1].execute_s -
								   p->approach_s)
						: span;
		s->start_s = fmax(prev_end, s->execute_s - p->approach_s);
		if (s->start_s > s->execute_s)
			s->start_s = fmax(0, s->execute_s - p->approach_s);
	}
}

int trl_plan_load_text(const char *path, const char *text, size_t len,
		       const trl_log *log, trl_plan *p, wh_diag *d)
{
	trl_plan_default(p);
	snprintf(p->path, sizeof p->path, "%s", path);
	plan_ctx x = {p, log};
	return wh_yaml_load(path, text, len, "a segments file", d, load_root, &x);
}

int trl_plan_load(const char *path, const trl_log *log, trl_plan *p,
		  wh_diag *d)
{
	return trl_plan_load_text(path, NULL, 0, log, p, d);
}

/* ---- detection ----------------------------------------------------------- */

static int by_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

/* The median of field off over epochs [i0, i1). */
static double median(const trl_log *l, int i0, int i1, size_t off)
{
	int n = i1 - i0;
	if (n <= 0)
		return NAN;
	double *v = wh_xmalloc((size_t)n * sizeof *v);
	for (int i = 0; i < n; i++)
		v[i] = *(const double *)((const char *)&l->e[i0 + i] + off);
	qsort(v, (size_t)n, sizeof *v, by_double);
	double m = v[n / 2];
	free(v);
	return m;
}

/* Back from epoch i to where the value at off began to move (monotonic). */
static int movement_start(const trl_log *l, int i, int lo, size_t off)
{
#define V(k) (*(const double *)((const char *)&l->e[k] + off))
	double dir = wh_sign(V(i) - V(i > lo ? i - 1 : i));
	while (i > lo && dir != 0 && (V(i) - V(i - 1)) * dir > 1e-4)
		i--;
	return i;
#undef V
}

int trl_detect(const trl_log *l, trl_plan *p, wh_diag *d)
{
	p->n = 0;
	if (!l->has_helm) {
		wh_diag_error(d, l->path, 0, 0, "no rudder angle (RSA) to find the "
			      "manoeuvres from: give them in a segments file "
			      "(--segments)");
		return 0;
	}
	double thr = p->helm_threshold_rad, ap = p->approach_s;
	size_t oh = offsetof(trl_epoch, helm_rad), orpm = offsetof(trl_epoch, rpm);
	int i = trl_log_index(l, fmin(ap, l->e[l->n - 1].t_s / 2));
	while (i < l->n - 1 && p->n < TRL_MAX_SEGMENTS) {
		int i0 = trl_log_index(l, l->e[i].t_s - ap);
		if (p->n && i0 < trl_log_index(l, p->seg[p->n - 1].end_s))
			i0 = trl_log_index(l, p->seg[p->n - 1].end_s); /* not the last one */
		double h0 = median(l, i0, i + 1, oh);
		double n0 = l->has_rpm ? median(l, i0, i + 1, orpm) : NAN;
		/* the next event: rudder off its approach angle, or the shaft
		 * reversing */
		int j = i + 1, kind = 0;
		/* a scan for astern from j that failed at fail_q: one from a
		 * later j below it, at no more rpm, fails there too (no
		 * rescanning a long slow stretch: linear, not quadratic) */
		int fail_q = -1;
		double fail_rpm = -INFINITY;
		for (; j < l->n; j++) {
			if (fabs(l->e[j].helm_rad - h0) > thr) {
				kind = 1;
				break;
			}
			if (n0 > 0 && l->e[j].rpm < 0.9 * n0 &&
			    !(j < fail_q && l->e[j].rpm <= fail_rpm)) {
				/* the shaft slowing: a crash stop if it goes astern */
				int q = j;
				while (q < l->n && l->e[q].rpm >= 0 && l->e[q].rpm <= l->e[j].rpm + 1)
					q++;
				if (q < l->n && l->e[q].rpm < 0) {
					kind = 2;
					break;
				}
				fail_q = q;
				fail_rpm = l->e[j].rpm;
			}
		}
		if (!kind)
			break;
		trl_segment *s = &p->seg[p->n];
		memset(s, 0, sizeof *s);
		int ex = movement_start(l, j, i0, kind == 1 ? oh : orpm);
		s->execute_s = l->e[ex].t_s;
		s->line = l->e[ex].line;
		s->start_s = fmax(p->n ? p->seg[p->n - 1].end_s : 0, s->execute_s - ap);
		int k = j, end = l->n - 1, reversals = 0;
		double side = 0, peak = 0;
		if (kind == 2) {
			while (k < l->n && l->e[k].rpm >= 0)
				k++; /* to astern */
			while (k < l->n && !(l->e[k].rpm > 0))
				k++; /* until ahead again */
			end = k < l->n ? k - 1 : l->n - 1;
			s->m = meas_manoeuvre_named("crash_stop");
		} else {
			side = wh_sign(l->e[j].helm_rad - h0);
			double cur = side, back = NAN;
			for (; k < l->n; k++) {
				double dh = l->e[k].helm_rad - h0;
				if (fabs(dh) > peak)
					peak = fabs(dh);
				if (fabs(dh) > thr && wh_sign(dh) != cur) {
					cur = wh_sign(dh);
					reversals++;
				}
				if (fabs(dh) <= thr) {
					if (!isfinite(back))
						back = l->e[k].t_s;
					if (l->e[k].t_s - back >= ap)
						break;
				} else {
					back = NAN;
				}
			}
			end = isfinite(back) ? trl_log_index(l, back) : l->n - 1;
			if (reversals) {
				/* the zig-zag row nearest the angle held */
				const meas_manoeuvre *best = NULL;
				for (int r = 0; r < meas_n_manoeuvres; r++) {
					const meas_manoeuvre *m = &meas_manoeuvres[r];
					if (m->kind == MEAS_ZIGZAG &&
					    (!best || fabs(m->param_deg - wh_rad2deg(peak)) <
							      fabs(best->param_deg - wh_rad2deg(peak))))
						best = m;
				}
				s->m = best;
			} else {
				s->m = meas_manoeuvre_named("turning");
			}
		}
		s->side = kind == 1 ? side : 0;
		s->param_rad = wh_deg2rad(s->m->param_deg);
		meas_run_name(s->m, s->side, 0, NULL, s->name, sizeof s->name);
		s->end_s = l->e[end].t_s;
		/* one run of each name: a repeat is warned of and dropped */
		int same = 0;
		for (int q = 0; q < p->n; q++)
			if (!strcmp(p->seg[q].name, s->name))
				same++;
		if (same) {
			wh_diag_warn(d, l->path, s->line, 1, "a second %s: only the first "
				     "is used", s->name);
		} else {
			p->n++;
		}
		i = end > j ? end : j; /* on past this one */
		if (kind == 2 && k >= l->n)
			break;
	}
	return p->n;
}
