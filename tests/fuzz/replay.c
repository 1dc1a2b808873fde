/*
 * replay.c - a main for a fuzz target without libFuzzer: each argument
 * is a file, or a folder whose files are read (not recursively), and
 * each file is passed to LLVMFuzzerTestOneInput once.  `make test` runs
 * the committed corpus tests/fuzz/corpus/<target>/ through it, in the
 * plain build and under ASan+UBSan (which then catch a crash, UB or a
 * leak as the fuzzer would), so a regression fails the suite without
 * clang.
 *
 * Usage: replay_<target> [-t SECONDS] FILE|DIR...
 *
 * Each input gets SECONDS (default 10, generous against the fuzzer's 1 s:
 * the sanitizer build is slower and shares the machine) before it counts
 * as a hang.  Names the file before running it (on stderr, so that a
 * sanitizer's report follows its name), then prints "replayed N inputs".
 * Exits 0 when every input ran; 1 on a hang or an unreadable file; a
 * crash or a sanitizer ends the process with its own status.
 */
#include "fuzz.h"

#include <dirent.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static const char *current;

static void on_alarm(int sig)
{
	(void)sig;
	static const char msg[] = "replay: hang: the input took too long: ";
	(void)!write(2, msg, sizeof msg - 1);
	(void)!write(2, current, strlen(current));
	(void)!write(2, "\n", 1);
	_exit(1);
}

/* Run the file at path: 0, or -1 when it cannot be read (said). */
static int run_file(const char *path, unsigned seconds)
{
	FILE *f = fopen(path, "rb");
	struct stat st;
	if (!f || fstat(fileno(f), &st) != 0) {
		perror(path);
		if (f)
			fclose(f);
		return -1;
	}
	/* exactly the file's bytes, as the fuzzer passes them: ASan then
	 * catches a read past the end */
	size_t n = (size_t)st.st_size;
	uint8_t *input = malloc(n ? n : 1);
	int bad = !input || fread(input, 1, n, f) != n;
	fclose(f);
	if (bad) {
		fprintf(stderr, "replay: cannot read %s\n", path);
		free(input);
		return -1;
	}
	current = path;
	fprintf(stderr, "replay: %s\n", path);
	alarm(seconds);
	LLVMFuzzerTestOneInput(input, n);
	alarm(0);
	free(input);
	return 0;
}

static int by_name(const void *a, const void *b)
{
	return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Every regular file of dir, in name order: 0, or -1. */
static int run_dir(const char *dir, unsigned seconds, int *count)
{
	DIR *d = opendir(dir);
	if (!d) {
		perror(dir);
		return -1;
	}
	char **names = NULL;
	size_t n = 0, cap = 0;
	struct dirent *e;
	while ((e = readdir(d))) {
		if (e->d_name[0] == '.')
			continue;
		if (n == cap) {
			cap = cap ? 2 * cap : 64;
			char **p = realloc(names, cap * sizeof *names);
			if (!p)
				break;
			names = p;
		}
		size_t len = strlen(dir) + strlen(e->d_name) + 2;
		if (!(names[n] = malloc(len)))
			break;
		snprintf(names[n++], len, "%s/%s", dir, e->d_name);
	}
	closedir(d);
	if (n)
		qsort(names, n, sizeof *names, by_name);
	int rc = 0;
	for (size_t i = 0; i < n; i++) {
		struct stat st;
		if (stat(names[i], &st) == 0 && S_ISREG(st.st_mode)) {
			if (run_file(names[i], seconds) < 0)
				rc = -1;
			else
				++*count;
		}
		free(names[i]);
	}
	free(names);
	return rc;
}

int main(int argc, char **argv)
{
	unsigned seconds = 10;
	int i = 1;
	if (argc > 2 && !strcmp(argv[1], "-t")) {
		seconds = (unsigned)atoi(argv[2]);
		i = 3;
	}
	if (i >= argc || seconds == 0) {
		fprintf(stderr, "usage: %s [-t SECONDS] FILE|DIR...\n", argv[0]);
		return 64;
	}
	struct sigaction sa;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_alarm;
	sigaction(SIGALRM, &sa, NULL);
	int rc = 0, count = 0;
	for (; i < argc; i++) {
		struct stat st;
		if (stat(argv[i], &st) != 0) {
			perror(argv[i]);
			rc = 1;
		} else if (S_ISDIR(st.st_mode)) {
			if (run_dir(argv[i], seconds, &count) < 0)
				rc = 1;
		} else if (run_file(argv[i], seconds) < 0) {
			rc = 1;
		} else {
			count++;
		}
	}
	printf("replayed %d inputs\n", count);
	return rc;
}
