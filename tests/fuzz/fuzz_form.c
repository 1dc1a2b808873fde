/*
 * fuzz_form.c - the Appendix 5 sea-trial form (wheelhouse-form(5)):
 * trl_form_load_text, then what `assess --form` does with a form that
 * loads: its Figures, the criteria's figures of both sides, the Section 2
 * evaluation.
 */
#include "fuzz.h"

#include "assess/assess.h"
#include "trials/trials.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	wh_diag d;
	wh_diag_init(&d);
	trl_form *f = trl_form_load_text("fuzz.yaml", (const char *)data, size, &d);
	if (f) {
		/* the ship as the form gives it (app/assess.c form_ship) */
		crit_ship ship = {f->lpp_m, f->displacement_kg / 1000, f->cb,
				  f->approach_speed_mps, f->low_powered_large, 1};
		meas_figures mf;
		crit_figures fig;
		crit_result res;
		trl_form_figures(f, &mf);
		crit_figures_of(&mf, CRIT_SIDES_BOTH, &fig);
		meas_figures_free(&mf);
		crit_evaluate(&ship, &fig, &res);
	}
	trl_form_free(f);
	wh_diag_free(&d);
	return 0;
}
