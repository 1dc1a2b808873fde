/*
 * main.c - wheelhouse: dispatch to the command of the table (table.c).
 * No logic lives here.
 */
#include "cli/cli.h"

#include <string.h>

int main(int argc, char **argv)
{
	if (argc < 2) {
		cli_usage(stderr);
		return WH_EXIT_USAGE;
	}
	const char *cmd = argv[1];
	if (!strcmp(cmd, "--version") || !strcmp(cmd, "version")) {
		printf("wheelhouse %s\n", WH_VERSION);
		return WH_EXIT_OK;
	}
	if (!strcmp(cmd, "--help") || !strcmp(cmd, "-h")) {
		cli_usage(stdout);
		return WH_EXIT_OK;
	}
	for (const cli_command *c = cli_commands; c->name; c++)
		if (!strcmp(cmd, c->name))
			return c->fn(c, argc - 1, argv + 1);
	wh_error("'%s' is not a subcommand (see 'wheelhouse --help')", cmd);
	return WH_EXIT_USAGE;
}
