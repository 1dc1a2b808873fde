/*
 * cli.h - the subcommands of wheelhouse and the results files they write.
 *
 * main.c only dispatches; everything a test should reach lives in the
 * other files of this folder and is declared here.
 */
#ifndef CLI_CLI_H
#define CLI_CLI_H

#include "assess/assess.h"
#include "sim/sim.h"
#include "trials/trials.h"

struct cJSON;

/* The simulation of a whole vessel: one sim_result per condition. */
typedef struct cli_sim {
	vsl_vessel *v;
	hyd_model *models;
	sim_result *results;
	int n;
} cli_sim;

/* Load `path` and build every condition's model.  Returns 0, or an exit
 * code (65 bad data, 66 missing file) with messages printed. */
int cli_load(const char *path, vsl_vessel **out);
/* Simulate every condition.  0, or 70 with messages printed. */
int cli_simulate_all(vsl_vessel *v, cli_sim *s);
void cli_sim_free(cli_sim *s);
/* A fresh simulation, or (results_json not NULL) cli_sim_from_results. */
int cli_sim_get(vsl_vessel *v, const char *results_json, cli_sim *s);
/* The same read back from a results.json of 'simulate' or 'run' and the
 * CSV time histories beside it (no steady-turn curve).  0, or an exit code
 * with messages printed. */
int cli_sim_from_results(vsl_vessel *v, const char *results_json, cli_sim *s);
/* A results.json as a tree: 0, or 66 / 65 with a message. */
int cli_read_results(const char *file, struct cJSON **out);

/* Queue simulate's files (a CSV per run, results.json) for DIR into o:
 * 0, -1 (cannot), -2 (two runs would make one file name). */
int cli_queue_simulation(const cli_sim *s, const char *dir, wh_out *o,
			 wh_diag *d);
/* The end of a command that writes files: commit the output set when rc
 * is 0 (else, or if that fails, write nothing), print and free d.
 * Returns rc, or 73 when the commit failed. */
int cli_finish(wh_out *o, wh_diag *d, int rc);
/* Queue DIR/file holding text (freed). */
int cli_queue_text(wh_out *o, const char *dir, const char *file, char *text,
		   wh_diag *d);

/* results.json as a tree (cJSON_Delete it) and as text (free it). */
struct cJSON *cli_results_tree(const cli_sim *s);
/* Add a number rounded to `decimals`; null when not finite (never NaN). */
void cli_json_num(struct cJSON *o, const char *key, double x, int decimals);
char *cli_results_json(const cli_sim *s);

/* The criteria's view of a vessel condition, and the figures they need
 * read from a results.json condition's "manoeuvres" object. */
void cli_crit_ship(const vsl_vessel *v, const vsl_condition *c, crit_ship *s);
/* Which sides a criterion averages (Section 2/1: both). */
enum { CLI_SIDE_STBD = 1, CLI_SIDE_PORT = 2, CLI_SIDES_BOTH = 3 };
void cli_figures_from_json(const struct cJSON *manoeuvres, int sides,
			   crit_figures *f);
struct cJSON *cli_assessment_json(const crit_result *r);
void cli_assessment_text(FILE *f, const char *title, const crit_ship *s,
			 const crit_result *r);
/* One run's time history as CSV with a described header (caller frees). */
char *cli_run_csv(const vsl_vessel *v, const vsl_condition *c,
		  const sim_run *run);
/* File-system friendly name: lower case, [a-z0-9._-]. */
void cli_slug(const char *in, char *out, size_t n);

/* Subcommands: each returns an exit code. */
int cli_cmd_simulate(int argc, char **argv);
int cli_cmd_bench(int argc, char **argv);
int cli_cmd_assess(int argc, char **argv);
int cli_cmd_check(int argc, char **argv);
int cli_cmd_plot(int argc, char **argv);
int cli_cmd_poster(int argc, char **argv);
int cli_cmd_run(int argc, char **argv);
/* "png,pdf,svg" into DL_* flags: 0, or -1 for anything else. */
int cli_parse_formats(const char *s, int *out);
/* The Section 2 assessment of condition i of a simulation (both sides). */
void cli_assess_result(const cli_sim *s, int i, crit_ship *ship,
		       crit_result *res);

struct dl_doc;
struct doc_source;
/* What the documents draw of a simulated condition (free with
 * cli_doc_source_free; it points into r). */
void cli_doc_source(const vsl_vessel *v, const sim_result *r,
		    struct doc_source *src);
void cli_doc_source_free(struct doc_source *src);
/* Render a document as every format in `formats` (DL_PNG | DL_PDF |
 * DL_SVG) into DIR/BASE.ext through the output set: the PDF holds every
 * page; a PNG and an SVG are written per page (BASE-1.png, BASE-2.png ...
 * when there is more than one). */
int cli_render_outputs(const struct dl_doc *doc, const char *dir,
		       const char *base, int formats, double dpi, wh_out *o,
		       wh_diag *d);
struct doc_template;
struct doc_block_spec;
/* A template: path, else the bundled file of that name (templates/, found
 * as the fonts are, or $WHEELHOUSE_TEMPLATES).  NULL with a message. */
struct doc_template *cli_template(const char *path, const char *bundled,
				  const char *kind,
				  const struct doc_block_spec *specs, int max_pages,
				  wh_diag *d);
/* The poster of a simulation on a page of w x h (0: the template's paper),
 * the ballast condition named (NULL: the first with ballast speeds). */
int cli_poster_doc(const cli_sim *s, const struct doc_template *t,
		   const char *ballast, double w_pt, double h_pt,
		   struct dl_doc *doc, wh_diag *d);
/* The pilot-card layouts (templates/pilot-card-NAME.yaml). */
enum { CLI_N_CARDS = 3 };
extern const char *const cli_card_layouts[CLI_N_CARDS + 1];
/* Queue DIR/pilot-card-NAME.{pdf,png} of each layout in the bit set
 * `layouts` (1 << index), blank when now is NULL.  0 or an exit code. */
int cli_queue_cards(const cli_sim *s, int layouts, const char *template_path,
		    const vsl_now *now, const char *paper, int formats,
		    double dpi, const char *dir, wh_out *o, wh_diag *d);
int cli_cmd_pilot_card(int argc, char **argv);
int cli_cmd_help(int argc, char **argv);
void cli_usage(FILE *f);

#endif
