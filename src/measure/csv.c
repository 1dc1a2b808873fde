/*
 * csv.c - a Trajectory as a CSV time history, written by `simulate` and
 * read back by `poster -r` (and by the sea-trial importer): the file
 * format of docs/results-json.md "CSV time histories".
 *
 * The header is commented (#) and says what the file is: vessel,
 * condition and manoeuvre, the frame, every column and unit, and the
 * execute times; then one row per sample.  Numbers are fixed-point in the
 * C locale (wh_fmt_fixed), so the file is the same on every machine.
 */
#include "measure/measure.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CSV_COLUMNS "t_s,x_m,y_m,heading_deg,u_mps,v_mps,r_rad_s,rudder_deg,rpm"

/* One number with `dec` decimals and its separator; "-0.000" is "0.000". */
static void csv_field(wh_buf *b, double x, int dec, char sep)
{
	char tmp[64];
	wh_fmt_fixed(tmp, sizeof tmp, x, dec); /* C locale, no "-0.000" */
	wh_buf_add(b, tmp, strlen(tmp));
	wh_buf_add(b, &sep, 1);
}

char *meas_csv_write(const meas_traj *t, const char *vessel,
		     const char *condition, const char *run, double x_bow_m,
		     double x_stern_m)
{
	wh_buf b = {0};
	wh_buf_printf(&b, "# wheelhouse %s time history\n", WH_VERSION);
	wh_buf_printf(&b, "# vessel: \"%s\"; condition: \"%s\"; manoeuvre: %s\n",
		      vessel, condition, run);
	wh_buf_printf(&b, "# frame: x north, y east (m, origin at the start of "
			  "the approach); heading clockwise from north\n");
	wh_buf_printf(&b, "# columns: t_s time (s); x_m, y_m position of the "
			  "centre of gravity (m); heading_deg (deg, continuous); "
			  "u_mps surge, v_mps sway (+ starboard) (m/s); r_rad_s "
			  "yaw rate (+ starboard) (rad/s); rudder_deg helm angle "
			  "(deg, + starboard); rpm shaft speed (1/min); "
			  "speed_kn speed through the water (kn); x_bow_m, "
			  "y_bow_m, x_stern_m, y_stern_m the ends of the hull "
			  "(m)\n");
	wh_buf_printf(&b, "# execute times (s):");
	for (int i = 0; i < t->n_execute; i++)
		wh_buf_printf(&b, " %.3f", t->execute_s[i]);
	wh_buf_printf(&b, "\n");
	wh_buf_printf(&b, CSV_COLUMNS ",speed_kn,x_bow_m,y_bow_m,x_stern_m,"
			  "y_stern_m\n");
	double *xb = wh_xcalloc((size_t)(t->n ? t->n : 1) * 4, sizeof *xb);
	double *yb = xb + t->n, *xs = yb + t->n, *ys = xs + t->n;
	meas_point_track(t, x_bow_m, xb, yb);
	meas_point_track(t, x_stern_m, xs, ys);
	for (int i = 0; i < t->n; i++) {
		const meas_sample *s = &t->s[i];
		double row[14] = {s->t_s, s->x_m, s->y_m, wh_rad2deg(s->psi_rad),
				  s->u_mps, s->v_mps, s->r_rad_s,
				  wh_rad2deg(s->helm_rad), s->rpm,
				  wh_mps2kn(hypot(s->u_mps, s->v_mps)), xb[i], yb[i],
				  xs[i], ys[i]};
		static const int dec[14] = {3, 3, 3, 4, 5, 5, 7, 4, 3, 4, 3, 3, 3, 3};
		for (int k = 0; k < 14; k++)
			csv_field(&b, row[k], dec[k], k == 13 ? '\n' : ',');
	}
	free(xb);
	return b.data;
}

int meas_csv_read(const char *path, meas_traj *t, char *name, size_t name_n,
		  wh_diag *d)
{
	meas_traj_init(t, "");
	name[0] = 0;
	FILE *f = fopen(path, "r");
	if (!f) {
		wh_diag_error(d, path, 0, 0, "cannot read: %s", strerror(errno));
		return -1;
	}
	char line[1024];
	int lineno = 0, rc = 0, header = 0;
	while (fgets(line, sizeof line, f)) {
		lineno++;
		const char *m;
		if (line[0] == '#') {
			if ((m = strstr(line, "; manoeuvre: "))) {
				snprintf(name, name_n, "%s", m + 13);
				name[strcspn(name, "\r\n")] = 0;
			} else if (!strncmp(line, "# execute times (s):", 20)) {
				char *p = line + 20, *end;
				for (double x = strtod(p, &end); end != p; x = strtod(p, &end)) {
					if (!isfinite(x) || (t->n_execute &&
							     x < t->execute_s[t->n_execute - 1])) {
						wh_diag_error(d, path, lineno, (int)(p - line) + 1,
							      "execute times must be numbers in "
							      "increasing order");
						rc = -1;
						break;
					}
					meas_traj_add_execute(t, x);
					p = end;
				}
				if (rc < 0)
					break;
			}
			continue;
		}
		if (!header) {
			header = !strncmp(line, CSV_COLUMNS, strlen(CSV_COLUMNS));
			if (!header) {
				wh_diag_error(d, path, lineno, 1, "not a time history of "
					      "'wheelhouse simulate' (no t_s,x_m,... header)");
				rc = -1;
				break;
			}
			continue;
		}
		double x[9];
		char *p = line, *end;
		int k = 0;
		for (; k < 9; k++) {
			x[k] = strtod(p, &end);
			if (end == p || (*end != ',' && k < 8))
				break;
			p = end + 1;
		}
		if (k < 9) {
			wh_diag_error(d, path, lineno, (int)(p - line) + 1,
				      "expected 9 or more numbers separated by commas");
			rc = -1;
			break;
		}
		int col = 0;
		for (int j = 0; j < 9 && !col; j++)
			if (!isfinite(x[j]))
				col = j + 1;
		meas_sample s = {x[0], x[1], x[2], wh_deg2rad(x[3]), x[4], x[5], x[6],
				 wh_deg2rad(x[7]), x[8]};
		const meas_sample *last = t->n ? &t->s[t->n - 1] : NULL;
		const char *why = col ? "every value must be a finite number"
				  : last && s.t_s < last->t_s ? "time goes back"
				  : last && fabs(s.psi_rad - last->psi_rad) >= WH_PI
					  ? "the heading jumps by 180 deg or more between "
					    "rows (it must be continuous)"
					  : NULL;
		if (why) {
			wh_diag_error(d, path, lineno, 1, "%s", why);
			rc = -1;
			break;
		}
		meas_traj_push(t, &s); /* a repeat of the time (rounding) is dropped */
	}
	fclose(f);
	if (rc == 0 && (!name[0] || t->n < 2)) {
		wh_diag_error(d, path, 0, 0, "no manoeuvre name or fewer than two samples");
		rc = -1;
	}
	if (rc == 0 && t->n_execute &&
	    (t->execute_s[0] < t->s[0].t_s ||
	     t->execute_s[t->n_execute - 1] > t->s[t->n - 1].t_s)) {
		wh_diag_error(d, path, 0, 0, "execute times outside the rows' times");
		rc = -1;
	}
	if (rc < 0)
		meas_traj_free(t);
	return rc;
}
