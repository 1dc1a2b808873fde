/*
 * fuzz_csv.c - a CSV time history read back (`poster -r`, docs/
 * results-json.md "CSV time histories"): meas_csv_read from a file, the
 * run's name parsed with the manoeuvre table as pipeline.c's read_run
 * does, then the run measured as `poster -r` measures it again
 * (meas_figures_of at midships of a ship of the sample's length).
 */
#include "fuzz.h"

#include "measure/measure.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const char *path = fuzz_file("run.csv", data, size);
	wh_diag d;
	wh_diag_init(&d);
	meas_traj t;
	meas_run run = {0};
	if (meas_csv_read(path, &t, run.name, sizeof run.name, &d) == 0) {
		if (meas_run_parse(run.name, &run.m, &run.side, &run.param_rad) == 0) {
			meas_figures f;
			run.traj = &t;
			meas_figures_of(&run, 1, 0.0, "midships", 320.0, &f);
			meas_figures_free(&f);
		}
		meas_traj_free(&t);
	}
	wh_diag_free(&d);
	return 0;
}
