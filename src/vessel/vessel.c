/*
 * vessel.c - read a vessel file into a vsl_vessel, checking every value.
 *
 * The file is YAML, read with libyaml's document API into a node tree that
 * this file walks section by section.  Every value is checked where it is
 * read: its type (a number, text, a mapping, a sequence), its unit (through
 * wh_parse_quantity, which converts to SI), its range, and the rules between
 * values (breadth < lpp, thrust-resistance sets in order, ...).  Nothing
 * stops at the first problem: each one goes into the caller's wh_diag with
 * its file:line:col and the dotted path of the key, e.g.
 *
 *     x.yaml:30:9: rudder.area must be > 0 (got -3 m2)
 *
 * and a file with any error yields no vessel at all.  A typo must never
 * pass silently, so every mapping is checked against the keys it may hold
 * (the nearest known key is suggested), and duplicate keys, which libyaml's
 * document API accepts, are reported.  YAML anchors and aliases work as
 * libyaml resolves them; merge keys ("<<") are not supported and are
 * reported as unknown keys.
 *
 * How a section is read: sect_open() checks that a node is a mapping and
 * that its keys are known and unique; then the get_*() readers fetch one key
 * each.  A reader that fails reports, and leaves the number NAN so that the
 * cross-checks further on (which all test isfinite()) stay quiet instead of
 * adding a second message about the same mistake.
 *
 * Invariants established here: V1 to V5 of vessel.h, asserted on every
 * vessel returned (assert_invariants).  Errors are counted from the ones
 * already in the caller's wh_diag: a vessel is returned exactly when this
 * load added none.
 */
#include "vessel/vessel.h"

#include <assert.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

/* The document being read and where messages go. */
typedef struct ld {
	const char *file;
	yaml_document_t *doc;
	wh_diag *d;
} ld;

/* A mapping being read: `node` is NULL when absent or not a mapping. */
typedef struct sect {
	ld *c;
	yaml_node_t *node;
	char path[128]; /* "particulars", "conditions[1]"; "" at the top */
} sect;

/* The keys each mapping may hold; NULL-terminated. */
static const char *const top_keys[] = {
	"vessel", "particulars", "rudder", "propellers", "engine",
	"engine_orders", "conditions", "simulation", NULL};
static const char *const vessel_keys[] = {
	"name", "call_sign", "imo_number", "type", NULL};
static const char *const particulars_keys[] = {
	"lpp", "loa", "breadth", "design_draft", "block_coefficient",
	"displacement", "x_cg", "k_zz", "bow_profile_area", "stern_type", NULL};
static const char *const rudder_keys[] = {
	"type", "count", "area", "chord", "span", "max_angle", "rate", NULL};
static const char *const propellers_keys[] = {
	"count", "pitch", "turning", NULL};
static const char *const engine_keys[] = {
	"type", "mcr_rpm", "ncr_rpm", "reverse_rpm", "mcr_power",
	"time_to_stop", "time_to_full_reverse", "camshaft_reversal",
	"reaction_delay", NULL};
static const char *const order_keys[] = {
	"name", "rpm", "pitch", "speed_loaded", "speed_ballast", NULL};
static const char *const condition_keys[] = {
	"name", "data", "draft_fwd", "draft_aft", "displacement", "x_cg",
	"k_zz", "test_speed", "speeds", "source", "coefficients",
	"thrust_resistance", NULL};
static const char *const tr_keys[] = {"eta_min", "a", "b", "c", NULL};
static const char *const simulation_keys[] = {
	"output_interval", "approach", "envelope_step", "spiral", NULL};
static const char *const spiral_keys[] = {"time", "rudder", NULL};

/* Enumerations as the file spells them, in enum order. */
static const char *const ship_names[] = {
	"cargo", "passenger_car_ferry", "gas_carrier", "product_tanker",
	"vlcc", NULL};
static const char *const engine_names[] = {"diesel", "steam_turbine", NULL};
static const char *const stern_names[] = {"closed", "open", NULL};
static const char *const pitch_names[] = {"fixed", "controllable", NULL};
static const char *const turning_names[] = {"right", "left", NULL};
static const char *const data_names[] = {"estimated", "trial", NULL};
static const char *const speeds_names[] = {"loaded", "ballast", NULL};

#define RHO_T_M3 1.025 /* sea water, t/m^3 (NOTES.md 3) */

/* ---- small text helpers ------------------------------------------------ */

/* snprintf that may cut a long key path short (messages only). */
static void sfmt(char *buf, size_t cap, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
static void sfmt(char *buf, size_t cap, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(buf, cap, fmt, ap);
	va_end(ap);
}

/* Append printf output to the string in buf, never past cap. */
static void cat(char *buf, size_t cap, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
static void cat(char *buf, size_t cap, const char *fmt, ...)
{
	size_t n = strlen(buf);
	if (n + 1 >= cap)
		return;
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(buf + n, cap - n, fmt, ap);
	va_end(ap);
}

static const char *sval(const yaml_node_t *n)
{
	return (const char *)n->data.scalar.value;
}

/* A plain scalar that YAML reads as null: "", "~", "null". */
static int is_null(const yaml_node_t *n)
{
	if (n->type != YAML_SCALAR_NODE ||
	    n->data.scalar.style != YAML_PLAIN_SCALAR_STYLE)
		return 0;
	const char *s = sval(n);
	return !*s || !strcmp(s, "~") || !strcmp(s, "null") ||
	       !strcmp(s, "Null") || !strcmp(s, "NULL");
}

/*
 * A node for a "(got ...)": scalars as written (quoted if `quote`), cut at
 * 40 bytes on a UTF-8 boundary and kept on one line; others by kind.
 */
static const char *desc(const yaml_node_t *n, int quote, char *buf,
			size_t cap)
{
	if (n->type == YAML_MAPPING_NODE)
		return "a mapping";
	if (n->type == YAML_SEQUENCE_NODE)
		return "a sequence";
	if (is_null(n))
		return "nothing";
	const char *s = sval(n);
	size_t len = strlen(s), k = len > 40 ? 40 : len;
	while (k < len && k > 0 && ((unsigned char)s[k] & 0xC0) == 0x80)
		k--;
	snprintf(buf, cap, "%s%.*s%s%s", quote ? "'" : "", (int)k, s,
		 k < len ? "..." : "", quote ? "'" : "");
	for (char *p = buf; *p; p++)
		if ((unsigned char)*p < 0x20)
			*p = ' ';
	return buf;
}

/* "a, b or c" */
static void join_names(char *buf, size_t cap, const char *const *names)
{
	buf[0] = '\0';
	for (size_t i = 0; names[i]; i++)
		cat(buf, cap, "%s%s", i == 0 ? "" : names[i + 1] ? ", " : " or ",
		    names[i]);
}

/* Optimal-string-alignment distance (a swap counts one); 99 if too long. */
static int edit_distance(const char *a, const char *b)
{
	size_t m = strlen(a), n = strlen(b);
	int dd[33][33];
	if (m > 32 || n > 32)
		return 99;
	for (size_t i = 0; i <= m; i++)
		dd[i][0] = (int)i;
	for (size_t j = 0; j <= n; j++)
		dd[0][j] = (int)j;
	for (size_t i = 1; i <= m; i++)
		for (size_t j = 1; j <= n; j++) {
			int v = dd[i - 1][j - 1] + (a[i - 1] != b[j - 1]);
			if (dd[i - 1][j] + 1 < v)
				v = dd[i - 1][j] + 1;
			if (dd[i][j - 1] + 1 < v)
				v = dd[i][j - 1] + 1;
			if (i > 1 && j > 1 && a[i - 1] == b[j - 2] &&
			    a[i - 2] == b[j - 1] && dd[i - 2][j - 2] + 1 < v)
				v = dd[i - 2][j - 2] + 1;
			dd[i][j] = v;
		}
	return dd[m][n];
}

/* "<sep>did you mean 'x'?" for the nearest name within distance 2, or "". */
static const char *suggest(const char *word, const char *const *names,
			   const char *sep, char *buf, size_t cap)
{
	const char *best = NULL;
	int best_d = 3;
	for (size_t i = 0; names[i]; i++) {
		int dist = edit_distance(word, names[i]);
		if (dist < best_d && dist < (int)strlen(names[i])) {
			best = names[i];
			best_d = dist;
		}
	}
	buf[0] = '\0';
	if (best)
		snprintf(buf, cap, "%sdid you mean '%s'?", sep, best);
	return buf;
}

/* ---- messages ---------------------------------------------------------- */

/* An error at node n (1:1 when n is NULL: an empty file). */
static void err_at(ld *c, const yaml_node_t *n, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
static void err_at(ld *c, const yaml_node_t *n, const char *fmt, ...)
{
	char msg[1024];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	wh_diag_error(c->d, c->file, n ? (int)n->start_mark.line + 1 : 1,
		      n ? (int)n->start_mark.column + 1 : 1, "%s", msg);
}

/* "path.key" (or "path", or "key" at the top) into buf. */
static const char *keypath(char *buf, size_t cap, const sect *s,
			   const char *key)
{
	if (!key)
		sfmt(buf, cap, "%s", s->path);
	else if (!s->path[0])
		sfmt(buf, cap, "%s", key);
	else
		sfmt(buf, cap, "%s.%s", s->path, key);
	return buf;
}

/*
 * An error or warning about s.key at node n (the section when n is NULL):
 * the message is the key path followed directly by fmt, so fmt starts with
 * " must be ..." or ": ...".
 */
static void vsay_key(const sect *s, const yaml_node_t *n, const char *key,
		     int warn, const char *fmt, va_list ap)
{
	char kp[192], rest[768];
	const yaml_node_t *at = n ? n : s->node;
	vsnprintf(rest, sizeof rest, fmt, ap);
	keypath(kp, sizeof kp, s, key);
	int line = at ? (int)at->start_mark.line + 1 : 1;
	int col = at ? (int)at->start_mark.column + 1 : 1;
	if (warn)
		wh_diag_warn(s->c->d, s->c->file, line, col, "%s%s", kp, rest);
	else
		wh_diag_error(s->c->d, s->c->file, line, col, "%s%s", kp, rest);
}

static void serr(const sect *s, const yaml_node_t *n, const char *key,
		 const char *fmt, ...) __attribute__((format(printf, 4, 5)));
static void serr(const sect *s, const yaml_node_t *n, const char *key,
		 const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsay_key(s, n, key, 0, fmt, ap);
	va_end(ap);
}

static void swarn(const sect *s, const yaml_node_t *n, const char *key,
		  const char *fmt, ...) __attribute__((format(printf, 4, 5)));
static void swarn(const sect *s, const yaml_node_t *n, const char *key,
		  const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsay_key(s, n, key, 1, fmt, ap);
	va_end(ap);
}

/* ---- mappings and sequences -------------------------------------------- */

static yaml_node_t *node(ld *c, int id)
{
	return yaml_document_get_node(c->doc, id);
}

static size_t n_pairs(const yaml_node_t *m)
{
	return (size_t)(m->data.mapping.pairs.top - m->data.mapping.pairs.start);
}

static size_t n_items(const yaml_node_t *q)
{
	return (size_t)(q->data.sequence.items.top -
			q->data.sequence.items.start);
}

static yaml_node_t *item(ld *c, const yaml_node_t *q, size_t i)
{
	return node(c, q->data.sequence.items.start[i]);
}

static int in_list(const char *w, const char *const *names)
{
	for (size_t i = 0; names[i]; i++)
		if (!strcmp(w, names[i]))
			return 1;
	return 0;
}

/* "in particulars" / "at the top level" */
static const char *where(const sect *s, char *buf, size_t cap)
{
	if (!s->path[0])
		return "at the top level";
	snprintf(buf, cap, "in %s", s->path);
	return buf;
}

/* Report keys that are not names, not known (keys != NULL), or repeated. */
static void check_keys(sect *s, const char *const *keys)
{
	yaml_node_pair_t *pairs = s->node->data.mapping.pairs.start;
	char w[160], hint[64], got[64];
	for (size_t i = 0; i < n_pairs(s->node); i++) {
		yaml_node_t *k = node(s->c, pairs[i].key);
		if (k->type != YAML_SCALAR_NODE) {
			err_at(s->c, k, "keys %s must be names (got %s)",
			       where(s, w, sizeof w), desc(k, 1, got, sizeof got));
			continue;
		}
		if (keys && !in_list(sval(k), keys)) {
			suggest(sval(k), keys, " (", hint, sizeof hint);
			err_at(s->c, k, "unknown key '%s' %s%s%s",
			       desc(k, 0, got, sizeof got), where(s, w, sizeof w),
			       hint, hint[0] ? ")" : "");
		}
		for (size_t j = 0; j < i; j++) {
			yaml_node_t *o = node(s->c, pairs[j].key);
			if (o->type == YAML_SCALAR_NODE &&
			    !strcmp(sval(o), sval(k))) {
				err_at(s->c, k, "duplicate key '%s' %s (first "
				       "at line %d)", desc(k, 0, got, sizeof got),
				       where(s, w, sizeof w),
				       (int)o->start_mark.line + 1);
				break;
			}
		}
	}
}

/*
 * Open node n as the mapping `path`.  Absent (NULL) is quiet; anything but
 * a mapping is an error.  keys: the keys allowed, or NULL for any.
 */
static int sect_open(sect *s, ld *c, yaml_node_t *n, const char *path,
		     const char *const *keys)
{
	char got[64];
	s->c = c;
	s->node = NULL;
	sfmt(s->path, sizeof s->path, "%s", path);
	if (!n)
		return 0;
	if (n->type != YAML_MAPPING_NODE) {
		err_at(c, n, "%s must be a mapping of keys (got %s)", path,
		       desc(n, 1, got, sizeof got));
		return 0;
	}
	s->node = n;
	check_keys(s, keys);
	return 1;
}

/* The value of s.key (the first, if repeated) or NULL; its key in *k. */
static yaml_node_t *sect_find(const sect *s, const char *key,
			      yaml_node_t **k)
{
	*k = NULL;
	if (!s->node)
		return NULL;
	yaml_node_pair_t *pairs = s->node->data.mapping.pairs.start;
	for (size_t i = 0; i < n_pairs(s->node); i++) {
		yaml_node_t *kn = node(s->c, pairs[i].key);
		if (kn->type == YAML_SCALAR_NODE && !strcmp(sval(kn), key)) {
			*k = kn;
			return node(s->c, pairs[i].value);
		}
	}
	return NULL;
}

/*
 * The value of s.key, NULL when absent or null.  A required key that is
 * missing is reported at the mapping, one without a value at its key; in a
 * section that is itself missing or broken nothing more is said.
 */
static yaml_node_t *need_value(const sect *s, const char *key, int required)
{
	yaml_node_t *k, *v = sect_find(s, key, &k);
	if (v && !is_null(v))
		return v;
	if (required && v)
		serr(s, k, key, " has no value");
	else if (required && s->node)
		serr(s, s->node, key, " is required");
	return NULL;
}

/* Open s.key as a mapping section with the given keys. */
static int child(const sect *parent, const char *key, int required,
		 const char *const *keys, sect *out)
{
	char path[128];
	yaml_node_t *v = need_value(parent, key, required);
	keypath(path, sizeof path, parent, key);
	return sect_open(out, parent->c, v, path, keys);
}

/* s.key as a sequence: NULL if absent (reported if required) or not one. */
static yaml_node_t *need_seq(const sect *s, const char *key, int required,
			     const char *what)
{
	char got[64];
	yaml_node_t *v = need_value(s, key, required);
	if (!v)
		return NULL;
	if (v->type != YAML_SEQUENCE_NODE) {
		serr(s, v, key, " must be a sequence of %s (got %s)", what,
		     desc(v, 1, got, sizeof got));
		return NULL;
	}
	if (n_items(v) == 0) {
		serr(s, v, key, " is empty: it needs at least one entry");
		return NULL;
	}
	return v;
}

/* ---- typed values ------------------------------------------------------ */

/* Flags of a numspec. */
enum {
	REQ = 1u, /* required */
	GT = 2u,  /* must be > lo */
	GE = 4u,  /* must be >= lo */
	LT = 8u,  /* must be < hi */
	LE = 16u, /* must be <= hi */
	INT = 32u /* a whole number */
};

/* A number a key holds: its dimension, default unit, and range. */
typedef struct numspec {
	const char *key;
	wh_dim dim;
	const char *unit; /* default unit; lo and hi are in it */
	unsigned flags;
	double lo, hi;
} numspec;

/* SI size of one `unit` of `dim` (1 for none). */
static double unit_si(wh_dim dim, const char *unit)
{
	double f = 1.0;
	if (unit)
		wh_parse_quantity("1", dim, unit, &f, NULL, 0);
	return f;
}

/* Read scalar v as a quantity; 1 ok, 0 reported. */
static int read_number(const sect *s, const char *key, const yaml_node_t *v,
		       wh_dim dim, const char *unit, double *out)
{
	char got[64], why[160];
	if (is_null(v)) {
		serr(s, v, key, " has no value");
		return 0;
	}
	if (v->type != YAML_SCALAR_NODE) {
		serr(s, v, key, " must be a number (got %s)",
		     desc(v, 1, got, sizeof got));
		return 0;
	}
	if (wh_parse_quantity(sval(v), dim, unit, out, why, sizeof why)) {
		serr(s, v, key, ": %s", why);
		return 0;
	}
	return 1;
}

/* One bound: "> 0", "<= 90 deg". */
static void cat_bound(char *buf, size_t cap, const char *op, double x,
		      const char *unit)
{
	cat(buf, cap, "%s %g", op, x);
	if (x != 0 && unit)
		cat(buf, cap, " %s", unit);
}

/* The rule of sp as words: "a whole number >= 1", "> 0 and <= 90 deg". */
static void rule_text(char *buf, size_t cap, const numspec *sp)
{
	buf[0] = '\0';
	if (sp->flags & INT)
		cat(buf, cap, "a whole number ");
	if (sp->flags & (GT | GE))
		cat_bound(buf, cap, sp->flags & GT ? ">" : ">=", sp->lo,
			  sp->unit);
	if ((sp->flags & (GT | GE)) && (sp->flags & (LT | LE)))
		cat(buf, cap, " and ");
	if (sp->flags & (LT | LE))
		cat_bound(buf, cap, sp->flags & LT ? "<" : "<=", sp->hi,
			  sp->unit);
}

static int in_range(double x, const numspec *sp)
{
	double f = unit_si(sp->dim, sp->unit);
	double lo = sp->lo * f, hi = sp->hi * f;
	if ((sp->flags & INT) && (x != floor(x) || fabs(x) > 1e9))
		return 0;
	return !((sp->flags & GT && !(x > lo)) || (sp->flags & GE && !(x >= lo))
		 || (sp->flags & LT && !(x < hi)) ||
		 (sp->flags & LE && !(x <= hi)));
}

/*
 * s.key as a number in SI.  Absent: *out keeps its default, returns NULL.
 * Wrong: reported, *out = NAN, returns NULL.  Right: returns the node.
 */
static yaml_node_t *get_num(const sect *s, const numspec *sp, double *out)
{
	char rule[128], got[64];
	yaml_node_t *v = need_value(s, sp->key, sp->flags & REQ);
	double x;
	if (!v)
		return NULL;
	if (!read_number(s, sp->key, v, sp->dim, sp->unit, &x)) {
		*out = NAN;
		return NULL;
	}
	if (!in_range(x, sp)) {
		rule_text(rule, sizeof rule, sp);
		serr(s, v, sp->key, " must be %s (got %s)", rule,
		     desc(v, 0, got, sizeof got));
		*out = NAN;
		return NULL;
	}
	*out = x;
	return v;
}

/* A whole-number key with a default (e.g. count: 1). */
static void get_count(const sect *s, const char *key, int *out)
{
	const numspec sp = {key, WH_DIM_NONE, NULL, INT | GE, 1, 0};
	double x = *out;
	get_num(s, &sp, &x);
	*out = isfinite(x) ? (int)x : 0;
}

/* s.key as text into buf (unchanged when absent). */
static yaml_node_t *get_str(const sect *s, const char *key, int required,
			    char *buf, size_t cap)
{
	char got[64];
	yaml_node_t *v = need_value(s, key, required);
	if (!v)
		return NULL;
	if (v->type != YAML_SCALAR_NODE) {
		serr(s, v, key, " must be text (got %s)",
		     desc(v, 1, got, sizeof got));
		return NULL;
	}
	size_t len = v->data.scalar.length;
	if (strlen(sval(v)) != len)
		serr(s, v, key, " must not contain NUL characters");
	else if (len >= cap)
		serr(s, v, key, " is too long (%zu bytes, at most %zu)", len,
		     cap - 1);
	else if (required && len == 0)
		serr(s, v, key, " must not be empty");
	else {
		memcpy(buf, sval(v), len + 1);
		return v;
	}
	return NULL;
}

/* s.key as one of names[] (its index into *out; unchanged when absent). */
static yaml_node_t *get_enum(const sect *s, const char *key,
			     const char *const *names, int required, int *out)
{
	char got[64], list[160], hint[64];
	yaml_node_t *v = need_value(s, key, required);
	if (!v)
		return NULL;
	join_names(list, sizeof list, names);
	if (v->type == YAML_SCALAR_NODE)
		for (int i = 0; names[i]; i++)
			if (!strcmp(sval(v), names[i])) {
				*out = i;
				return v;
			}
	hint[0] = '\0';
	if (v->type == YAML_SCALAR_NODE)
		suggest(sval(v), names, "; ", hint, sizeof hint);
	serr(s, v, key, " must be one of %s (got %s%s)", list,
	     desc(v, 1, got, sizeof got), hint);
	return NULL;
}

/* ---- vessel ------------------------------------------------------------ */

static void check_imo(const sect *s, const yaml_node_t *n, const char *imo)
{
	size_t len = strlen(imo), digits = strspn(imo, "0123456789");
	if (len != 7 || digits != 7) {
		serr(s, n, "imo_number", " must be 7 digits (got '%s')", imo);
		return;
	}
	if (!vsl_imo_valid(imo)) {
		int sum = 0;
		for (int i = 0; i < 6; i++)
			sum += (imo[i] - '0') * (7 - i);
		serr(s, n, "imo_number", " '%s' has a wrong check digit "
		     "(it should end in %d)", imo, sum % 10);
	}
}

static void load_identity(const sect *top, vsl_vessel *v)
{
	sect s;
	int type = 0;
	child(top, "vessel", 1, vessel_keys, &s);
	get_str(&s, "name", 1, v->name, sizeof v->name);
	get_str(&s, "call_sign", 0, v->call_sign, sizeof v->call_sign);
	yaml_node_t *imo = get_str(&s, "imo_number", 0, v->imo_number,
				   sizeof v->imo_number);
	if (imo)
		check_imo(&s, imo, v->imo_number);
	get_enum(&s, "type", ship_names, 1, &type);
	v->type = (vsl_ship_type)type;
}

/* ---- particulars ------------------------------------------------------- */

/* Warn when the displacement is far from rho Cb L B T. */
static void check_hydrostatics(const sect *s, const yaml_node_t *at,
			       const vsl_vessel *v)
{
	double est_t = RHO_T_M3 * v->cb * v->lpp_m * v->breadth_m *
		       v->design_draft_m;
	double disp_t = v->displacement_kg / 1000.0;
	double off = disp_t / est_t - 1.0;
	if (!isfinite(off) || fabs(off) <= 0.10)
		return;
	swarn(s, at, "displacement", " %.0f t is %+.0f %% off rho Cb L B T = "
	      "%.0f t (rho = %.3f t/m^3): check lpp, breadth, design_draft and "
	      "block_coefficient", disp_t, 100.0 * off, est_t, RHO_T_M3);
}

/* The numbers of `particulars`, in the order they are read. */
enum { P_LPP, P_LOA, P_BREADTH, P_DRAFT, P_CB, P_DISP, P_XCG, P_KZZ, P_AB,
       P_COUNT };

/* breadth < lpp, draft < breadth, and the like; returns the errors. */
static int check_proportions(const sect *s, yaml_node_t *const at[],
			     const vsl_vessel *v)
{
	int errors0 = s->c->d->errors;
	char got[64];
	double L = v->lpp_m, B = v->breadth_m, T = v->design_draft_m;
	if (isfinite(v->loa_m) && isfinite(L) && v->loa_m < L)
		serr(s, at[P_LOA], "loa", " must be >= lpp = %g m (got %s)", L,
		     desc(at[P_LOA], 0, got, sizeof got));
	if (isfinite(B) && isfinite(L) && !(B < L))
		serr(s, at[P_BREADTH], "breadth", " must be < lpp = %g m (got %s)", L,
		     desc(at[P_BREADTH], 0, got, sizeof got));
	if (isfinite(T) && isfinite(B) && !(T < B))
		serr(s, at[P_DRAFT], "design_draft", " must be < breadth = %g m "
		     "(got %s)", B, desc(at[P_DRAFT], 0, got, sizeof got));
	if (isfinite(v->x_cg_m) && isfinite(L) && at[P_XCG] &&
	    !(fabs(v->x_cg_m) < L / 2))
		serr(s, at[P_XCG], "x_cg", " must lie within +/- lpp/2 = %g m "
		     "(got %s)", L / 2, desc(at[P_XCG], 0, got, sizeof got));
	if (isfinite(v->k_zz_m) && isfinite(L) && !(v->k_zz_m < L / 2))
		serr(s, at[P_KZZ], "k_zz", " must be < lpp/2 = %g m (got %s)",
		     L / 2, desc(at[P_KZZ], 0, got, sizeof got));
	if (isfinite(v->bow_profile_area_m2) && isfinite(L) && isfinite(T) &&
	    !(fabs(v->bow_profile_area_m2) < L * T))
		serr(s, at[P_AB], "bow_profile_area", " must be smaller in size "
		     "than lpp * design_draft = %g m2 (got %s)", L * T,
		     desc(at[P_AB], 0, got, sizeof got));
	return s->c->d->errors - errors0;
}

static void load_particulars(const sect *top, vsl_vessel *v)
{
	static const numspec spec[P_COUNT] = {
		{"lpp", WH_DIM_LENGTH, "m", REQ | GT | LT, 0, 500},
		{"loa", WH_DIM_LENGTH, "m", GT, 0, 0},
		{"breadth", WH_DIM_LENGTH, "m", REQ | GT, 0, 0},
		{"design_draft", WH_DIM_LENGTH, "m", REQ | GT, 0, 0},
		{"block_coefficient", WH_DIM_NONE, NULL, REQ | GT | LE, 0, 1},
		{"displacement", WH_DIM_MASS, "t", REQ | GT, 0, 0},
		{"x_cg", WH_DIM_LENGTH, "m", 0, 0, 0},
		{"k_zz", WH_DIM_LENGTH, "m", REQ | GT, 0, 0},
		{"bow_profile_area", WH_DIM_AREA, "m2", REQ, 0, 0},
	};
	double *out[] = {&v->lpp_m, &v->loa_m, &v->breadth_m,
			 &v->design_draft_m, &v->cb, &v->displacement_kg,
			 &v->x_cg_m, &v->k_zz_m, &v->bow_profile_area_m2};
	yaml_node_t *at[P_COUNT];
	sect s;
	int stern = 0;
	child(top, "particulars", 1, particulars_keys, &s);
	for (size_t i = 0; i < P_COUNT; i++) {
		/* required: NAN until read; x_cg 0; loa NAN when not given */
		*out[i] = (spec[i].flags & REQ) || i == P_LOA ? NAN : 0.0;
		at[i] = get_num(&s, &spec[i], out[i]);
	}
	get_enum(&s, "stern_type", stern_names, 1, &stern);
	v->stern = stern == 1 ? VSL_STERN_OPEN : VSL_STERN_CLOSED;
	if (!s.node)
		return;
	/* the estimate means nothing once a dimension is known to be wrong */
	if (check_proportions(&s, at, v) == 0 && at[P_DISP])
		check_hydrostatics(&s, at[P_DISP], v);
}

/* ---- rudder, propellers, engine ---------------------------------------- */

static void load_rudder(const sect *top, vsl_vessel *v)
{
	static const numspec area = {"area", WH_DIM_AREA, "m2", REQ | GT, 0, 0};
	static const numspec chord = {"chord", WH_DIM_LENGTH, "m", REQ | GT,
				      0, 0};
	static const numspec span = {"span", WH_DIM_LENGTH, "m", REQ | GT, 0, 0};
	static const numspec max_angle = {"max_angle", WH_DIM_ANGLE, "deg",
					  REQ | GT | LE, 0, 90};
	static const numspec rate = {"rate", WH_DIM_RATE, "deg/s",
				     REQ | GT | LE, 0, 20};
	sect s;
	child(top, "rudder", 1, rudder_keys, &s);
	get_str(&s, "type", 0, v->rudder.type, sizeof v->rudder.type);
	v->rudder.count = 1;
	get_count(&s, "count", &v->rudder.count);
	v->rudder.area_m2 = v->rudder.chord_m = v->rudder.span_m = NAN;
	v->rudder.max_angle_rad = v->rudder.rate_rad_s = NAN;
	get_num(&s, &area, &v->rudder.area_m2);
	get_num(&s, &chord, &v->rudder.chord_m);
	get_num(&s, &span, &v->rudder.span_m);
	get_num(&s, &max_angle, &v->rudder.max_angle_rad);
	get_num(&s, &rate, &v->rudder.rate_rad_s);
}

static void load_propellers(const sect *top, vsl_vessel *v)
{
	sect s;
	int pitch = 0, turning = 0;
	child(top, "propellers", 0, propellers_keys, &s);
	v->propellers.count = 1;
	get_count(&s, "count", &v->propellers.count);
	get_enum(&s, "pitch", pitch_names, 0, &pitch);
	get_enum(&s, "turning", turning_names, 0, &turning);
	v->propellers.controllable_pitch = pitch == 1;
	v->propellers.right_handed = turning == 0;
}

static void load_engine(const sect *top, vsl_vessel *v)
{
	static const numspec spec[] = {
		{"mcr_rpm", WH_DIM_ROTATION, "rpm", REQ | GT, 0, 0},
		{"ncr_rpm", WH_DIM_ROTATION, "rpm", REQ | GT, 0, 0},
		{"reverse_rpm", WH_DIM_ROTATION, "rpm", REQ | GT, 0, 0},
		{"mcr_power", WH_DIM_POWER, "kW", GT, 0, 0},
		{"time_to_stop", WH_DIM_TIME, "s", REQ | GE, 0, 0},
		{"time_to_full_reverse", WH_DIM_TIME, "s", REQ | GE, 0, 0},
		{"camshaft_reversal", WH_DIM_TIME, "s", GE, 0, 0},
		{"reaction_delay", WH_DIM_TIME, "s", GE, 0, 0},
	};
	double *out[] = {&v->engine.mcr_rpm, &v->engine.ncr_rpm,
			 &v->engine.reverse_rpm, &v->engine.mcr_power_w,
			 &v->engine.time_to_stop_s,
			 &v->engine.time_to_full_reverse_s,
			 &v->engine.camshaft_reversal_s,
			 &v->engine.reaction_delay_s};
	const double dflt[] = {NAN, NAN, NAN, NAN, NAN, NAN, 0.0, 10.0};
	yaml_node_t *at[8];
	char got[64];
	sect s;
	int type = 0;
	child(top, "engine", 1, engine_keys, &s);
	get_enum(&s, "type", engine_names, 1, &type);
	v->engine.type = (vsl_engine_type)type;
	for (size_t i = 0; i < 8; i++) {
		*out[i] = dflt[i];
		at[i] = get_num(&s, &spec[i], out[i]);
	}
	/* at[0] is mcr_rpm, at[1] ncr_rpm */
	if (at[0] && at[1] && v->engine.ncr_rpm > v->engine.mcr_rpm)
		serr(&s, at[1], "ncr_rpm", " must be <= mcr_rpm = %g (got %s)",
		     v->engine.mcr_rpm, desc(at[1], 0, got, sizeof got));
}

/* ---- engine orders ----------------------------------------------------- */

/* An order's speed must go the way its rpm (and pitch) drive the ship. */
static void check_order_speed(const sect *s, const yaml_node_t *at,
			      const char *key, double speed,
			      const vsl_engine_order *o)
{
	char got[64], drive[64];
	double dir = wh_sign(o->rpm) * (isnan(o->pitch) ? 1 : wh_sign(o->pitch));
	if (!at || !isfinite(o->rpm) || wh_sign(speed) == dir)
		return;
	snprintf(drive, sizeof drive, "rpm %g", o->rpm);
	if (!isnan(o->pitch))
		cat(drive, sizeof drive, " at pitch %g", o->pitch);
	desc(at, 0, got, sizeof got);
	if (dir > 0)
		serr(s, at, key, " must be > 0: %s is ahead (got %s)", drive,
		     got);
	else if (dir < 0)
		serr(s, at, key, " must be < 0: %s is astern (got %s)", drive,
		     got);
	else
		serr(s, at, key, " must be 0 at %s (got %s)", drive, got);
}

/* rpm within what the engine gives, pitch only for a controllable one. */
static void check_order_engine(const sect *s, const yaml_node_t *rpm_at,
			       const yaml_node_t *pitch_at,
			       const vsl_engine_order *o, const vsl_vessel *v)
{
	char got[64];
	if (rpm_at && o->rpm > v->engine.mcr_rpm)
		serr(s, rpm_at, "rpm", " must be <= engine.mcr_rpm = %g "
		     "(got %s)", v->engine.mcr_rpm,
		     desc(rpm_at, 0, got, sizeof got));
	if (rpm_at && o->rpm < -v->engine.reverse_rpm)
		serr(s, rpm_at, "rpm", " must be >= -engine.reverse_rpm = %g "
		     "(got %s)", -v->engine.reverse_rpm,
		     desc(rpm_at, 0, got, sizeof got));
	if (pitch_at && !v->propellers.controllable_pitch)
		serr(s, pitch_at, "pitch", " is only for a controllable-pitch "
		     "propeller (propellers.pitch is fixed)");
}

/* One order; returns its name node (for the duplicate check) or NULL. */
static yaml_node_t *load_order(ld *c, yaml_node_t *n, size_t i,
			       const vsl_vessel *v, vsl_engine_order *o)
{
	static const numspec rpm = {"rpm", WH_DIM_ROTATION, "rpm", REQ, 0, 0};
	static const numspec pitch = {"pitch", WH_DIM_NONE, NULL, 0, 0, 0};
	static const numspec sl = {"speed_loaded", WH_DIM_SPEED, "kn", 0, 0, 0};
	static const numspec sb = {"speed_ballast", WH_DIM_SPEED, "kn", 0, 0,
				   0};
	char path[48];
	sect s;
	snprintf(path, sizeof path, "engine_orders[%zu]", i);
	o->rpm = NAN;
	o->pitch = o->speed_loaded_mps = o->speed_ballast_mps = NAN;
	o->mark.line = (int)n->start_mark.line + 1;
	o->mark.col = (int)n->start_mark.column + 1;
	if (!sect_open(&s, c, n, path, order_keys))
		return NULL;
	yaml_node_t *name = get_str(&s, "name", 1, o->name, sizeof o->name);
	yaml_node_t *rpm_at = get_num(&s, &rpm, &o->rpm);
	yaml_node_t *pitch_at = get_num(&s, &pitch, &o->pitch);
	yaml_node_t *sl_at = get_num(&s, &sl, &o->speed_loaded_mps);
	yaml_node_t *sb_at = get_num(&s, &sb, &o->speed_ballast_mps);
	check_order_engine(&s, rpm_at, pitch_at, o, v);
	check_order_speed(&s, sl_at, "speed_loaded", o->speed_loaded_mps, o);
	check_order_speed(&s, sb_at, "speed_ballast", o->speed_ballast_mps, o);
	return name;
}

/* V5: by rpm descending, keeping the file's order among equals. */
static void sort_orders(vsl_engine_order *o, int n)
{
	for (int i = 1; i < n; i++) {
		vsl_engine_order x = o[i];
		int j = i;
		for (; j > 0 && o[j - 1].rpm < x.rpm; j--)
			o[j] = o[j - 1];
		o[j] = x;
	}
}

/* Report if name node names[i] repeats one of names[0..i) (NULL: none). */
static void check_unique_name(ld *c, const char *seq, size_t i,
			      yaml_node_t *const *names)
{
	for (size_t j = 0; j < i; j++)
		if (names[j] && !strcmp(sval(names[j]), sval(names[i]))) {
			err_at(c, names[i], "%s[%zu].name '%s' is already used "
			       "by %s[%zu] (line %d)", seq, i, sval(names[i]),
			       seq, j, (int)names[j]->start_mark.line + 1);
			return;
		}
}

static void load_orders(const sect *top, vsl_vessel *v)
{
	yaml_node_t *q = need_seq(top, "engine_orders", 1, "engine orders");
	if (!q)
		return;
	size_t n = n_items(q);
	yaml_node_t **names = wh_xcalloc(n, sizeof *names);
	v->orders = wh_xcalloc(n, sizeof *v->orders);
	v->n_orders = (int)n;
	int ahead = 0, unknown = 0;
	for (size_t i = 0; i < n; i++) {
		vsl_engine_order *o = &v->orders[i];
		names[i] = load_order(top->c, item(top->c, q, i), i, v, o);
		if (names[i])
			check_unique_name(top->c, "engine_orders", i, names);
		ahead |= o->rpm > 0;
		unknown |= isnan(o->rpm); /* already reported */
	}
	if (!ahead && !unknown)
		err_at(top->c, q, "engine_orders needs at least one ahead "
		       "order (rpm > 0)");
	free(names);
	sort_orders(v->orders, v->n_orders);
}

/* ---- conditions -------------------------------------------------------- */

static void load_coefs(const sect *cs, vsl_condition *k)
{
	char path[160];
	sect s;
	keypath(path, sizeof path, cs, "coefficients");
	if (!sect_open(&s, cs->c, need_value(cs, "coefficients", 1), path,
		       NULL))
		return;
	size_t n = n_pairs(s.node);
	if (n == 0) {
		serr(&s, NULL, NULL, " is empty: give the model's "
		     "coefficients");
		return;
	}
	k->coefs = wh_xcalloc(n, sizeof *k->coefs);
	yaml_node_pair_t *pairs = s.node->data.mapping.pairs.start;
	for (size_t i = 0; i < n; i++) {
		yaml_node_t *key = node(s.c, pairs[i].key);
		yaml_node_t *val = node(s.c, pairs[i].value);
		vsl_coef *cf = &k->coefs[k->n_coefs];
		if (key->type != YAML_SCALAR_NODE)
			continue; /* reported by sect_open */
		if (key->data.scalar.length >= sizeof cf->name) {
			serr(&s, key, NULL, ": coefficient name '%.40s...' is "
			     "too long (at most %zu bytes)", sval(key),
			     sizeof cf->name - 1);
			continue;
		}
		if (!read_number(&s, sval(key), val, WH_DIM_NONE, NULL,
				 &cf->value))
			continue;
		memcpy(cf->name, sval(key), key->data.scalar.length + 1);
		cf->mark.line = (int)key->start_mark.line + 1;
		cf->mark.col = (int)key->start_mark.column + 1;
		k->n_coefs++;
	}
}

/* Where set i stands among its neighbours (V4). */
static void check_tr_order(const sect *t, const yaml_node_t *eta_at,
			   int has_eta, size_t i, size_t n, double prev_eta,
			   double eta)
{
	char got[64];
	if (!has_eta && i + 1 < n)
		serr(t, t->node, NULL, " has no eta_min: only the last set may "
		     "leave it out");
	else if (has_eta && i + 1 == n)
		serr(t, eta_at, "eta_min", " must be left out in the last set, "
		     "which covers every eta below the others (got %s)",
		     desc(eta_at, 0, got, sizeof got));
	else if (has_eta && isfinite(eta) && isfinite(prev_eta) &&
		 !(eta < prev_eta))
		serr(t, eta_at, "eta_min", " must be < %g, the eta_min of the "
		     "set before: sets go from high eta to low (got %s)",
		     prev_eta, desc(eta_at, 0, got, sizeof got));
}

static void load_tr_sets(const sect *cs, vsl_condition *k)
{
	static const numspec spec[] = {
		{"eta_min", WH_DIM_NONE, NULL, 0, 0, 0},
		{"a", WH_DIM_NONE, NULL, REQ, 0, 0},
		{"b", WH_DIM_NONE, NULL, REQ, 0, 0},
		{"c", WH_DIM_NONE, NULL, REQ, 0, 0},
	};
	yaml_node_t *q = need_seq(cs, "thrust_resistance", 1,
				  "thrust-resistance sets");
	if (!q)
		return;
	size_t n = n_items(q);
	double prev = NAN;
	k->tr_sets = wh_xcalloc(n, sizeof *k->tr_sets);
	k->n_tr_sets = (int)n;
	for (size_t i = 0; i < n; i++) {
		vsl_tr_set *ts = &k->tr_sets[i];
		yaml_node_t *it = item(cs->c, q, i), *kn;
		char path[160];
		sect t;
		sfmt(path, sizeof path, "%s.thrust_resistance[%zu]",
			 cs->path, i);
		ts->mark.line = (int)it->start_mark.line + 1;
		ts->mark.col = (int)it->start_mark.column + 1;
		ts->eta_min = ts->a = ts->b = ts->c = NAN;
		if (!sect_open(&t, cs->c, it, path, tr_keys)) {
			prev = NAN;
			continue;
		}
		yaml_node_t *e = sect_find(&t, "eta_min", &kn);
		ts->has_eta_min = e && !is_null(e);
		yaml_node_t *eta_at = get_num(&t, &spec[0], &ts->eta_min);
		get_num(&t, &spec[1], &ts->a);
		get_num(&t, &spec[2], &ts->b);
		get_num(&t, &spec[3], &ts->c);
		check_tr_order(&t, eta_at ? eta_at : e, ts->has_eta_min, i, n,
			       prev, eta_at ? ts->eta_min : NAN);
		prev = ts->has_eta_min ? ts->eta_min : NAN;
	}
}

/* One condition; returns its name node (for the duplicate check). */
static yaml_node_t *load_condition(ld *c, yaml_node_t *n, size_t i,
				   const vsl_vessel *v, vsl_condition *k)
{
	static const numspec spec[] = {
		{"draft_fwd", WH_DIM_LENGTH, "m", REQ | GT, 0, 0},
		{"draft_aft", WH_DIM_LENGTH, "m", REQ | GT, 0, 0},
		{"displacement", WH_DIM_MASS, "t", REQ | GT, 0, 0},
		{"x_cg", WH_DIM_LENGTH, "m", 0, 0, 0},
		{"k_zz", WH_DIM_LENGTH, "m", GT, 0, 0},
		{"test_speed", WH_DIM_SPEED, "kn", REQ | GT, 0, 0},
	};
	double *out[] = {&k->draft_fwd_m, &k->draft_aft_m, &k->displacement_kg,
			 &k->x_cg_m, &k->k_zz_m, &k->test_speed_mps};
	const double dflt[] = {NAN, NAN, NAN, v->x_cg_m, v->k_zz_m, NAN};
	char path[48];
	int data = 0, speeds;
	sect s;
	snprintf(path, sizeof path, "conditions[%zu]", i);
	k->mark.line = (int)n->start_mark.line + 1;
	k->mark.col = (int)n->start_mark.column + 1;
	for (size_t j = 0; j < 6; j++)
		*out[j] = dflt[j];
	if (!sect_open(&s, c, n, path, condition_keys))
		return NULL;
	yaml_node_t *name = get_str(&s, "name", 1, k->name, sizeof k->name);
	get_enum(&s, "data", data_names, 0, &data);
	k->trial = data == 1;
	for (size_t j = 0; j < 6; j++)
		get_num(&s, &spec[j], out[j]);
	speeds = strcmp(k->name, "ballast") == 0;
	get_enum(&s, "speeds", speeds_names, 0, &speeds);
	k->speeds = speeds ? VSL_SPEEDS_BALLAST : VSL_SPEEDS_LOADED;
	get_str(&s, "source", 0, k->source, sizeof k->source);
	load_coefs(&s, k);
	load_tr_sets(&s, k);
	return name;
}

/* V3: "full load" first, the others in file order after it. */
static void put_full_load_first(ld *c, const yaml_node_t *q, vsl_vessel *v)
{
	int i = 0;
	while (i < v->n_conditions && strcmp(v->conditions[i].name,
					     "full load"))
		i++;
	if (i == v->n_conditions) {
		err_at(c, q, "conditions must include one named 'full load' "
		       "(the design condition every document starts from)");
		return;
	}
	vsl_condition fl = v->conditions[i];
	memmove(v->conditions + 1, v->conditions, (size_t)i * sizeof fl);
	v->conditions[0] = fl;
}

static void load_conditions(const sect *top, vsl_vessel *v)
{
	yaml_node_t *q = need_seq(top, "conditions", 1, "loading conditions");
	if (!q)
		return;
	size_t n = n_items(q);
	yaml_node_t **names = wh_xcalloc(n, sizeof *names);
	v->conditions = wh_xcalloc(n, sizeof *v->conditions);
	v->n_conditions = (int)n;
	for (size_t i = 0; i < n; i++) {
		vsl_condition *k = &v->conditions[i];
		names[i] = load_condition(top->c, item(top->c, q, i), i, v, k);
		if (names[i])
			check_unique_name(top->c, "conditions", i, names);
	}
	free(names);
	put_full_load_first(top->c, q, v);
}

/* ---- simulation -------------------------------------------------------- */

static void load_spiral(const sect *ss, vsl_vessel *v)
{
	static const numspec time = {"time", WH_DIM_TIME, "s", REQ | GE, 0, 0};
	numspec rudder = {"rudder", WH_DIM_ANGLE, "deg", REQ | GE | LE, -90, 90};
	char got[64];
	yaml_node_t *q = need_seq(ss, "spiral", 0, "rudder steps");
	if (!q)
		return;
	if (isfinite(v->rudder.max_angle_rad)) {
		rudder.hi = wh_rad2deg(v->rudder.max_angle_rad);
		rudder.lo = -rudder.hi;
	}
	size_t n = n_items(q);
	double prev = NAN;
	v->sim.spiral = wh_xcalloc(n, sizeof *v->sim.spiral);
	v->sim.n_spiral = (int)n;
	for (size_t i = 0; i < n; i++) {
		vsl_spiral_step *st = &v->sim.spiral[i];
		char path[64];
		sect t;
		snprintf(path, sizeof path, "simulation.spiral[%zu]", i);
		st->t_s = st->helm_rad = NAN;
		sect_open(&t, ss->c, item(ss->c, q, i), path, spiral_keys);
		yaml_node_t *at = get_num(&t, &time, &st->t_s);
		get_num(&t, &rudder, &st->helm_rad);
		if (at && isfinite(prev) && !(st->t_s > prev))
			serr(&t, at, "time", " must be > %g s, the time of the "
			     "step before (got %s)", prev,
			     desc(at, 0, got, sizeof got));
		prev = st->t_s;
	}
}

static void load_simulation(const sect *top, vsl_vessel *v)
{
	static const numspec spec[] = {
		{"output_interval", WH_DIM_TIME, "s", GT | LE, 0, 60},
		{"approach", WH_DIM_TIME, "s", GE, 0, 0},
		{"envelope_step", WH_DIM_ANGLE, "deg", GT | LE, 0, 90},
	};
	char got[64];
	sect s;
	child(top, "simulation", 0, simulation_keys, &s);
	v->sim.output_interval_s = 1.0;
	v->sim.approach_s = 60.0;
	v->sim.envelope_step_rad = wh_deg2rad(5.0);
	get_num(&s, &spec[0], &v->sim.output_interval_s);
	get_num(&s, &spec[1], &v->sim.approach_s);
	yaml_node_t *at = get_num(&s, &spec[2], &v->sim.envelope_step_rad);
	if (at && v->sim.envelope_step_rad > v->rudder.max_angle_rad)
		serr(&s, at, "envelope_step", " must be <= rudder.max_angle = "
		     "%g deg (got %s)", wh_rad2deg(v->rudder.max_angle_rad),
		     desc(at, 0, got, sizeof got));
	load_spiral(&s, v);
}

/* ---- the document ------------------------------------------------------ */

static void load_root(ld *c, yaml_node_t *root, vsl_vessel *v)
{
	char got[64];
	sect top;
	if (!root) {
		err_at(c, NULL, "the file is empty: a vessel file needs the "
		       "sections vessel, particulars, rudder, engine, "
		       "engine_orders and conditions");
		return;
	}
	if (root->type != YAML_MAPPING_NODE) {
		err_at(c, root, "a vessel file must be a mapping of sections "
		       "(vessel, particulars, ...) (got %s)",
		       desc(root, 1, got, sizeof got));
		return;
	}
	sect_open(&top, c, root, "", top_keys);
	load_identity(&top, v);
	load_particulars(&top, v);
	load_rudder(&top, v);
	load_propellers(&top, v);
	load_engine(&top, v);
	load_orders(&top, v);
	load_conditions(&top, v);
	load_simulation(&top, v);
}

/* A libyaml failure as "file:line:col: yaml syntax error: ...". */
static void yaml_failure(const yaml_parser_t *p, const char *file,
			 const char *text, size_t len, wh_diag *d)
{
	int line = (int)p->problem_mark.line + 1;
	int col = (int)p->problem_mark.column + 1;
	if (p->error == YAML_MEMORY_ERROR)
		wh_die(WH_EXIT_SOFTWARE, "out of memory reading '%s'", file);
	if (p->error == YAML_READER_ERROR) {
		size_t off = p->problem_offset < len ? p->problem_offset : len;
		line = col = 1;
		for (size_t i = 0; i < off; i++, col++)
			if (text[i] == '\n') {
				line++;
				col = 0;
			}
		wh_diag_error(d, file, line, col, "not readable as text: %s",
			      p->problem ? p->problem : "bad encoding");
		return;
	}
	if (p->context)
		wh_diag_error(d, file, line, col, "yaml syntax error: %s (%s "
			      "at line %d)", p->problem, p->context,
			      (int)p->context_mark.line + 1);
	else
		wh_diag_error(d, file, line, col, "yaml syntax error: %s",
			      p->problem ? p->problem : "unknown problem");
}

/* A second document in the stream is a mistake (or a syntax error). */
static void check_one_document(yaml_parser_t *p, ld *c, const char *text,
			       size_t len)
{
	yaml_document_t doc2;
	if (!yaml_parser_load(p, &doc2)) {
		yaml_failure(p, c->file, text, len, c->d);
		return;
	}
	yaml_node_t *r = yaml_document_get_root_node(&doc2);
	if (r)
		wh_diag_error(c->d, c->file, (int)r->start_mark.line + 1,
			      (int)r->start_mark.column + 1, "a vessel file "
			      "holds one YAML document; a second one starts "
			      "here");
	yaml_document_delete(&doc2);
}

/* What a vessel without errors is (vessel.h V1 to V5). */
static void assert_invariants(const vsl_vessel *v)
{
	assert(v->lpp_m > 0 && v->breadth_m > 0 && v->design_draft_m > 0);
	assert(v->displacement_kg > 0 && v->cb > 0 && v->cb <= 1);     /* V1 */
	assert(v->rudder.max_angle_rad > 0 &&
	       v->rudder.max_angle_rad <= WH_PI / 2 + 1e-12);
	assert(v->rudder.rate_rad_s > 0);                               /* V2 */
	assert(v->n_conditions >= 1 &&
	       !strcmp(v->conditions[0].name, "full load"));            /* V3 */
	for (int i = 0; i < v->n_conditions; i++) {
		const vsl_condition *c = &v->conditions[i];
		assert(c->test_speed_mps > 0 && c->n_tr_sets >= 1);
		assert(!c->tr_sets[c->n_tr_sets - 1].has_eta_min);
		for (int j = 1; j < c->n_tr_sets; j++)
			assert(c->tr_sets[j - 1].has_eta_min &&
			       (!c->tr_sets[j].has_eta_min ||
				c->tr_sets[j].eta_min <
				c->tr_sets[j - 1].eta_min));            /* V4 */
	}
	assert(v->n_orders >= 1 && v->orders[0].rpm > 0);
	for (int i = 1; i < v->n_orders; i++)
		assert(v->orders[i - 1].rpm >= v->orders[i].rpm);       /* V5 */
	(void)v;
}

vsl_vessel *vsl_load_text(const char *path, const char *text, size_t len,
			  wh_diag *d)
{
	int errors0 = d->errors;
	yaml_parser_t p;
	yaml_document_t doc;
	if (!yaml_parser_initialize(&p))
		wh_die(WH_EXIT_SOFTWARE, "out of memory");
	yaml_parser_set_input_string(&p, (const unsigned char *)text, len);
	if (!yaml_parser_load(&p, &doc)) {
		yaml_failure(&p, path, text, len, d);
		yaml_parser_delete(&p);
		return NULL;
	}
	ld c = {path, &doc, d};
	vsl_vessel *v = wh_xcalloc(1, sizeof *v);
	v->path = wh_xstrdup(path ? path : "");
	yaml_node_t *root = yaml_document_get_root_node(&doc);
	if (root)
		check_one_document(&p, &c, text, len);
	load_root(&c, root, v);
	yaml_document_delete(&doc);
	yaml_parser_delete(&p);
	if (d->errors > errors0) {
		vsl_free(v);
		return NULL;
	}
	assert_invariants(v);
	return v;
}

/* The whole file in a malloc'd buffer; NULL with errno set on failure. */
static char *read_file(const char *path, size_t *len_out)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	size_t len = 0, cap = 16384;
	char *buf = wh_xmalloc(cap);
	for (;;) {
		len += fread(buf + len, 1, cap - len, f);
		if (len < cap || len > (64u << 20))
			break;
		cap *= 2;
		buf = wh_xrealloc(buf, cap);
	}
	int e = ferror(f) ? errno : len > (64u << 20) ? EFBIG : 0;
	fclose(f);
	if (e) {
		free(buf);
		errno = e;
		return NULL;
	}
	*len_out = len;
	return buf;
}

vsl_vessel *vsl_load(const char *path, wh_diag *d)
{
	size_t len = 0;
	char *text = read_file(path, &len);
	if (!text) {
		wh_diag_error(d, NULL, 0, 0, "cannot read '%s': %s", path,
			      strerror(errno));
		return NULL;
	}
	vsl_vessel *v = vsl_load_text(path, text, len, d);
	free(text);
	return v;
}

void vsl_free(vsl_vessel *v)
{
	if (!v)
		return;
	for (int i = 0; i < v->n_conditions; i++) {
		free(v->conditions[i].coefs);
		free(v->conditions[i].tr_sets);
	}
	free(v->conditions);
	free(v->orders);
	free(v->sim.spiral);
	free(v->path);
	free(v);
}

/* ---- queries ----------------------------------------------------------- */

const vsl_condition *vsl_condition_by_name(const vsl_vessel *v,
					   const char *name)
{
	for (int i = 0; i < v->n_conditions; i++)
		if (!strcmp(v->conditions[i].name, name))
			return &v->conditions[i];
	return NULL;
}

double vsl_order_speed_mps(const vsl_engine_order *o, const vsl_condition *c)
{
	if (c && c->speeds == VSL_SPEEDS_BALLAST)
		return o->speed_ballast_mps;
	return o->speed_loaded_mps;
}

const char *vsl_ship_type_name(vsl_ship_type t)
{
	return (unsigned)t < 5 ? ship_names[t] : "?";
}

const char *vsl_engine_type_name(vsl_engine_type t)
{
	return (unsigned)t < 2 ? engine_names[t] : "?";
}

int vsl_imo_valid(const char *digits)
{
	int sum = 0;
	if (!digits || strlen(digits) != 7 ||
	    strspn(digits, "0123456789") != 7)
		return 0;
	for (int i = 0; i < 6; i++)
		sum += (digits[i] - '0') * (7 - i);
	return sum % 10 == digits[6] - '0';
}

double vsl_end_from_cg_m(const vsl_vessel *v, const vsl_condition *c,
			 double sign)
{
	double half = isfinite(v->loa_m) ? 0.5 * v->loa_m : 0.5 * v->lpp_m;
	return sign * half - c->x_cg_m;
}
