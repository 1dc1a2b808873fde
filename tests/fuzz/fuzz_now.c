/*
 * fuzz_now.c - the condition of the day (`pilot-card --condition`,
 * wheelhouse-vessel(5) THE CONDITION OF THE DAY): vsl_now_load from a
 * file, checked against the sample vessel.
 */
#include "fuzz.h"

#include "vessel/vessel.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const vsl_vessel *v = fuzz_sample_vessel();
	const char *path = fuzz_file("now.yaml", data, size);
	wh_diag d;
	wh_diag_init(&d);
	vsl_now n;
	if (vsl_now_load(path, v, &n, &d) == 0)
		(void)vsl_now_given(&n);
	wh_diag_free(&d);
	return 0;
}
