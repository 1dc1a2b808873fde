/*
 * geo.c - latitude and longitude to the local plane of a trial.
 *
 * WGS-84 (a = 6378137 m, f = 1/298.257223563), heights taken as 0 on the
 * ellipsoid: both points to earth-centred earth-fixed coordinates, their
 * difference turned into east, north, up at the origin, and the plane
 * keeps east and north.  For the few kilometres of a trial area this is
 * closer to the ellipsoid's geodesic distance than the GPS itself: a point
 * d from the origin is placed d - d^3 / (6 R^2) from it (4 mm at 10 km;
 * docs/trials.md "The local plane"; tests/unit/test_trials.c checks it
 * against Vincenty's inverse geodesic).
 */
#include "trials/trials.h"

#include <math.h>

#define WGS84_A_M 6378137.0
#define WGS84_F (1 / 298.257223563)

static void ecef(double lat, double lon, double out[3])
{
	double e2 = WGS84_F * (2 - WGS84_F);
	double s = sin(lat), nu = WGS84_A_M / sqrt(1 - e2 * s * s);
	out[0] = nu * cos(lat) * cos(lon);
	out[1] = nu * cos(lat) * sin(lon);
	out[2] = nu * (1 - e2) * s;
}

void trl_geo_local(double lat0_rad, double lon0_rad, double lat_rad,
		   double lon_rad, double *x_m, double *y_m)
{
	double o[3], p[3];
	ecef(lat0_rad, lon0_rad, o);
	ecef(lat_rad, lon_rad, p);
	double d[3] = {p[0] - o[0], p[1] - o[1], p[2] - o[2]};
	double sl = sin(lat0_rad), cl = cos(lat0_rad);
	double so = sin(lon0_rad), co = cos(lon0_rad);
	double east = -so * d[0] + co * d[1];
	double north = -sl * co * d[0] - sl * so * d[1] + cl * d[2];
	*x_m = north;
	*y_m = east;
}
