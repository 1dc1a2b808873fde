/*
 * main.c - wheelhouse: dispatch to a subcommand.  No logic lives here.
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
	if (!strcmp(cmd, "help"))
		return cli_cmd_help(argc - 1, argv + 1);
	if (!strcmp(cmd, "simulate"))
		return cli_cmd_simulate(argc - 1, argv + 1);
	if (!strcmp(cmd, "assess"))
		return cli_cmd_assess(argc - 1, argv + 1);
	if (!strcmp(cmd, "plot"))
		return cli_cmd_plot(argc - 1, argv + 1);
	if (!strcmp(cmd, "check"))
		return cli_cmd_check(argc - 1, argv + 1);
	if (!strcmp(cmd, "poster"))
		return cli_cmd_poster(argc - 1, argv + 1);
	if (!strcmp(cmd, "pilot-card"))
		return cli_cmd_pilot_card(argc - 1, argv + 1);
	if (!strcmp(cmd, "run"))
		return cli_cmd_run(argc - 1, argv + 1);
	if (!strcmp(cmd, "bench"))
		return cli_cmd_bench(argc - 1, argv + 1);
	wh_error("'%s' is not a subcommand (see 'wheelhouse --help')", cmd);
	return WH_EXIT_USAGE;
}
