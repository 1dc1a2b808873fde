/*
 * reuse.c - a simulation read back from what `simulate` (or `run`) wrote:
 * DIR/results.json and one CSV time history per manoeuvre under
 * DIR/<condition>/, so that `poster -r DIR/results.json` draws the same
 * runs without simulating again.
 *
 * The results must be of this vessel file: every condition of the file is
 * looked up by name in results.json, and its runs are the CSV files of its
 * folder, each naming its manoeuvre in its second header line.  Runs come
 * back in the order a simulation makes them where the documents depend on
 * it: stopping in engine-order order, the envelope from port hard over to
 * starboard hard over.  The steady-turn curve is not in the files (the
 * poster does not draw it).
 */
#include "cli/cli.h"

#include <cjson/cJSON.h>
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* The manoeuvre a run's name says, its side and parameter. */
static void kind_of_name(const char *name, sim_run *r)
{
	static const struct {
		const char *prefix;
		sim_kind kind;
	} k[] = {{"turning_", SIM_TURNING}, {"zigzag_", SIM_ZIGZAG},
		 {"pullout_", SIM_PULLOUT}, {"spiral_", SIM_SPIRAL},
		 {"crash_stop", SIM_CRASH_STOP}, {"stopping/", SIM_STOPPING},
		 {"envelope_", SIM_ENVELOPE}, {"williamson_", SIM_WILLIAMSON}};
	r->kind = SIM_WILLIAMSON;
	for (size_t i = 0; i < sizeof k / sizeof k[0]; i++)
		if (!strncmp(name, k[i].prefix, strlen(k[i].prefix)))
			r->kind = k[i].kind;
	r->side = strstr(name, "starboard") ? 1 : strstr(name, "port") ? -1 : 0;
	r->param_rad = 0;
	if (r->kind == SIM_ENVELOPE && r->side != 0) {
		const char *deg = strrchr(name, '_');
		r->param_rad = r->side * wh_deg2rad(atof(deg + 1));
	}
}

/* One CSV time history into run; 0, or -1 with a message. */
static int read_csv(const char *path, sim_run *run, wh_diag *d)
{
	FILE *f = fopen(path, "r");
	if (!f) {
		wh_diag_error(d, path, 0, 0, "cannot read: %s", strerror(errno));
		return -1;
	}
	char line[1024];
	int lineno = 0, rc = 0, header = 0;
	meas_traj_init(&run->traj, "");
	while (fgets(line, sizeof line, f)) {
		lineno++;
		const char *m;
		if (line[0] == '#') {
			if ((m = strstr(line, "; manoeuvre: "))) {
				snprintf(run->name, sizeof run->name, "%s", m + 13);
				run->name[strcspn(run->name, "\r\n")] = 0;
			} else if (!strncmp(line, "# execute times (s):", 20)) {
				char *p = line + 20, *end;
				for (double t = strtod(p, &end); end != p; t = strtod(p, &end)) {
					meas_traj_add_execute(&run->traj, t);
					p = end;
				}
			}
			continue;
		}
		if (!header) {
			header = !strncmp(line, "t_s,x_m,y_m,heading_deg,u_mps,v_mps,r_rad_s,"
					  "rudder_deg,rpm", 52);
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
		meas_sample s = {x[0], x[1], x[2], wh_deg2rad(x[3]), x[4], x[5], x[6],
				 wh_deg2rad(x[7]), x[8]};
		meas_traj_push(&run->traj, &s);
	}
	fclose(f);
	if (rc == 0 && (!run->name[0] || run->traj.n < 2)) {
		wh_diag_error(d, path, 0, 0, "no manoeuvre name or fewer than two samples");
		rc = -1;
	}
	if (rc == 0)
		kind_of_name(run->name, run);
	return rc;
}

/* Where a run goes among the others: the order of sim_condition. */
static double run_rank(const vsl_vessel *v, const sim_run *r)
{
	if (r->kind == SIM_STOPPING) {
		for (int i = 0; i < v->n_orders; i++)
			if (!strcmp(r->name + 9, v->orders[i].name))
				return 1000 + i;
		return 1999;
	}
	if (r->kind == SIM_ENVELOPE)
		return 2000 + wh_rad2deg(r->param_rad);
	return (double)r->kind;
}

typedef struct ranked {
	double rank;
	int index;
} ranked;

static int by_rank(const void *a, const void *b)
{
	const ranked *x = a, *y = b;
	if (x->rank != y->rank)
		return (x->rank > y->rank) - (x->rank < y->rank);
	return x->index - y->index;
}

/* Runs in simulation order (qsort on ranks: no context in its compare). */
static void sort_runs(const vsl_vessel *v, sim_result *r)
{
	ranked *k = wh_xcalloc((size_t)r->n_runs + 1, sizeof *k);
	sim_run *out = wh_xcalloc((size_t)r->n_runs + 1, sizeof *out);
	for (int i = 0; i < r->n_runs; i++)
		k[i] = (ranked){run_rank(v, &r->runs[i]), i};
	qsort(k, (size_t)r->n_runs, sizeof *k, by_rank);
	for (int i = 0; i < r->n_runs; i++)
		out[i] = r->runs[k[i].index];
	free(r->runs);
	r->runs = out;
	free(k);
}

/* Does results.json list this run?  A CSV it does not list is left over
 * from an earlier run into the same folder. */
static int listed(const cJSON *jc, const sim_run *r)
{
	const cJSON *m = cJSON_GetObjectItemCaseSensitive(jc, "manoeuvres");
	switch (r->kind) {
	case SIM_STOPPING:
		return cJSON_GetObjectItemCaseSensitive(
			       cJSON_GetObjectItemCaseSensitive(m, "stopping"),
			       r->name + 9) != NULL;
	case SIM_ENVELOPE: {
		const cJSON *pts = cJSON_GetObjectItemCaseSensitive(
			cJSON_GetObjectItemCaseSensitive(m, "stopping_envelope"), "points");
		const cJSON *p;
		cJSON_ArrayForEach(p, pts) {
			const cJSON *deg = cJSON_GetObjectItemCaseSensitive(p, "rudder_deg");
			if (cJSON_IsNumber(deg) &&
			    fabs(deg->valuedouble - wh_rad2deg(r->param_rad)) < 1e-3)
				return 1;
		}
		return 0;
	}
	case SIM_SPIRAL:
		return cJSON_GetObjectItemCaseSensitive(m, "spiral") != NULL;
	default:
		return cJSON_GetObjectItemCaseSensitive(m, r->name) != NULL;
	}
}

static int read_condition(const vsl_vessel *v, const char *dir,
			  const cJSON *jc, sim_result *r, wh_diag *d)
{
	char sub[128], path[4300];
	cli_slug(r->cond->name, sub, sizeof sub);
	snprintf(path, sizeof path, "%s/%s", dir, sub);
	DIR *dd = opendir(path);
	if (!dd) {
		wh_diag_error(d, path, 0, 0, "cannot read the time histories of "
			      "condition \"%s\": %s", r->cond->name, strerror(errno));
		return -1;
	}
	const cJSON *nh = cJSON_GetObjectItemCaseSensitive(jc, "neutral_rudder_deg");
	const cJSON *rpm = cJSON_GetObjectItemCaseSensitive(jc, "test_rpm");
	r->neutral_helm_rad = cJSON_IsNumber(nh) ? wh_deg2rad(nh->valuedouble) : NAN;
	r->test_rpm = cJSON_IsNumber(rpm) ? rpm->valuedouble : NAN;
	int cap = 0, rc = 0;
	struct dirent *e;
	while ((e = readdir(dd)) && rc == 0) {
		size_t n = strlen(e->d_name);
		if (n < 5 || strcmp(e->d_name + n - 4, ".csv"))
			continue;
		if (r->n_runs == cap) {
			cap = cap ? 2 * cap : 64;
			r->runs = wh_xrealloc(r->runs, (size_t)cap * sizeof *r->runs);
		}
		sim_run *run = &r->runs[r->n_runs];
		memset(run, 0, sizeof *run);
		wh_buf file = {0};
		wh_buf_printf(&file, "%s/%s/%s", dir, sub, e->d_name);
		rc = read_csv(file.data, run, d);
		if (rc == 0 && !listed(jc, run)) {
			wh_diag_warn(d, file.data, 0, 0, "not in %s/results.json (left over "
				     "from an earlier run?): not used", dir);
			meas_traj_free(&run->traj);
		} else
			r->n_runs++;
		wh_buf_free(&file);
	}
	closedir(dd);
	if (rc == 0)
		sort_runs(v, r);
	return rc;
}

int cli_sim_from_results(vsl_vessel *v, const char *file, cli_sim *s)
{
	memset(s, 0, sizeof *s);
	s->v = v;
	cJSON *root;
	int rc = cli_read_results(file, &root);
	if (rc)
		return rc;
	char dir[4096];
	snprintf(dir, sizeof dir, "%s", file);
	char *slash = strrchr(dir, '/');
	if (slash)
		*slash = 0;
	else
		snprintf(dir, sizeof dir, ".");
	struct stat sv, sr;
	if (stat(v->path, &sv) == 0 && stat(file, &sr) == 0 && sv.st_mtime > sr.st_mtime)
		wh_warn("%s is newer than %s: the results may not be of this file; "
			"simulate again", v->path, file);
	wh_diag d;
	wh_diag_init(&d);
	s->models = wh_xcalloc((size_t)v->n_conditions, sizeof *s->models);
	s->results = wh_xcalloc((size_t)v->n_conditions, sizeof *s->results);
	const cJSON *conds = cJSON_GetObjectItemCaseSensitive(root, "conditions");
	for (int i = 0; i < v->n_conditions && rc == WH_EXIT_OK; i++) {
		const vsl_condition *c = &v->conditions[i];
		const cJSON *jc = NULL, *it;
		cJSON_ArrayForEach(it, conds) {
			const cJSON *nm = cJSON_GetObjectItemCaseSensitive(it, "name");
			if (cJSON_IsString(nm) && !strcmp(nm->valuestring, c->name))
				jc = it;
		}
		if (!jc) {
			wh_diag_error(&d, file, 0, 0, "no condition \"%s\" in it: not the "
				      "results of '%s'", c->name, v->path);
			rc = WH_EXIT_DATA;
			break;
		}
		s->n = i + 1;
		s->results[i].cond = c;
		if (read_condition(v, dir, jc, &s->results[i], &d) < 0)
			rc = WH_EXIT_DATA;
	}
	wh_diag_print(&d, stderr);
	wh_diag_free(&d);
	cJSON_Delete(root);
	return rc;
}
