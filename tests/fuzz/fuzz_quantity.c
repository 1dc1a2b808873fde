/*
 * fuzz_quantity.c - the unit parser, wh_parse_quantity ("15 kn",
 * "2.3 deg/s"): the first byte picks the dimension (and with it the
 * default unit a bare number takes, as the loaders give it), the rest is
 * the text.  A value parsed must be finite (the parser refuses NaN and
 * infinities) and a failure must say why.
 */
#include "fuzz.h"

#include <assert.h>
#include <math.h>
#include <stdlib.h>

#include "core/core.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	static const struct {
		wh_dim dim;
		const char *unit;
	} dims[] = {
		{WH_DIM_NONE, NULL},          {WH_DIM_NONE, "ship lengths"},
		{WH_DIM_LENGTH, "m"},         {WH_DIM_AREA, "m2"},
		{WH_DIM_SPEED, "kn"},         {WH_DIM_ANGLE, "deg"},
		{WH_DIM_RATE, "deg/s"},       {WH_DIM_TIME, "s"},
		{WH_DIM_MASS, "t"},           {WH_DIM_ROTATION, "rpm"},
		{WH_DIM_POWER, "kW"},
	};
	if (size == 0)
		return 0;
	size_t k = data[0] % (sizeof dims / sizeof dims[0]);
	char *text = fuzz_text(data + 1, size - 1);
	char why[160] = "";
	double x = NAN;
	if (wh_parse_quantity(text, dims[k].dim, dims[k].unit, &x, why, sizeof why) == 0)
		assert(isfinite(x));
	else
		assert(why[0]);
	free(text);
	return 0;
}
