/*
 * options.c - one option parser for every command, and the help text.
 *
 * A command lists its options (cli_opt); each kind of value has one
 * parser and one range here, so `--dpi` means the same in every command
 * and a bad value gets the same message.  `-h` and `--help` print the
 * command's help and end it with exit 0.
 */
#include "cli/cli.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void cli_print_usage(const cli_command *self, FILE *f)
{
	fprintf(f, "usage: %s\n", self->usage);
}

/* "--dpi N" as help shows it. */
static void opt_words(const cli_opt *o, char *out, size_t n)
{
	if (o->alias)
		snprintf(out, n, "%s, %s%s%s", o->alias, o->name, o->arg ? " " : "",
			 o->arg ? o->arg : "");
	else
		snprintf(out, n, "%s%s%s", o->name, o->arg ? " " : "", o->arg ? o->arg : "");
}

void cli_print_help(const cli_command *self, FILE *f)
{
	cli_print_usage(self, f);
	fprintf(f, "\n%s", self->help);
	if (self->opts && self->opts[0].name) {
		fprintf(f, "\noptions:\n");
		for (const cli_opt *o = self->opts; o->name; o++) {
			char w[96];
			opt_words(o, w, sizeof w);
			fprintf(f, "  %-26s %s\n", w, o->help);
		}
	}
}

static const cli_opt *find_opt(const cli_command *self, const char *arg)
{
	for (const cli_opt *o = self->opts; o && o->name; o++)
		if (!strcmp(arg, o->name) || (o->alias && !strcmp(arg, o->alias)))
			return o;
	return NULL;
}

/* A number, all of the text: 0, or -1. */
static int number(const char *s, double *out)
{
	char *end;
	errno = 0;
	*out = strtod(s, &end);
	return end != s && !*end && errno == 0 && isfinite(*out) ? 0 : -1;
}

/* Parse the value of option o into opts: 0, or WH_EXIT_USAGE with a
 * message. */
static int value(const cli_command *self, const cli_opt *o, const char *val,
		 void *opts)
{
	char *at = (char *)opts + o->off;
	const char *cmd = self->name;
	switch (o->kind) {
	case CLI_FLAG:
		memcpy(at, &o->set, sizeof o->set);
		return 0;
	case CLI_STR:
		memcpy(at, &val, sizeof val);
		return 0;
	case CLI_DIR:
		if (!*val) {
			wh_error("%s: %s needs a directory (got '')", cmd, o->name);
			return WH_EXIT_USAGE;
		}
		memcpy(at, &val, sizeof val);
		return 0;
	case CLI_DPI: {
		double x;
		if (number(val, &x) < 0 || !(x >= CLI_DPI_MIN && x <= CLI_DPI_MAX)) {
			wh_error("%s: %s must be %g to %g (got '%s')", cmd, o->name,
				 CLI_DPI_MIN, CLI_DPI_MAX, val);
			return WH_EXIT_USAGE;
		}
		memcpy(at, &x, sizeof x);
		return 0;
	}
	case CLI_PAPER: {
		double w, h;
		if (dl_paper(val, 1, &w, &h) < 0) {
			wh_error("%s: unknown paper '%s' (A0 to A5, Letter, Tabloid, or "
				 "WxHmm)", cmd, val);
			return WH_EXIT_USAGE;
		}
		memcpy(at, &val, sizeof val);
		return 0;
	}
	case CLI_FORMATS: {
		int f;
		if (dl_parse_formats(val, &f) < 0) {
			wh_error("%s: %s takes png, pdf, svg, comma-separated (got '%s')",
				 cmd, o->name, val);
			return WH_EXIT_USAGE;
		}
		memcpy(at, &f, sizeof f);
		return 0;
	}
	case CLI_ENUM: {
		wh_buf list = {0};
		for (int i = 0; o->words[i]; i++) {
			if (!strcmp(val, o->words[i])) {
				memcpy(at, &o->values[i], sizeof o->values[i]);
				wh_buf_free(&list);
				return 0;
			}
			wh_buf_printf(&list, "%s%s", i ? (o->words[i + 1] ? ", " : " or ") : "",
				      o->words[i]);
		}
		wh_error("%s: %s takes %s (got '%s')", cmd, o->name, list.data, val);
		wh_buf_free(&list);
		return WH_EXIT_USAGE;
	}
	case CLI_QTY: {
		char why[128];
		double x;
		if (wh_parse_quantity(val, o->dim, o->unit, &x, why, sizeof why) < 0) {
			wh_error("%s: %s: %s (got '%s')", cmd, o->name, why, val);
			return WH_EXIT_USAGE;
		}
		memcpy(at, &x, sizeof x);
		return 0;
	}
	case CLI_LIST: {
		app_names *l = (app_names *)(void *)at;
		if (l->n == APP_MAX_NAMES) {
			wh_error("%s: %s at most %d times", cmd, o->name, APP_MAX_NAMES);
			return WH_EXIT_USAGE;
		}
		l->v[l->n++] = val;
		return 0;
	}
	case CLI_TEXT:
		/* refused when longer than the field holds, never cut short
		 * mid-character */
		if (strlen(val) >= o->size) {
			wh_error("%s: %s is too long (%zu bytes, at most %zu)", cmd, o->name,
				 strlen(val), o->size - 1);
			return WH_EXIT_USAGE;
		}
		snprintf(at, o->size, "%s", val);
		return 0;
	}
	return WH_EXIT_SOFTWARE;
}

int cli_parse(const cli_command *self, int argc, char **argv, void *opts,
	      const char **pos, int max_pos, int *n_pos)
{
	*n_pos = 0;
	for (int i = 1; i < argc; i++) {
		const char *a = argv[i];
		if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
			cli_print_help(self, stdout);
			return CLI_HELP_SHOWN;
		}
		if (a[0] == '-' && a[1]) {
			const cli_opt *o = find_opt(self, a);
			if (!o) {
				wh_error("%s: unknown option '%s'", self->name, a);
				cli_print_usage(self, stderr);
				return WH_EXIT_USAGE;
			}
			const char *val = NULL;
			if (o->kind != CLI_FLAG) {
				if (i + 1 == argc) {
					wh_error("%s: %s needs a value%s%s", self->name, a,
						 o->arg ? ": " : "", o->arg ? o->arg : "");
					return WH_EXIT_USAGE;
				}
				val = argv[++i];
			}
			int rc = value(self, o, val, opts);
			if (rc)
				return rc;
		} else if (*n_pos < max_pos) {
			pos[(*n_pos)++] = a;
		} else {
			wh_error("%s: one vessel file only (got '%s' too)", self->name, a);
			return WH_EXIT_USAGE;
		}
	}
	/* a command that draws refuses a SOURCE_DATE_EPOCH it cannot write
	 * into a PDF before it works, rather than date the PDF otherwise;
	 * and a --paper whose PNG at --dpi would not fit in memory (the
	 * template's own paper is the command's to check) */
	const char *paper = NULL;
	double dpi = 0;
	int draws = 0, png = 1, formats = 0;
	for (const cli_opt *o = self->opts; o && o->name; o++) {
		const char *at = (const char *)opts + o->off;
		if (o->kind == CLI_DPI) {
			draws = 1;
			memcpy(&dpi, at, sizeof dpi);
		} else if (o->kind == CLI_PAPER) {
			memcpy(&paper, at, sizeof paper);
		} else if (o->kind == CLI_FORMATS) {
			int f;
			memcpy(&f, at, sizeof f);
			png = (f & DL_PNG) != 0;
			formats = 1;
		}
	}
	long long e;
	char why[300];
	double w, h;
	if (draws && dl_source_date_epoch(&e, why, sizeof why) < 0) {
		wh_error("%s: %s", self->name, why);
		return WH_EXIT_USAGE;
	}
	if (draws && png && paper && dl_paper(paper, 1, &w, &h) == 0 &&
	    dl_raster_fits(w, h, dpi, why, sizeof why) < 0) {
		wh_error("%s: --paper %s at --dpi %g %s: lower --dpi%s", self->name,
			 paper, dpi, why, formats ? ", or leave png out of --format" : "");
		return WH_EXIT_USAGE;
	}
	return 0;
}
