/*
 * map.c - the map of a recording (--map MAP.yaml): its format, the GPS
 * antennas, the columns of a CSV and their units, and the trial's date
 * and place.  Read through core's checked YAML layer; every problem is
 * reported with file:line:col (docs/trials.md "The map").
 *
 * A column's unit is required: a number of unknown unit is not a
 * measurement.  Invariants of a map loaded:
 *   P1. a mapped column has a name and a finite scale > 0, sign +1 or -1.
 *   P2. a CSV map maps time, a position (x and y, or lat and lon, both)
 *       and the heading.
 */
#include "trials/trials.h"

#include <assert.h>
#include <math.h>
#include <string.h>

static const char *const top_keys[] = {
	"format", "date", "place", "antennas", "delimiter", "columns", "wind",
	NULL};
static const char *const antenna_keys[] = {"talker", "x", "y", NULL};
static const char *const column_keys[] = {"column", "unit", "positive", NULL};
static const char *const format_names[] = {"auto", "nmea", "csv", NULL};
static const char *const wind_names[] = {"relative", "true", NULL};
static const char *const positive_names[] = {"starboard", "port", NULL};

/* The columns' keys in the map, in TRL_COL_* order, and their units. */
static const struct {
	const char *key;
	wh_dim dim;
} cols[TRL_N_COLS] = {
	{"time", WH_DIM_TIME},         {"x", WH_DIM_LENGTH},
	{"y", WH_DIM_LENGTH},          {"lat", WH_DIM_ANGLE},
	{"lon", WH_DIM_ANGLE},         {"heading", WH_DIM_ANGLE},
	{"sog", WH_DIM_SPEED},         {"cog", WH_DIM_ANGLE},
	{"stw", WH_DIM_SPEED},         {"rudder", WH_DIM_ANGLE},
	{"rpm", WH_DIM_ROTATION},      {"yaw_rate", WH_DIM_RATE},
	{"wind_speed", WH_DIM_SPEED},  {"wind_angle", WH_DIM_ANGLE},
};

void trl_map_default(trl_map *m)
{
	memset(m, 0, sizeof *m);
	m->delimiter = ',';
	for (int i = 0; i < TRL_N_COLS; i++)
		m->col[i].sign = 1;
}

static void load_antennas(const wh_ysect *top, trl_map *m)
{
	wh_ynode *seq = wh_yaml_seq(top, "antennas", 0, "antennas");
	if (!seq)
		return;
	size_t n = wh_yaml_len(seq);
	if (n > TRL_MAX_ANTENNAS) {
		wh_yaml_err(top, seq, "antennas", " must list one or two antennas "
			    "(got %zu)", n);
		return;
	}
	for (size_t i = 0; i < n; i++) {
		wh_ysect a;
		if (wh_yaml_open_item(&a, top, "antennas", i,
				      wh_yaml_item(top->doc, seq, i), antenna_keys) < 0)
			continue;
		trl_antenna *t = &m->ant[m->n_ant++];
		wh_ynode *tk = wh_yaml_str(&a, "talker", n > 1, t->talker, sizeof t->talker);
		if (tk && strlen(t->talker) != 2)
			wh_yaml_err(&a, tk, "talker", " must be a talker ID of two "
				    "letters (got '%s')", t->talker);
		wh_ynum x = {"x", WH_DIM_LENGTH, "m", WH_YREQ, 0, 0};
		wh_ynum y = {"y", WH_DIM_LENGTH, "m", 0, 0, 0};
		t->x_m = t->y_m = 0;
		wh_yaml_num(&a, &x, &t->x_m);
		wh_yaml_num(&a, &y, &t->y_m);
	}
	if (m->n_ant == 2 && !strcmp(m->ant[0].talker, m->ant[1].talker))
		wh_yaml_err(top, seq, "antennas", " must have different talker IDs "
			    "(both '%s')", m->ant[0].talker);
	if (m->n_ant == 2 && fabs(m->ant[0].x_m - m->ant[1].x_m) < 10)
		wh_yaml_err(top, seq, "antennas", " must be at least 10 m apart fore "
			    "and aft to give a heading");
}

static void load_columns(const wh_ysect *top, trl_map *m)
{
	wh_ysect cs;
	const char *keys[TRL_N_COLS + 1];
	for (int i = 0; i < TRL_N_COLS; i++)
		keys[i] = cols[i].key;
	keys[TRL_N_COLS] = NULL;
	if (wh_yaml_child(top, "columns", m->format == TRL_FMT_CSV, keys, &cs) < 0)
		return;
	int given[TRL_N_COLS] = {0};
	for (int i = 0; i < TRL_N_COLS; i++) {
		wh_ysect c;
		if (wh_yaml_child(&cs, cols[i].key, 0, column_keys, &c) < 0)
			continue;
		given[i] = 1; /* a column broken is not a column missing too */
		trl_column *col = &m->col[i];
		char unit[32];
		wh_yaml_str(&c, "column", 1, col->name, sizeof col->name);
		wh_ynode *u = wh_yaml_str(&c, "unit", 1, unit, sizeof unit);
		if (u) {
			char text[48], why[120];
			snprintf(text, sizeof text, "1 %s", unit);
			if (wh_parse_quantity(text, cols[i].dim, NULL, &col->scale, why,
					      sizeof why) < 0 || !(col->scale > 0)) {
				wh_yaml_err(&c, u, "unit", ": %s", why);
				col->name[0] = 0;
			}
		} else {
			col->name[0] = 0;
		}
		int pos = 0;
		if (wh_yaml_enum(&c, "positive", positive_names, 0, &pos))
			col->sign = pos ? -1 : 1;
	}
	if (m->format != TRL_FMT_CSV)
		return;
	const int *c = given;
	int xy = c[TRL_COL_X] && c[TRL_COL_Y];
	int ll = c[TRL_COL_LAT] && c[TRL_COL_LON];
	if (!c[TRL_COL_TIME])
		wh_yaml_err(&cs, NULL, "time", " is required (the column of time)");
	if (!xy && !ll)
		wh_yaml_err(&cs, NULL, "x", " and y, or lat and lon, are required (the "
			    "position)");
	if (!c[TRL_COL_HEADING])
		wh_yaml_err(&cs, NULL, "heading", " is required");
}

static void load_root(wh_ydoc *doc, void *obj)
{
	trl_map *m = obj;
	wh_ysect top;
	if (wh_yaml_open_root(&top, doc, top_keys, "a map file needs format",
			      "a map file must be a mapping (format, columns, "
			      "antennas, ...)") < 0)
		return;
	wh_yaml_enum(&top, "format", format_names, 1, &m->format);
	wh_ynode *dt = wh_yaml_str(&top, "date", 0, m->date, sizeof m->date);
	if (dt && (strlen(m->date) != 10 || m->date[4] != '-' || m->date[7] != '-'))
		wh_yaml_err(&top, dt, "date", " must be a date YYYY-MM-DD (got '%s')",
			    m->date);
	wh_yaml_str(&top, "place", 0, m->place, sizeof m->place);
	char delim[8] = ",";
	wh_ynode *dl = wh_yaml_str(&top, "delimiter", 0, delim, sizeof delim);
	if (dl && strlen(delim) != 1)
		wh_yaml_err(&top, dl, "delimiter", " must be one character (got '%s')",
			    delim);
	m->delimiter = delim[0] ? delim[0] : ',';
	int wt = 0;
	wh_yaml_enum(&top, "wind", wind_names, 0, &wt);
	m->wind_true = wt;
	load_antennas(&top, m);
	load_columns(&top, m);
}

int trl_map_load_text(const char *path, const char *text, size_t len,
		      trl_map *m, wh_diag *d)
{
	trl_map_default(m);
	if (wh_yaml_load(path, text, len, "a map file", d, load_root, m) < 0)
		return -1;
	for (int i = 0; i < TRL_N_COLS; i++)
		assert(!m->col[i].name[0] ||
		       (isfinite(m->col[i].scale) && m->col[i].scale > 0)); /* P1 */
	const trl_column *c = m->col;
	assert(m->format != TRL_FMT_CSV ||
	       (c[TRL_COL_TIME].name[0] && c[TRL_COL_HEADING].name[0] &&
		((c[TRL_COL_X].name[0] && c[TRL_COL_Y].name[0]) ||
		 (c[TRL_COL_LAT].name[0] && c[TRL_COL_LON].name[0])))); /* P2 */
	return 0;
}

int trl_map_load(const char *path, trl_map *m, wh_diag *d)
{
	return trl_map_load_text(path, NULL, 0, m, d);
}
