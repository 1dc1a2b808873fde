/*
 * common.c - the helpers of fuzz.h, linked into every fuzz target.
 * Setup failures (no temporary folder, the sample does not load) abort:
 * the target cannot run, and a fuzzer must not take that for the input's
 * fault quietly.
 */
#include "fuzz.h"

#include <dirent.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "core/core.h"
#include "vessel/vessel.h"

static char dir[4096];
static char file[4200];

char *fuzz_text(const uint8_t *data, size_t size)
{
	char *t = wh_xmalloc(size + 1);
	if (size)
		memcpy(t, data, size);
	t[size] = 0;
	return t;
}

/* Remove the folder and what is in it (our files and links only). */
static void cleanup(void)
{
	DIR *d = opendir(dir);
	struct dirent *e;
	char p[4400];
	while (d && (e = readdir(d))) {
		if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
			continue;
		snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
		unlink(p);
	}
	if (d)
		closedir(d);
	rmdir(dir);
}

const char *fuzz_dir(void)
{
	if (dir[0])
		return dir;
	/* WH_FUZZ_TMP: where run.sh wants them (it removes what a crashed or
	 * killed process, which never gets to cleanup(), leaves there) */
	const char *tmp = getenv("TMPDIR"), *base = getenv("WH_FUZZ_TMP");
	if (!base || !*base)
		base = "/dev/shm";
	snprintf(dir, sizeof dir, "%s/wh-fuzz.XXXXXX", base);
	if (access(base, W_OK) != 0 || !mkdtemp(dir)) {
		snprintf(dir, sizeof dir, "%s/wh-fuzz.XXXXXX", tmp && *tmp ? tmp : "/tmp");
		if (!mkdtemp(dir)) {
			perror("fuzz: mkdtemp");
			abort();
		}
	}
	atexit(cleanup);
	/* the bundled templates beside the input, for `inherit:` */
	DIR *d = opendir(WH_FUZZ_TOP "/templates");
	struct dirent *e;
	char from[4400], to[4400];
	while (d && (e = readdir(d))) {
		size_t n = strlen(e->d_name);
		if (n < 6 || strcmp(e->d_name + n - 5, ".yaml"))
			continue;
		snprintf(from, sizeof from, "%s/templates/%s", WH_FUZZ_TOP, e->d_name);
		snprintf(to, sizeof to, "%s/%s", dir, e->d_name);
		if (symlink(from, to) != 0) {
			perror("fuzz: symlink");
			abort();
		}
	}
	if (d)
		closedir(d);
	return dir;
}

const char *fuzz_file(const char *name, const uint8_t *data, size_t size)
{
	snprintf(file, sizeof file, "%s/%s", fuzz_dir(), name);
	int fd = open(file, O_WRONLY | O_CREAT | O_TRUNC, 0600);
	size_t done = 0;
	while (fd >= 0 && done < size) {
		ssize_t k = write(fd, data + done, size - done);
		if (k <= 0)
			break;
		done += (size_t)k;
	}
	if (fd < 0 || done < size || close(fd) != 0) {
		perror("fuzz: writing the input");
		abort();
	}
	return file;
}

const struct vsl_vessel *fuzz_sample_vessel(void)
{
	static vsl_vessel *v;
	if (!v) {
		wh_diag d;
		wh_diag_init(&d);
		v = vsl_load(WH_FUZZ_TOP "/samples/abs-vlcc.yaml", &d);
		if (!v) {
			wh_diag_print(&d, stderr);
			abort();
		}
		wh_diag_free(&d);
	}
	return v;
}
