/*
 * test_csv.c - the time-history CSV (measure/csv.c): written and read back
 * to the printed precision, and every broken file refused with its line,
 * never a trajectory that breaks the Trajectory invariants T1-T3.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "measure/measure.h"
#include "edit.h"

/* A turn to starboard at 0.01 rad/s, sampled every second. */
static void turn(meas_traj *t)
{
	meas_traj_init(t, "turning_starboard");
	for (int i = 0; i <= 100; i++) {
		meas_sample s = {i, 5.0 * i, 0.5 * i, 0.01 * i, 5, -0.2, 0.01,
				 wh_deg2rad(35), 80};
		meas_traj_push(t, &s);
	}
	meas_traj_add_execute(t, 10);
	meas_traj_add_execute(t, 20);
}

static char path[] = "build/test_csv.XXXXXX";

/* Read text back as a CSV file: 0 or -1, the message in d. */
static int read_text(const char *text, meas_traj *t, char *name, wh_diag *d)
{
	FILE *f = fopen(path, "w");
	assert_non_null(f);
	fputs(text, f);
	fclose(f);
	return meas_csv_read(path, t, name, 64, d);
}

static void test_round_trip(void **state)
{
	meas_traj t, back;
	turn(&t);
	char *csv = meas_csv_write(&t, "Ship", "full load", "turning_starboard", 100, -100);
	char name[64];
	wh_diag d;
	wh_diag_init(&d);
	assert_int_equal(read_text(csv, &back, name, &d), 0);
	assert_string_equal(name, "turning_starboard");
	assert_int_equal(back.n, t.n);
	assert_true(meas_traj_ok(&back));
	assert_int_equal(back.n_execute, 2);
	assert_true(back.execute_s[1] == 20);
	for (int i = 0; i < t.n; i++) {
		assert_true(fabs(back.s[i].x_m - t.s[i].x_m) <= 5e-4);
		assert_true(fabs(back.s[i].psi_rad - t.s[i].psi_rad) <= wh_deg2rad(5e-5));
		assert_true(fabs(back.s[i].r_rad_s - t.s[i].r_rad_s) <= 5e-8);
	}
	/* the bow track is a column: 100 m ahead of the centre of gravity */
	assert_non_null(strstr(csv, "x_bow_m"));
	meas_traj_free(&back);
	meas_traj_free(&t);
	free(csv);
	wh_diag_free(&d);
}

/* One edit of a good file, and the message it must give. */
static void refused(const char *from, const char *to, const char *msg)
{
	meas_traj t, back;
	turn(&t);
	char *csv = meas_csv_write(&t, "Ship", "full load", "turning_starboard", 100, -100);
	char *bad = replaced(csv, from, to);
	char name[64];
	wh_diag d;
	wh_diag_init(&d);
	assert_int_equal(read_text(bad, &back, name, &d), -1);
	if (!strstr(text_of(&d), msg)) {
		print_error("wanted '%s', got '%s'\n", msg, text_of(&d));
		fail();
	}
	assert_int_equal(back.n, 0);
	meas_traj_free(&t);
	free(csv), free(bad);
	wh_diag_free(&d);
}

static void test_refused(void **state)
{
	refused("\n5.000,", "\n3.000,", ":12:1: time goes back");
	refused(",0.0000,5.00000,", ",nan,5.00000,", "every value must be a finite number");
	refused("\n1.000,5.000,0.500,0.5730,", "\n1.000,5.000,0.500,190.5730,",
		"the heading jumps by 180 deg or more");
	refused("execute times (s): 10.000 20.000", "execute times (s): 20.000 10.000",
		"execute times must be numbers in increasing order");
	refused("execute times (s): 10.000 20.000", "execute times (s): 10.000 200.000",
		"execute times outside the rows' times");
	refused("t_s,x_m,", "time,x_m,", "not a time history of 'wheelhouse simulate'");
	refused("; manoeuvre: turning_starboard", "", "no manoeuvre name");
	refused("\n2.000,10.000,", "\n2.000;10.000,", "expected 9 or more numbers");
}

int main(void)
{
	int fd = mkstemp(path);
	if (fd < 0)
		return 1;
	close(fd);
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_round_trip),
		cmocka_unit_test(test_refused),
	};
	int rc = cmocka_run_group_tests(tests, NULL, NULL);
	remove(path);
	return rc;
}
