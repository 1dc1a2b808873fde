/*
 * csv.c - a Trajectory as a CSV time history, written by `simulate` and
 * read back by `poster -r` (and by the sea-trial importer): the file
 * format of docs/results-json.md "CSV time histories".
 *
 * The header is commented (#) and says what the file is: vessel,
 * condition and manoeuvre, the frame, every column and unit, and the
 * execute times; then one row per sample.  Numbers are fixed-point in the
 * C locale (wh_fmt_fixed), so the file is the same on every machine.
 *
 * Read back as strictly as the vessel file is read: UTF-8 text without
 * NUL bytes, every value a decimal number as written here (no nan, inf,
 * exponent or hexadecimal) within MEAS_CSV_MAX_ABS, each refused with its
 * line and column.
 */
#include "measure/measure.h"

#include <assert.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CSV_COLUMNS "t_s,x_m,y_m,heading_deg,u_mps,v_mps,r_rad_s,rudder_deg,rpm"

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
	if (t->interval_s > 0)
		wh_buf_printf(&b, "# rows: every %g s of the solver's dense output "
				  "(simulation.output_interval) and at every event "
				  "(an order, the rudder reaching it, a heading or "
				  "speed the manoeuvre waits for)\n", t->interval_s);
	else
		wh_buf_printf(&b, "# rows: as recorded\n");
	wh_buf_printf(&b, "# execute times (s):");
	for (int i = 0; i < t->n_execute; i++)
		wh_buf_printf(&b, " %.3f", t->execute_s[i]);
	wh_buf_printf(&b, "\n");
	wh_buf_printf(&b, CSV_COLUMNS ",speed_kn,x_bow_m,y_bow_m,x_stern_m,"
			  "y_stern_m\n");
	assert( t->n == 0 || meas_traj_ok(t) ); /* a zig-zag not run is empty */
	for (int i = 0; i < t->n; i++) {
		const meas_sample *s = &t->s[i];
		/* the ends of the hull as meas_point_track() places them, with
		 * one cosine and sine for both */
		double c = cos(s->psi_rad), sn = sin(s->psi_rad);
		double row[14] = {s->t_s, s->x_m, s->y_m, wh_rad2deg(s->psi_rad),
				  s->u_mps, s->v_mps, s->r_rad_s,
				  wh_rad2deg(s->helm_rad), s->rpm,
				  wh_mps2kn(hypot(s->u_mps, s->v_mps)),
				  s->x_m + x_bow_m * c, s->y_m + x_bow_m * sn,
				  s->x_m + x_stern_m * c, s->y_m + x_stern_m * sn};
		static const int dec[14] = {3, 3, 3, 4, 5, 5, 7, 4, 3, 4, 3, 3, 3, 3};
		/* One row into text, one append: each field at most 63 bytes
		 * (as ever: a number wider is cut), "-0.000" as "0.000". */
		char text[14 * 64], *p = text;
		for (int k = 0; k < 14; k++) {
			p += wh_fmt_fixed(p, 64, row[k], dec[k]);
			*p++ = k == 13 ? '\n' : ',';
		}
		wh_buf_add(&b, text, (size_t)(p - text));
	}
	return b.data;
}

/* The columns in the order written, for messages. */
static const char *const csv_names[] = {
	"t_s", "x_m", "y_m", "heading_deg", "u_mps", "v_mps", "r_rad_s",
	"rudder_deg", "rpm", "speed_kn", "x_bow_m", "y_bow_m", "x_stern_m",
	"y_stern_m"};

/*
 * A number as the writer writes it, from p to the first of `stops` (or
 * the end of the line): -?[0-9]+(.[0-9]+)?, decimal only, so "nan",
 * "inf", "1e308" and "0x1p3", which strtod takes, are not numbers here;
 * and within MEAS_CSV_MAX_ABS.  0 with *x and *end set; -1 when not
 * such a number, -2 when out of range.
 */
static int strict_number(const char *p, const char *stops, double *x,
			 const char **end)
{
	const char *q = p + (*p == '-');
	size_t k = strspn(q, "0123456789");
	if (!k)
		return -1;
	q += k;
	if (*q == '.') {
		k = strspn(q + 1, "0123456789");
		if (!k)
			return -1;
		q += 1 + k;
	}
	if (*q && *q != '\n' && !strchr(stops, *q))
		return -1;
	*end = q;
	*x = wh_parse_fixed(p, (size_t)(q - p));
	return isfinite(*x) && fabs(*x) <= MEAS_CSV_MAX_ABS ? 0 : -2;
}

/* What a field p..(the next comma) is, quoted for a message. */
static const char *field_text(const char *p, char *buf, size_t n)
{
	size_t k = strcspn(p, ",\r\n");
	snprintf(buf, n, "%.*s%s", (int)(k > 40 ? 40 : k), p, k > 40 ? "..." : "");
	return buf;
}

/* "# execute times (s): 10.000 20.000" from p, in the line at text (number
 * lineno): 0, or -1 reported. */
static int read_execute(const char *path, const char *text, int lineno,
			const char *p, meas_traj *t, wh_diag *d)
{
	int line, col;
	for (;;) {
		p += strspn(p, " ");
		if (!*p || *p == '\n' || *p == '\r')
			return 0;
		double x;
		const char *end;
		if (strict_number(p, " \r", &x, &end) < 0 ||
		    (t->n_execute && x < t->execute_s[t->n_execute - 1])) {
			wh_text_pos(text, (size_t)(p - text), &line, &col);
			wh_diag_error(d, path, lineno, col, "execute times must be "
				      "numbers in increasing order");
			return -1;
		}
		meas_traj_add_execute(t, x);
		p = end;
	}
}

/* One data row, the line at p (number line): 0 with *s, or -1 reported. */
static int read_row(const char *path, const char *row, int line,
		    meas_sample *s, wh_diag *d)
{
	double x[9];
	char got[48];
	int ln, col;
	const char *p = row;
	for (int k = 0;; k++) {
		double v;
		const char *end;
		int rc = strict_number(p, ",\r", &v, &end);
		const char *what = k < 14 ? csv_names[k] : "a value";
		/* the column in characters, counted only for a message */
		if (rc < 0)
			wh_text_pos(row, (size_t)(p - row), &ln, &col);
		int no_comma = k == 0 && !memchr(p, ',', strcspn(p, "\n"));
		if (rc == -1 && k < 9 && (no_comma || *p == '\n' || *p == '\r' || !*p)) {
			wh_diag_error(d, path, line, col, "expected 9 or more numbers "
				      "separated by commas");
			return -1;
		}
		if (rc == -1) {
			wh_diag_error(d, path, line, col, "%s must be a decimal number "
				      "such as -12.5 (got '%s')", what,
				      field_text(p, got, sizeof got));
			return -1;
		}
		if (rc == -2) {
			wh_diag_error(d, path, line, col, "%s must be within -%g and "
				      "%g (got '%s')", what, MEAS_CSV_MAX_ABS,
				      MEAS_CSV_MAX_ABS, field_text(p, got, sizeof got));
			return -1;
		}
		if (k < 9)
			x[k] = v;
		p = end;
		if (*p == '\r')
			p++;
		if (!*p || *p == '\n') {
			if (k >= 8)
				break;
			wh_text_pos(row, (size_t)(p - row), &ln, &col);
			wh_diag_error(d, path, line, col, "expected 9 or more numbers "
				      "separated by commas");
			return -1;
		}
		p++; /* the comma */
	}
	*s = (meas_sample){x[0], x[1], x[2], wh_deg2rad(x[3]), x[4], x[5], x[6],
			   wh_deg2rad(x[7]), x[8]};
	return 0;
}

int meas_csv_read(const char *path, meas_traj *t, char *name, size_t name_n,
		  wh_diag *d)
{
	meas_traj_init(t, "");
	name[0] = 0;
	size_t len;
	char *text = wh_read_text(path, &len, d); /* opened once */
	if (!text)
		return -1;
	int lineno = 0, rc = 0, header = 0, ln, col;
	size_t bad = wh_text_bad(text, len);
	if (bad < len) {
		wh_text_pos(text, bad, &ln, &col);
		if (text[bad])
			wh_diag_error(d, path, ln, col, "not valid UTF-8 (byte "
				      "0x%02X): a time history is UTF-8 text",
				      (unsigned char)text[bad]);
		else
			wh_diag_error(d, path, ln, col, "a NUL byte: a time history "
				      "is text");
		rc = -1;
	}
	for (const char *line = text; rc == 0 && *line;) {
		const char *next = strchr(line, '\n');
		next = next ? next + 1 : line + strlen(line);
		lineno++;
		const char *m;
		if (line[0] == '#') {
			for (m = line; m + 13 <= next && memcmp(m, "; manoeuvre: ", 13);
			     m++)
				;
			if (m + 13 <= next) {
				size_t k = strcspn(m + 13, "\r\n");
				snprintf(name, name_n, "%.*s", (int)k, m + 13);
			} else if (!strncmp(line, "# execute times (s):", 20)) {
				rc = read_execute(path, line, lineno, line + 20, t, d);
			} else if (!strncmp(line, "# rows: every ", 14)) {
				/* the interval, as written: what it states only */
				double iv = strtod(line + 14, NULL);
				t->interval_s = isfinite(iv) && iv > 0 ? iv : 0;
			}
		} else if (!header) {
			header = !strncmp(line, CSV_COLUMNS, strlen(CSV_COLUMNS));
			if (!header) {
				wh_diag_error(d, path, lineno, 1, "not a time history of "
					      "'wheelhouse simulate' (no t_s,x_m,... header)");
				rc = -1;
			}
		} else {
			meas_sample s;
			rc = read_row(path, line, lineno, &s, d);
			const meas_sample *last = t->n ? &t->s[t->n - 1] : NULL;
			const char *why = rc < 0 ? NULL
					  : last && s.t_s < last->t_s ? "time goes back"
					  : last && fabs(s.psi_rad - last->psi_rad) >= WH_PI
						  ? "the heading jumps by 180 deg or more between "
						    "rows (it must be continuous)"
						  : NULL;
			if (why) {
				wh_diag_error(d, path, lineno, 1, "%s", why);
				rc = -1;
			}
			if (rc == 0)
				meas_traj_push(t, &s); /* a repeat of the time (rounding) is dropped */
		}
		line = next;
	}
	free(text);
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
