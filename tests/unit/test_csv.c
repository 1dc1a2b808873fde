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
	refused("\n5.000,", "\n3.000,", ":13:1: time goes back");
	/* every value as the writer writes it, -?digits[.digits]: the
	 * first row (line 7) is t_s,x_m,y_m of 5 characters and a comma
	 * each, so heading_deg starts at column 19 */
	refused(",0.0000,5.00000,", ",nan,5.00000,",
		":8:19: heading_deg must be a decimal number such as -12.5 (got 'nan')");
	refused(",0.0000,5.00000,", ",inf,5.00000,",
		":8:19: heading_deg must be a decimal number such as -12.5 (got 'inf')");
	refused(",0.0000,5.00000,", ",-INF,5.00000,",
		":8:19: heading_deg must be a decimal number such as -12.5 (got '-INF')");
	refused(",0.0000,5.00000,", ",1e308,5.00000,",
		":8:19: heading_deg must be a decimal number such as -12.5 (got '1e308')");
	refused(",0.0000,5.00000,", ",0x1p3,5.00000,",
		":8:19: heading_deg must be a decimal number such as -12.5 (got '0x1p3')");
	refused(",0.0000,5.00000,", ",+1.0,5.00000,",
		":8:19: heading_deg must be a decimal number such as -12.5 (got '+1.0')");
	refused(",0.0000,5.00000,", ",1.,5.00000,",
		":8:19: heading_deg must be a decimal number such as -12.5 (got '1.')");
	refused(",0.0000,5.00000,", ",.5,5.00000,",
		":8:19: heading_deg must be a decimal number such as -12.5 (got '.5')");
	refused(",0.0000,5.00000,", ", 0.0000,5.00000,",
		":8:19: heading_deg must be a decimal number such as -12.5 (got ' 0.0000')");
	refused(",0.0000,5.00000,", ",,5.00000,",
		":8:19: heading_deg must be a decimal number such as -12.5 (got '')");
	/* decimal, but beyond MEAS_CSV_MAX_ABS (1e9), or beyond a double */
	refused(",0.0000,5.00000,", ",1000000000.5,5.00000,",
		":8:19: heading_deg must be within -1e+09 and 1e+09 (got '1000000000.5')");
	char huge[400];
	memset(huge, '9', 350);
	strcpy(huge + 350, ",5.00000,");
	huge[0] = ',';
	refused(",0.0000,5.00000,", huge,
		":8:19: heading_deg must be within -1e+09 and 1e+09 (got '");
	/* the extra columns are numbers too: speed_kn, the tenth field, after
	 * 0.000,0.000,0.000,0.0000,5.00000,-0.20000,0.0100000,35.0000,80.000, */
	refused(",80.000,", ",80.000,fast,",
		":8:68: speed_kn must be a decimal number such as -12.5 (got 'fast')");
	/* text: UTF-8, no NUL */
	refused("\"Ship\"", "\"Sh\xffip\"", ":2:14: not valid UTF-8 (byte 0xFF): a "
		"time history is UTF-8 text");
	refused("\"Ship\"", "\"Sh\xc0\xafip\"", ":2:14: not valid UTF-8 (byte 0xC0)");
	refused("\"Ship\"", "\"Sh\xed\xa0\x80ip\"", ":2:14: not valid UTF-8 (byte 0xED)");
	refused("execute times (s): 10.000", "execute times (s): 1e1",
		"execute times must be numbers in increasing order");
	refused("\n1.000,5.000,0.500,0.5730,", "\n1.000,5.000,0.500,190.5730,",
		"the heading jumps by 180 deg or more");
	refused("execute times (s): 10.000 20.000", "execute times (s): 20.000 10.000",
		"execute times must be numbers in increasing order");
	refused("execute times (s): 10.000 20.000", "execute times (s): 10.000 200.000",
		"execute times outside the rows' times");
	refused("t_s,x_m,", "time,x_m,", "not a time history of 'wheelhouse simulate'");
	refused("; manoeuvre: turning_starboard", "", "no manoeuvre name");
	refused("\n2.000,10.000,", "\n2.000;10.000,",
		":10:1: t_s must be a decimal number such as -12.5 (got '2.000;10.000')");
	refused("\n2.000,10.000,1.000,", "\n2.000,10.000,1.000\n",
		":10:19: expected 9 or more numbers separated by commas");
}

/* A NUL byte in the text (which fputs cannot write) is refused where it
 * stands, not taken for the end of the file. */
static void test_nul(void **state)
{
	meas_traj t, back;
	turn(&t);
	char *csv = meas_csv_write(&t, "Ship", "full load", "turning_starboard", 100, -100);
	size_t n = strlen(csv);
	strstr(csv, "\"Ship\"")[3] = '\0'; /* line 2, column 14 */
	FILE *f = fopen(path, "wb");
	assert_non_null(f);
	assert_int_equal(fwrite(csv, 1, n, f), n);
	fclose(f);
	char name[64];
	wh_diag d;
	wh_diag_init(&d);
	assert_int_equal(meas_csv_read(path, &back, name, sizeof name, &d), -1);
	assert_non_null(strstr(text_of(&d), ":2:14: a NUL byte: a time history is text\n"));
	assert_int_equal(back.n, 0);
	wh_diag_free(&d);
	meas_traj_free(&t);
	free(csv);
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
		cmocka_unit_test(test_nul),
	};
	int rc = cmocka_run_group_tests(tests, NULL, NULL);
	remove(path);
	return rc;
}
