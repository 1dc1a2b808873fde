/*
 * integ.h - internal to sim/: the integrator a manoeuvre drives.
 *
 * A manoeuvre fills an integ: an initial state, roots (up to
 * INTEG_MAX_ROOTS) with on_root, an optional timer with on_timer, an end
 * time.  Callbacks change inputs only through integ_helm, integ_autopilot
 * and integ_engine, which ask for the CVodeReInit that follows.
 */
#ifndef SIM_INTEG_H
#define SIM_INTEG_H

#include "sim/sim.h"

enum { IY_U, IY_V, IY_R, IY_PSI, IY_X, IY_Y, IY_HELM, IY_N };

#define INTEG_MAX_ROOTS 4
#define INTEG_MAX_SAMPLES 2000000 /* per manoeuvre: far above any real one */

/*
 * The bounds of a run (docs/model.md section 11, "Bounds"), in the ship's
 * own time unit L / U (the time it takes to run its length at the run's
 * reference speed u_ref_mps): the sample's 45 s.  A run ends by t_end_s,
 * its plan; it may take INTEG_STEPS_PER_LU steps per L / U of that plan
 * plus INTEG_STEPS_BASE (a normal run takes about 10 per L / U); and every
 * INTEG_STALL_STEPS consecutive steps must advance t by INTEG_STALL_LU
 * L / U at least (a mean step of 1e-4 L / U; a normal one is 0.1 L / U).
 */
#define INTEG_STEPS_PER_LU 200.0
#define INTEG_STEPS_BASE 10000L
#define INTEG_STALL_STEPS 1000L
#define INTEG_STALL_LU 0.1

typedef struct integ integ;
struct integ {
	const sim_ctx *x;
	const hyd_model *m;
	sim_run *run;

	/* inputs */
	double helm_cmd;
	int gear_moving;
	double gear_dir;
	int autopilot;
	double ap_target_psi, ap_kp, ap_kd;
	double ap_lag_s;   /* the gear's lag behind the autopilot's order */
	hyd_schedule sched;
	double t_sched0_s;

	/* the manoeuvre */
	int nroots;
	void (*roots)(integ *g, double t, const double *y, double *gout);
	/* a root crossed (dir +1 rising, -1 falling); return 1 to stop */
	int (*on_root)(integ *g, int which, int dir, double t, double *y);
	double t_timer_s; /* INFINITY: none; on_timer may set the next one */
	int (*on_timer)(integ *g, double t, double *y);
	double t_end_s;    /* the plan: the run ends here at the latest (I3) */
	double max_step_s; /* integ_init's default guards heading roots */
	double u_ref_mps;  /* the run's approach speed, for the range guard */
	void *user;

	/* run state */
	double dt_out_s;
	int need_reinit;
	int stop;
	double y_end[IY_N];
	long n_steps;      /* steps taken, for the bounds */
	int no_interp;     /* 1: every output row from CVodeGetDky (I4) */
	char solver_msg[256];
};

void integ_init(integ *g, const sim_ctx *x, sim_run *run);
int integ_run(integ *g, const double *y0);
void integ_derivs(const integ *g, double t, const double *y, double *dy);
void integ_push(integ *g, double t, const double *y);
double integ_rpm(const integ *g, double t);
void integ_helm(integ *g, double t, const double *y, double helm_rad,
		int execute);
void integ_autopilot(integ *g, double t, double target_psi, int execute);
void integ_engine(integ *g, double t, const hyd_schedule *s);

/* nvec.c: the serial vector v's arithmetic replaced by the same operations
 * compiled with the program (the library's are unoptimised); a clone of v
 * has them too.  Every result is the double the library's gives. */
struct _generic_N_Vector;
void integ_nvec_fast(struct _generic_N_Vector *v);
/* A clone of y to pass CVodeGetDky, which keeps the step's polynomial
 * (or NULL: out of memory); then out = that polynomial at s = (t - tn) / h
 * of the same step, the doubles CVodeGetDky gives (-1: none kept). */
struct _generic_N_Vector *integ_nvec_dky(struct _generic_N_Vector *y);
int integ_nvec_interp(struct _generic_N_Vector *dky, double s, double *out);

#endif
