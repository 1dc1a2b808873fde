/*
 * fuzz_vessel.c - the vessel file (wheelhouse-vessel(5)): vsl_load_text,
 * then, as app_load does, the model of every condition (hyd_build checks
 * the coefficient names and the mass matrix).  No simulation: a valid
 * vessel is where the loader's work ends.
 */
#include "fuzz.h"

#include <stdlib.h>

#include "model/model.h"
#include "vessel/vessel.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	wh_diag d;
	wh_diag_init(&d);
	vsl_vessel *v = vsl_load_text("fuzz.yaml", (const char *)data, size, &d);
	for (int i = 0; v && i < v->n_conditions; i++) {
		hyd_model m;
		if (hyd_build(v, &v->conditions[i], &m, &d) == 0)
			hyd_free(&m);
	}
	vsl_free(v);
	wh_diag_free(&d);
	return 0;
}
