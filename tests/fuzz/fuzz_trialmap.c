/*
 * fuzz_trialmap.c - the YAML files of `import`: the input read as a
 * recording's map (--map) and as a segments file (--segments) against a
 * small fixed log of an hour from 10:00:00 UTC.
 */
#include "fuzz.h"

#include <stdlib.h>

#include "trials/trials.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	char *text = fuzz_text(data, size);
	wh_diag d;
	wh_diag_init(&d);
	trl_map m;
	trl_map_load_text("map.yaml", text, size, &m, &d);
	trl_log l = {0};
	trl_log_push(&l, 0, 1);
	trl_log_push(&l, 3600, 2);
	l.utc0_s = 36000;
	trl_plan p;
	trl_plan_load_text("segments.yaml", text, size, &l, &p, &d);
	trl_log_free(&l);
	wh_diag_free(&d);
	free(text);
	return 0;
}
