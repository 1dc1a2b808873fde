/*
 * fuzz_results.c - results.json read back (`assess -r`, `poster -r`): the
 * file as app_read_back reads it (app_read_results, then whether it is
 * of the sample vessel, with --force so that a foreign fingerprint goes
 * on), then each of the sample's conditions: its Figures from the JSON
 * (app_figures_from_json) and their Section 2 evaluation.  The CSV time
 * histories beside it are fuzz_csv's.
 *
 * app_read_results reports on stderr itself (make fuzz runs the targets
 * with -close_fd_mask=2).
 */
#include "fuzz.h"

#include <cjson/cJSON.h>

#include "app/app.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const vsl_vessel *v = fuzz_sample_vessel();
	const char *path = fuzz_file("results.json", data, size);
	cJSON *root;
	if (app_read_results(path, &root) != WH_EXIT_OK)
		return 0;
	wh_diag d;
	wh_diag_init(&d);
	char caveat[512];
	if (app_results_of(root, v, path, 1, caveat, sizeof caveat, &d) == 0)
		for (int i = 0; i < v->n_conditions; i++) {
			const vsl_condition *c = &v->conditions[i];
			const cJSON *jc = app_results_condition(root, c->name);
			if (!jc)
				break;
			meas_figures f;
			int ok = app_figures_from_json(jc, v->lpp_m, path, &f, &d) == 0;
			f.x_ref_m = app_midships_m(c); /* as app_read_back */
			if (ok) {
				crit_ship ship;
				crit_figures fig;
				crit_result res;
				app_crit_ship(v, c, &ship);
				crit_figures_of(&f, CRIT_SIDES_BOTH, &fig);
				crit_evaluate(&ship, &fig, &res);
			}
			meas_figures_free(&f);
		}
	wh_diag_free(&d);
	cJSON_Delete(root);
	return 0;
}
