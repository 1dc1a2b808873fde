/*
 * trials.h - sea-trial data: the Appendix 5 reporting forms, and
 * recordings in CSV and NMEA 0183 made into Trajectories with the
 * Appendix 6 current correction (docs/trials.md).
 *
 * A form holds the measured values a surveyor or a shipyard reports (Guide
 * Appendix 5, forms 1 and 2): ship data and, per manoeuvre, the port and
 * starboard results in ship lengths or degrees.  Values not reported are
 * NAN.  The loader checks every value and reports problems with
 * file:line:col like the vessel file.
 */
#ifndef TRL_TRIALS_H
#define TRL_TRIALS_H

#include "core/core.h"
#include "measure/measure.h"

enum { TRL_STBD = 0, TRL_PORT = 1 };

typedef struct trl_form {
	char *path;
	int by_shipyard;          /* 0: form 1 (surveyor), 1: form 2 (shipyard) */
	char surveyor[64];        /* form 1 */
	char shipyard[64];        /* form 2 */
	char representative[64];  /* form 2 */
	char trial_date[32];      /* as written, ISO 8601 checked */
	char signature[128];      /* the signature line text */

	/* ship data */
	char ship_name[64];
	char ship_type[32];       /* as vessel files spell it (vlcc ...) */
	double lpp_m, breadth_m, draft_m, cb, displacement_kg;
	double approach_speed_mps;
	double trim_m;            /* NAN when not given */
	char rudder_type[48], propeller_type[48], engine_type[32];
	int n_rudders, n_propellers; /* 0 when not given */
	double rudder_area_m2;    /* total; NAN when not given */
	int low_powered_large;    /* (2.14): TR < 20 L allowed */

	/* measured values, [TRL_STBD] and [TRL_PORT]; NAN = not reported */
	double td_L[2], ad_L[2];                 /* turning circle, in L */
	double os10_1_deg[2], os10_2_deg[2];     /* 10/10 zig-zag */
	double l10_L[2];                         /* distance to 10 deg, in L */
	double os20_1_deg[2];                    /* 20/20 zig-zag */
	int pullout_stable;                      /* 1 stable, 0 unstable, -1 n/a */
	double residual_rad_s[2];                /* pull-out, if reported */
	double hr_L, tr_L;                       /* crash stop */
	double loop_width_deg;                   /* NAN when no spiral */
	char spiral_type[16];                    /* inverse|simplified|direct|"" */
} trl_form;

/* Load and validate a form; NULL with every problem in *d. */
trl_form *trl_form_load(const char *path, wh_diag *d);
trl_form *trl_form_load_text(const char *path, const char *text, size_t len,
			     wh_diag *d);
void trl_form_free(trl_form *f);
/* The form's reported values as Figures (exact: as written), for the
 * criteria: turning, zig-zags, pull-out, crash stop, and the spiral's
 * stability and loop width.  Free with meas_figures_free. */
void trl_form_figures(const trl_form *f, meas_figures *out);

/* ==== recordings =========================================================
 *
 * A recording (an NMEA 0183 log, or a CSV time history with its column
 * map) becomes a trl_log: one epoch per time stamp, in strictly increasing
 * time, positions in a local plane about the first fix (x north, y east,
 * metres), angles in radians, speeds in m/s.  Anything not recorded at an
 * epoch is NAN.  Invariants of a log returned by trl_log_read (asserted
 * there):
 *   L1. n >= 2; t_s strictly increasing, t_s[0] = 0.
 *   L2. every epoch has a finite position of the centre of gravity and a
 *       finite heading (trl_log_locate fills gaps by interpolation);
 *       psi_rad is continuous (consecutive epochs differ by less than pi).
 */

#define TRL_MAX_ANTENNAS 2

/* A GPS antenna: the talker ID of its sentences ("" any) and where it is,
 * forward of and to starboard of the centre of gravity. */
typedef struct trl_antenna {
	char talker[3];
	double x_m, y_m;
} trl_antenna;

/* What a CSV column holds (trl_map.col[]). */
enum {
	TRL_COL_TIME, TRL_COL_X, TRL_COL_Y, TRL_COL_LAT, TRL_COL_LON,
	TRL_COL_HEADING, TRL_COL_SOG, TRL_COL_COG, TRL_COL_STW, TRL_COL_RUDDER,
	TRL_COL_RPM, TRL_COL_YAW_RATE, TRL_COL_WIND_SPEED, TRL_COL_WIND_ANGLE,
	TRL_N_COLS
};

typedef struct trl_column {
	char name[64];   /* the header's name; "" not mapped */
	double scale;    /* SI per unit of the file */
	double sign;     /* +1, or -1 (rudder: + port in the file) */
} trl_column;

/* The map of a recording (--map): its format, antennas, CSV columns, and
 * where and when the trial was. */
typedef struct trl_map {
	int format;                 /* TRL_FMT_* */
	trl_antenna ant[TRL_MAX_ANTENNAS];
	int n_ant;                  /* 0: one antenna at the centre of gravity */
	char delimiter;
	trl_column col[TRL_N_COLS];
	int wind_true;              /* CSV wind: 1 true, 0 relative */
	char date[16];              /* YYYY-MM-DD, "" unknown (NMEA: ZDA/RMC) */
	char place[96];
} trl_map;
enum { TRL_FMT_AUTO, TRL_FMT_NMEA, TRL_FMT_CSV };

/* The map file; 0, or -1 with every problem in d. */
int trl_map_load(const char *path, trl_map *m, wh_diag *d);
int trl_map_load_text(const char *path, const char *text, size_t len,
		      trl_map *m, wh_diag *d);
void trl_map_default(trl_map *m);

typedef struct trl_epoch {
	double t_s;
	int line;                   /* of its first sentence or its row */
	double lat_rad[TRL_MAX_ANTENNAS], lon_rad[TRL_MAX_ANTENNAS];
	double ax_m[TRL_MAX_ANTENNAS], ay_m[TRL_MAX_ANTENNAS]; /* antennas */
	double x_m, y_m;            /* centre of gravity */
	double psi_rad;             /* heading, continuous after locate */
	double gyro_rad;            /* HDT/THS as recorded, NAN */
	double sog_mps, cog_rad;
	double gx_mps, gy_mps;      /* the centre of gravity's velocity over
				       ground, after locate */
	int sog_ant;                /* the antenna whose speed sog_mps is */
	double stw_mps, stw_trans_mps;
	int stw_unsigned;           /* 1: stw_mps is a magnitude (VHW) */
	double r_rad_s, helm_rad, rpm;
	double wind_mps, wind_rad;  /* as recorded (wind_true says which) */
	int wind_true;
} trl_epoch;

/* Sentences of an NMEA log, as the import summary counts them. */
typedef struct trl_counts {
	long lines, sentences, used;
	long bad_checksum, no_checksum, malformed, unknown, no_fix, before_time;
} trl_counts;

typedef struct trl_log {
	char path[256];
	int format;                 /* TRL_FMT_NMEA or TRL_FMT_CSV */
	trl_epoch *e;
	int n, cap;
	double lat0_rad, lon0_rad;  /* the plane's origin: the first fix */
	double utc0_s;              /* time of day of epoch 0, NAN unknown */
	char date[16];              /* of epoch 0, "" unknown */
	trl_counts c;
	int two_antennas;           /* heading from the baseline available */
	int n_heading_check;        /* epochs with gyro and baseline heading */
	double heading_check_mean_rad, heading_check_max_rad;
	int has_stw, has_rot, has_wind, has_rpm, has_helm;
} trl_log;

/* Read a recording (NMEA unless map says CSV or the name ends .csv),
 * locate it (trl_log_locate) and check L1, L2: 0, or -1 with messages
 * naming path:line. */
int trl_log_read(const char *path, const trl_map *map, trl_log *out,
		 wh_diag *d);
/* The same on text in memory (the fuzz target, tests). */
int trl_log_read_text(const char *path, const char *text, size_t len,
		      const trl_map *map, trl_log *out, wh_diag *d);
void trl_log_free(trl_log *l);
/* Parse NMEA text into epochs (positions as latitude and longitude). */
int trl_nmea_parse(const char *path, const char *text, size_t len,
		   const trl_map *map, trl_log *out, wh_diag *d);
/* Parse a CSV recording by its map. */
int trl_csvlog_parse(const char *path, const char *text, size_t len,
		     const trl_map *map, trl_log *out, wh_diag *d);
/* Antenna positions into the plane, the centre of gravity, the heading
 * (gyro, else the antennas' baseline), the velocity over ground, the GPS
 * noise filtered (below) and the gaps filled: 0, or -1.
 * With the velocity over ground recorded (VTG, RMC, or a CSV's SOG and
 * COG), positions are its integral plus the GPS positions' difference
 * from it averaged over TRL_SMOOTH_S either side; without, the positions
 * are averaged over TRL_SMOOTH_BARE_S either side. */
#define TRL_SMOOTH_S 30.0
#define TRL_SMOOTH_BARE_S 5.0
/* Without a recorded speed over ground, positions and velocity from a
 * parabola fitted over TRL_FIT_S either side (log.c fit_positions). */
#define TRL_FIT_S 15.0
int trl_log_locate(trl_log *l, const trl_map *map, wh_diag *d);
/* A new epoch at the end of l, every value NAN. */
trl_epoch *trl_log_push(trl_log *l, double t_s, int line);
/* The first epoch at or after t_s (the last if none). */
int trl_log_index(const trl_log *l, double t_s);
/* The XOR checksum of an NMEA sentence's body (between '$' and '*'). */
unsigned trl_nmea_checksum(const char *body, size_t n);

/* ---- the local plane (geo.c) ---------------------------------------------
 * WGS-84 latitude and longitude (height 0) to the local tangent plane
 * (east, north, up) at the origin, through earth-centred coordinates:
 * x north, y east in metres.  Exact on the plane; against the geodesic
 * distance on the ellipsoid it is short by d^3 / (6 R^2), 4 mm at 10 km. */
void trl_geo_local(double lat0_rad, double lon0_rad, double lat_rad,
		   double lon_rad, double *x_m, double *y_m);

/* ==== segmentation (segment.c) ========================================== */

#define TRL_MAX_SEGMENTS 64
#define TRL_APPROACH_S 60.0        /* default steady approach before execute */
#define TRL_HELM_THRESHOLD_DEG 3.0 /* execute: rudder leaves its approach angle */

typedef struct trl_segment {
	char name[64];              /* a run name: "turning_starboard" */
	const meas_manoeuvre *m;
	double side, param_rad;
	double start_s, execute_s, end_s; /* log time */
	int line;                   /* of the segment's list item, or the log's
				       line at the execute */
} trl_segment;

typedef struct trl_plan {
	trl_segment seg[TRL_MAX_SEGMENTS];
	int n;
	char path[256];             /* the segments file, "" detected */
	double approach_s;
	double helm_threshold_rad;
	/* conditions of the trial (Section 4/2), NAN / -1 when not given */
	double depth_m;
	int sea_state, beaufort;
	char date[16], place[96], remarks[160];
} trl_plan;

void trl_plan_default(trl_plan *p);
/* The segments file: 0, or -1 with every problem in d. */
int trl_plan_load(const char *path, const trl_log *log, trl_plan *p,
		  wh_diag *d);
int trl_plan_load_text(const char *path, const char *text, size_t len,
		       const trl_log *log, trl_plan *p, wh_diag *d);
/* Detect the manoeuvres from the rudder and the shaft: turning circles,
 * zig-zags (10/10, 20/20) and crash stops.  Returns the count. */
int trl_detect(const trl_log *log, trl_plan *p, wh_diag *d);

/* ==== the Appendix 6 current (current.c) ================================ */

typedef struct trl_current {
	int found;                  /* 0: no turn of 720 deg, no correction */
	double vx_mps, vy_mps;      /* (A6.2): north, east */
	double speed_mps;           /* (A6.4) */
	double dir_rad;             /* the direction it sets towards */
	double rms_mps;             /* (A6.5) */
	int n;                      /* pairs of positions 360 deg apart */
	char from[160];             /* the runs it was taken from */
} trl_current;

/* The pairs of turn t (a turning circle from execute_s[0]), Vi of (A6.1):
 * with vc NULL added to the sums of Vi and counted in c; with vc the
 * current (A6.2), sum |Vi - Vc|^2 added to *sum_d2 for (A6.5).  0, or -1
 * with why[] when the turn is under 720 deg. */
int trl_current_add(trl_current *c, const meas_traj *t, double *sum_vx,
		    double *sum_vy, const double *vc, double *sum_d2, char *why,
		    size_t n);
/* The current of the turns t[0..n): 0 (c->found), or -1 with why[]. */
int trl_current_of(const meas_traj *const *t, int n, trl_current *c,
		   char *why, size_t why_n);

/* ==== trajectories (build.c) ============================================ */

/* The trajectory of segment s of log l, positions corrected by (A6.6) for
 * current c (NULL: none) with Q1 = Q at the segment's start and taken
 * from there (the origin), velocities through the water: out
 * initialised here.  0, or -1 with a message
 * (a manoeuvre cut short). */
int trl_trajectory(const trl_log *l, const trl_segment *s,
		   const trl_current *c, meas_traj *out, wh_diag *d);
/* The approach of segment s checked (steady heading and speed for
 * approach_s, speed 90 to 100 % of test_speed_mps): warnings into d.
 * Its mean speed through the water, rpm and helm into the outputs. */
void trl_check_approach(const trl_log *l, const trl_plan *p,
			const trl_segment *s, const meas_traj *t,
			double test_speed_mps, double *speed_mps, double *rpm,
			double *helm_rad, wh_diag *d);
/* Beaufort number of a wind speed (WMO code 1100 upper limits). */
int trl_beaufort(double wind_mps);

#endif
