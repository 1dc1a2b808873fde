#!/bin/sh
# t0000-basic.sh - the command line before any command: help and version,
# and the dispatch of subcommands (their exit codes).
# usage: sh tests/t/t0000-basic.sh path/to/wheelhouse (from the top of the repository)
. "$(dirname "$0")/lib.sh"

status_is "--version exits 0" 0 "$bin" --version
check "--version names the program" grep -q '^wheelhouse [0-9]' "$tmp/out"
status_is "--help exits 0" 0 "$bin" --help
check "--help lists simulate" grep -q 'simulate' "$tmp/out"
status_is "help simulate exits 0" 0 "$bin" help simulate
check "help simulate gives the usage" grep -q 'usage: wheelhouse simulate' "$tmp/out"
status_is "help of an unknown subcommand is a usage error" 64 "$bin" help frobnicate
status_is "no subcommand is a usage error" 64 "$bin"
status_is "an unknown subcommand is a usage error" 64 "$bin" frobnicate

t_done
