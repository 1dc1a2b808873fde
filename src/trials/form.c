/*
 * form.c - read an Appendix 5 reporting form into a trl_form, checking
 * every value.
 *
 * The Guide's Appendix 5 has two forms for the results of the sea trials:
 * form 1, filled in by the surveyor who witnessed them, and form 2, by the
 * shipyard.  Both hold the same ship data and results: turning circle,
 * 10/10 and 20/20 zig-zag, pull-out, crash stop and (only when the pull-out
 * showed path instability) the spiral.  A form file is YAML with one
 * section per block of the form (wheelhouse-form(5) describes every key),
 * read through core's checked YAML layer, so its messages read like those
 * of a vessel file:
 *
 *     f.yaml:17:24: zigzag_10.first_overshoot.port must be >= 0 and < 90
 *     deg (got -3)
 *
 * A result asked for on both sides is a pair {port: x, starboard: y}, or one
 * number when the form reports the mean of the two (it is then stored for
 * both).  Results the form gives in ship lengths (TD/L, Ad/L, the distance
 * to a 10 degree course change, head and track reach) are pure numbers: a
 * unit is refused, so that "976 m" cannot pass for 976 L.  Angles take a
 * unit (deg by default) and are stored in degrees, as the form prints them.
 *
 * Nothing stops at the first problem, and a form with any error yields no
 * trl_form.  Invariants of a form returned (assert_invariants):
 *   F1. lpp_m, breadth_m, draft_m, displacement_kg, approach_speed_mps > 0
 *       and 0 < cb <= 1.
 *   F2. every required result is finite on both sides; 0 < hr_L <= tr_L.
 *   F3. pullout_stable is 0 (unstable) or 1 (stable).
 *   F4. loop_width_deg and spiral_type are both given or both absent (NAN
 *       and "").
 */
#include "trials/trials.h"

#include <assert.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

/* The keys each mapping may hold; NULL-terminated. */
static const char *const top_keys[] = {
	"form", "surveyor", "shipyard", "representative", "trial_date",
	"signature", "ship", "turning", "zigzag_10", "zigzag_20", "pullout",
	"stopping", "spiral", NULL};
static const char *const ship_keys[] = {
	"name", "type", "lpp", "breadth", "draft", "block_coefficient",
	"displacement", "approach_speed", "trim", "rudder_type", "rudders",
	"rudder_area", "propeller_type", "propellers", "engine_type",
	"low_powered_large", NULL};
static const char *const turning_keys[] = {
	"tactical_diameter", "advance", NULL};
static const char *const zigzag_10_keys[] = {
	"first_overshoot", "second_overshoot", "distance_to_10_deg", NULL};
static const char *const zigzag_20_keys[] = {"first_overshoot", NULL};
static const char *const pullout_keys[] = {
	"result", "residual_yaw_rate", NULL};
static const char *const stopping_keys[] = {
	"head_reach", "track_reach", NULL};
static const char *const spiral_keys[] = {"loop_width", "type", NULL};
static const char *const side_keys[] = {"port", "starboard", NULL};

/* Enumerations as the file spells them. */
static const char *const form_names[] = {"surveyor", "shipyard", NULL};
static const char *const ship_names[] = {
	"cargo", "passenger_car_ferry", "gas_carrier", "product_tanker",
	"vlcc", NULL};
static const char *const engine_names[] = {"diesel", "steam_turbine", NULL};
static const char *const pullout_names[] = {"unstable", "stable", NULL};
static const char *const spiral_names[] = {
	"inverse", "simplified", "direct", NULL};

/* What a pure number in ship lengths is called in messages. */
#define IN_L "ship lengths"

/* ---- values on both sides ---------------------------------------------- */

/*
 * s.key as a port/starboard pair checked against sp: {port: x, starboard:
 * y} (both then required), or one number for both sides.
 */
static void get_pair(const wh_ysect *s, const wh_ynum *sp, double out[2])
{
	char got[64];
	wh_ysect p;
	wh_ynode *v = wh_yaml_value(s, sp->key, sp->flags & WH_YREQ);
	if (!v)
		return;
	if (wh_yaml_scalar(v, NULL)) {
		wh_yaml_num(s, sp, &out[TRL_STBD]);
		out[TRL_PORT] = out[TRL_STBD];
		return;
	}
	if (!wh_yaml_is_map(v)) {
		wh_yaml_err(s, v, sp->key, " must be a number or a mapping "
			    "{port: ..., starboard: ...} (got %s)",
			    wh_yaml_desc(v, 1, got, sizeof got));
		return;
	}
	wh_ynum side = *sp;
	side.flags |= WH_YREQ;
	wh_yaml_child(s, sp->key, 1, side_keys, &p);
	side.key = "port";
	wh_yaml_num(&p, &side, &out[TRL_PORT]);
	side.key = "starboard";
	wh_yaml_num(&p, &side, &out[TRL_STBD]);
}

/* A pair of angles, read in radians, kept in degrees. */
static void get_pair_deg(const wh_ysect *s, const wh_ynum *sp, double out[2])
{
	assert(sp->dim == WH_DIM_ANGLE);
	get_pair(s, sp, out);
	out[TRL_STBD] = wh_rad2deg(out[TRL_STBD]);
	out[TRL_PORT] = wh_rad2deg(out[TRL_PORT]);
}

/* ---- who, when --------------------------------------------------------- */

/* Who signs which form: form 1 names its surveyor, form 2 its shipyard. */
static void load_people(const wh_ysect *top, trl_form *f)
{
	const struct {
		const char *key;
		int form;     /* index into form_names */
		int required; /* in that form */
		char *buf;
		size_t cap;
	} who[] = {
		{"surveyor", 0, 1, f->surveyor, sizeof f->surveyor},
		{"shipyard", 1, 1, f->shipyard, sizeof f->shipyard},
		{"representative", 1, 0, f->representative,
		 sizeof f->representative},
	};
	int form = 0;
	wh_ynode *form_at = wh_yaml_enum(top, "form", form_names, 1, &form);
	f->by_shipyard = form == 1;
	for (size_t i = 0; i < sizeof who / sizeof who[0]; i++) {
		wh_ynode *k;
		int mine = who[i].form == form;
		wh_yaml_find(top, who[i].key, &k);
		if (form_at && !k && mine && who[i].required)
			wh_yaml_err(top, form_at, who[i].key, " is required "
				    "when form is %s", form_names[form]);
		else if (form_at && k && !mine)
			wh_yaml_err(top, k, who[i].key, " belongs to form: %s, "
				    "and this is form: %s",
				    form_names[who[i].form], form_names[form]);
		else
			wh_yaml_str(top, who[i].key,
				    form_at && mine && who[i].required,
				    who[i].buf, who[i].cap);
	}
}

static int is_leap(int y)
{
	return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
}

static int days_in_month(int y, int m)
{
	static const int days[12] = {31, 28, 31, 30, 31, 30,
				     31, 31, 30, 31, 30, 31};
	return m == 2 && is_leap(y) ? 29 : days[m - 1];
}

/* The number in the n digits at s, or -1 if they are not all digits. */
static int digits(const char *s, int n)
{
	int x = 0;
	for (int i = 0; i < n; i++) {
		if (s[i] < '0' || s[i] > '9')
			return -1;
		x = 10 * x + (s[i] - '0');
	}
	return x;
}

/* An ISO 8601 calendar date, YYYY-MM-DD, that the calendar has. */
static void check_date(const wh_ysect *s, const wh_ynode *at,
		       const char *date)
{
	char got[64];
	int y = -1, m = -1, d = -1;
	if (strlen(date) == 10 && date[4] == '-' && date[7] == '-') {
		y = digits(date, 4);
		m = digits(date + 5, 2);
		d = digits(date + 8, 2);
	}
	wh_yaml_desc(at, 1, got, sizeof got);
	if (y < 0 || m < 0 || d < 0)
		wh_yaml_err(s, at, "trial_date", " must be a date written "
			    "YYYY-MM-DD (got %s)", got);
	else if (m < 1 || m > 12)
		wh_yaml_err(s, at, "trial_date", " must be a real date: there "
			    "is no month %02d (got %s)", m, got);
	else if (d < 1 || d > days_in_month(y, m))
		wh_yaml_err(s, at, "trial_date", " must be a real date: "
			    "%.7s has %d days (got %s)", date,
			    days_in_month(y, m), got);
}

static void load_when(const wh_ysect *top, trl_form *f)
{
	wh_ynode *at = wh_yaml_str(top, "trial_date", 1, f->trial_date,
				   sizeof f->trial_date);
	if (at)
		check_date(top, at, f->trial_date);
	wh_yaml_str(top, "signature", 0, f->signature, sizeof f->signature);
}

/* ---- ship data --------------------------------------------------------- */

/* The numbers of `ship`, in the order they are read. */
enum { S_LPP, S_BREADTH, S_DRAFT, S_CB, S_DISP, S_SPEED, S_TRIM, S_AREA,
       S_COUNT };

/* breadth < lpp, draft < breadth, trim and rudder area within reason. */
static void check_ship(const wh_ysect *s, wh_ynode *const at[],
		       const trl_form *f)
{
	char got[64];
	double L = f->lpp_m, B = f->breadth_m, T = f->draft_m;
	if (isfinite(B) && isfinite(L) && !(B < L))
		wh_yaml_err(s, at[S_BREADTH], "breadth", " must be < lpp = "
			    "%g m (got %s)", L,
			    wh_yaml_desc(at[S_BREADTH], 0, got, sizeof got));
	if (isfinite(T) && isfinite(B) && !(T < B))
		wh_yaml_err(s, at[S_DRAFT], "draft", " must be < breadth = "
			    "%g m (got %s)", B,
			    wh_yaml_desc(at[S_DRAFT], 0, got, sizeof got));
	if (at[S_TRIM] && isfinite(T) && !(fabs(f->trim_m) < 2 * T))
		wh_yaml_err(s, at[S_TRIM], "trim", " must lie within +/- 2 "
			    "draft = %g m, or one end is out of the water (got "
			    "%s)", 2 * T,
			    wh_yaml_desc(at[S_TRIM], 0, got, sizeof got));
	if (at[S_AREA] && isfinite(L) && isfinite(T) &&
	    !(f->rudder_area_m2 < L * T))
		wh_yaml_err(s, at[S_AREA], "rudder_area", " must be < lpp * "
			    "draft = %g m2 (got %s)", L * T,
			    wh_yaml_desc(at[S_AREA], 0, got, sizeof got));
}

/* s.key, one of names[], copied as text into buf (cap bytes). */
static void get_name(const wh_ysect *s, const char *key,
		     const char *const *names, int required, char *buf,
		     size_t cap)
{
	int i = -1;
	wh_yaml_enum(s, key, names, required, &i);
	if (i >= 0)
		snprintf(buf, cap, "%s", names[i]);
}

static void load_ship(const wh_ysect *top, trl_form *f)
{
	static const wh_ynum spec[S_COUNT] = {
		{"lpp", WH_DIM_LENGTH, "m", WH_YREQ | WH_YGT | WH_YLT, 0, 500},
		{"breadth", WH_DIM_LENGTH, "m", WH_YREQ | WH_YGT, 0, 0},
		{"draft", WH_DIM_LENGTH, "m", WH_YREQ | WH_YGT, 0, 0},
		{"block_coefficient", WH_DIM_NONE, NULL,
		 WH_YREQ | WH_YGT | WH_YLE, 0, 1},
		{"displacement", WH_DIM_MASS, "t", WH_YREQ | WH_YGT, 0, 0},
		{"approach_speed", WH_DIM_SPEED, "kn", WH_YREQ | WH_YGT, 0, 0},
		{"trim", WH_DIM_LENGTH, "m", 0, 0, 0},
		{"rudder_area", WH_DIM_AREA, "m2", WH_YGT, 0, 0},
	};
	double *out[S_COUNT] = {&f->lpp_m, &f->breadth_m, &f->draft_m, &f->cb,
				&f->displacement_kg, &f->approach_speed_mps,
				&f->trim_m, &f->rudder_area_m2};
	wh_ynode *at[S_COUNT];
	wh_ysect s;
	if (wh_yaml_child(top, "ship", 1, ship_keys, &s) < 0)
		return;
	wh_yaml_str(&s, "name", 1, f->ship_name, sizeof f->ship_name);
	get_name(&s, "type", ship_names, 1, f->ship_type, sizeof f->ship_type);
	for (size_t i = 0; i < S_COUNT; i++)
		at[i] = wh_yaml_num(&s, &spec[i], out[i]);
	wh_yaml_str(&s, "rudder_type", 0, f->rudder_type,
		    sizeof f->rudder_type);
	wh_yaml_count(&s, "rudders", &f->n_rudders);
	wh_yaml_str(&s, "propeller_type", 0, f->propeller_type,
		    sizeof f->propeller_type);
	wh_yaml_count(&s, "propellers", &f->n_propellers);
	get_name(&s, "engine_type", engine_names, 0, f->engine_type,
		 sizeof f->engine_type);
	wh_yaml_bool(&s, "low_powered_large", 0, &f->low_powered_large);
	check_ship(&s, at, f);
}

/* ---- results ----------------------------------------------------------- */

/* A result reported on both sides: where it goes in a trl_form. */
typedef struct pair_spec {
	wh_ynum num;
	size_t at; /* offsetof the double[2] in trl_form */
} pair_spec;

#define L_RANGE(hi) WH_DIM_NONE, IN_L, WH_YREQ | WH_YGT | WH_YLT, 0, hi
#define OVERSHOOT WH_DIM_ANGLE, "deg", WH_YREQ | WH_YGE | WH_YLT, 0, 90

static const pair_spec turning[] = {
	{{"tactical_diameter", L_RANGE(20)}, offsetof(trl_form, td_L)},
	{{"advance", L_RANGE(20)}, offsetof(trl_form, ad_L)},
};
static const pair_spec zigzag_10[] = {
	{{"first_overshoot", OVERSHOOT}, offsetof(trl_form, os10_1_deg)},
	{{"second_overshoot", OVERSHOOT}, offsetof(trl_form, os10_2_deg)},
	{{"distance_to_10_deg", L_RANGE(20)}, offsetof(trl_form, l10_L)},
};
static const pair_spec zigzag_20[] = {
	{{"first_overshoot", OVERSHOOT}, offsetof(trl_form, os20_1_deg)},
};

/* The section top.key (required) holding the n pairs of spec[]. */
static void load_pairs(const wh_ysect *top, const char *key,
		       const char *const *keys, const pair_spec *spec,
		       size_t n, trl_form *f)
{
	wh_ysect s;
	wh_yaml_child(top, key, 1, keys, &s);
	for (size_t i = 0; i < n; i++) {
		double *out = (double *)((char *)f + spec[i].at);
		if (spec[i].num.dim == WH_DIM_ANGLE)
			get_pair_deg(&s, &spec[i].num, out);
		else
			get_pair(&s, &spec[i].num, out);
	}
}

/* Returns the node of pullout.result, NULL when absent or wrong. */
static wh_ynode *load_pullout(const wh_ysect *top, trl_form *f)
{
	static const wh_ynum rate = {"residual_yaw_rate", WH_DIM_RATE, "rad/s",
				     WH_YGE, 0, 0};
	wh_ysect s;
	wh_yaml_child(top, "pullout", 1, pullout_keys, &s);
	wh_ynode *at = wh_yaml_enum(&s, "result", pullout_names, 1,
				    &f->pullout_stable);
	get_pair(&s, &rate, f->residual_rad_s);
	return at;
}

/* Returns the node of spiral.loop_width, NULL when absent or wrong. */
static wh_ynode *load_spiral(const wh_ysect *top, trl_form *f)
{
	static const wh_ynum loop = {"loop_width", OVERSHOOT};
	wh_ysect s;
	if (wh_yaml_child(top, "spiral", 0, spiral_keys, &s) < 0)
		return NULL;
	wh_ynode *at = wh_yaml_num(&s, &loop, &f->loop_width_deg);
	f->loop_width_deg = wh_rad2deg(f->loop_width_deg);
	get_name(&s, "type", spiral_names, 1, f->spiral_type,
		 sizeof f->spiral_type);
	return at;
}

/*
 * The footnote to the spiral test, "to be conducted only if pull-out test
 * indicated path-instability", as warnings: the results disagree, or the
 * spiral the Guide then asks for is missing.
 */
static void check_pullout_spiral(const wh_ysect *top, const wh_ynode *result,
				 const wh_ynode *loop, const trl_form *f)
{
	if (f->pullout_stable == 0 && !wh_yaml_value(top, "spiral", 0))
		wh_yaml_warn(top, result, "pullout.result", " is unstable, but "
			     "no spiral is reported: the Guide asks for a "
			     "spiral test when the pull-out shows path "
			     "instability");
	else if (f->pullout_stable == 1 && loop && f->loop_width_deg > 0)
		wh_yaml_warn(top, loop, "spiral.loop_width", " is %g deg, but "
			     "pullout.result is stable: a path-stable ship has "
			     "no instability loop", f->loop_width_deg);
}

static void load_stopping(const wh_ysect *top, trl_form *f)
{
	static const wh_ynum hr = {"head_reach", L_RANGE(50)};
	static const wh_ynum tr = {"track_reach", L_RANGE(50)};
	char got[64];
	wh_ysect s;
	wh_yaml_child(top, "stopping", 1, stopping_keys, &s);
	wh_ynode *at = wh_yaml_num(&s, &hr, &f->hr_L);
	wh_yaml_num(&s, &tr, &f->tr_L);
	if (at && isfinite(f->tr_L) && !(f->hr_L <= f->tr_L))
		wh_yaml_err(&s, at, "head_reach", " must be <= track_reach = "
			    "%g: the track is never shorter than the reach "
			    "along the approach course (got %s)", f->tr_L,
			    wh_yaml_desc(at, 0, got, sizeof got));
}

/* ---- the document ------------------------------------------------------ */

static void load_root(wh_ydoc *doc, void *form)
{
	trl_form *f = form;
	wh_ysect top;
	if (wh_yaml_open_root(&top, doc, top_keys, "a form file needs form, "
			      "trial_date, ship, turning, zigzag_10, "
			      "zigzag_20, pullout and stopping", "a form file "
			      "must be a mapping of sections (form, ship, "
			      "turning, ...)") < 0)
		return;
	load_people(&top, f);
	load_when(&top, f);
	load_ship(&top, f);
	load_pairs(&top, "turning", turning_keys, turning, 2, f);
	load_pairs(&top, "zigzag_10", zigzag_10_keys, zigzag_10, 3, f);
	load_pairs(&top, "zigzag_20", zigzag_20_keys, zigzag_20, 1, f);
	wh_ynode *result = load_pullout(&top, f);
	wh_ynode *loop = load_spiral(&top, f);
	if (result)
		check_pullout_spiral(&top, result, loop, f);
	load_stopping(&top, f);
}

/* A form with nothing reported yet: every number NAN. */
static trl_form *new_form(const char *path)
{
	trl_form *f = wh_xcalloc(1, sizeof *f);
	double *nans[] = {&f->lpp_m, &f->breadth_m, &f->draft_m, &f->cb,
			  &f->displacement_kg, &f->approach_speed_mps,
			  &f->trim_m, &f->rudder_area_m2, &f->hr_L, &f->tr_L,
			  &f->loop_width_deg};
	double *pairs[] = {f->td_L, f->ad_L, f->os10_1_deg, f->os10_2_deg,
			   f->l10_L, f->os20_1_deg, f->residual_rad_s};
	f->path = wh_xstrdup(path ? path : "");
	for (size_t i = 0; i < sizeof nans / sizeof nans[0]; i++)
		*nans[i] = NAN;
	for (size_t i = 0; i < sizeof pairs / sizeof pairs[0]; i++)
		pairs[i][TRL_STBD] = pairs[i][TRL_PORT] = NAN;
	f->pullout_stable = -1;
	return f;
}

/* What a form without errors is (F1 to F4 above). */
static void assert_invariants(const trl_form *f)
{
	assert(f->lpp_m > 0 && f->breadth_m > 0 && f->draft_m > 0);
	assert(f->displacement_kg > 0 && f->approach_speed_mps > 0);
	assert(f->cb > 0 && f->cb <= 1);                                /* F1 */
	for (int k = 0; k < 2; k++)
		assert(isfinite(f->td_L[k]) && isfinite(f->ad_L[k]) &&
		       isfinite(f->os10_1_deg[k]) &&
		       isfinite(f->os10_2_deg[k]) && isfinite(f->l10_L[k]) &&
		       isfinite(f->os20_1_deg[k]));
	assert(f->hr_L > 0 && f->hr_L <= f->tr_L);                      /* F2 */
	assert(f->pullout_stable == 0 || f->pullout_stable == 1);       /* F3 */
	assert(isnan(f->loop_width_deg) == !f->spiral_type[0]);         /* F4 */
	(void)f;
}

/* The file at path, or text (when not NULL) under that name. */
static trl_form *load(const char *path, const char *text, size_t len,
		      wh_diag *d)
{
	trl_form *f = new_form(path);
	if (wh_yaml_load(path, text, len, "a form file", d, load_root, f) < 0) {
		trl_form_free(f);
		return NULL;
	}
	assert_invariants(f);
	return f;
}

trl_form *trl_form_load_text(const char *path, const char *text, size_t len,
			     wh_diag *d)
{
	return load(path, text, len, d);
}

trl_form *trl_form_load(const char *path, wh_diag *d)
{
	return load(path, NULL, 0, d);
}

void trl_form_free(trl_form *f)
{
	if (!f)
		return;
	free(f->path);
	free(f);
}
