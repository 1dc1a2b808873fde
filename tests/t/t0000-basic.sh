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

# the command table: every command's help, one range per option
for c in run pilot-card poster simulate assess check plot bench help; do
	status_is "$c --help exits 0" 0 "$bin" $c --help
	check "$c --help prints its usage" grep -q "^usage: wheelhouse $c" "$tmp/out"
	status_is "$c -h exits 0" 0 "$bin" $c -h
done
check "help --roff gives the manual's command sections" sh -c "'$bin' help --roff | grep -q '^\.SS pilot-card'"
for c in poster pilot-card plot run; do
	extra=""
	[ "$c" = plot ] && extra="--manoeuvre spiral"
	status_is "$c --dpi 601 is refused, as in every command" 64 "$bin" $c samples/abs-vlcc.yaml $extra --dpi 601 -o "$tmp/x"
	check "$c says the one range" grep -q -- "--dpi must be 36 to 600 (got '601')" "$tmp/err"
	status_is "$c --dpi 12x is not a number" 64 "$bin" $c samples/abs-vlcc.yaml $extra --dpi 12x -o "$tmp/x"
done
status_is "-o '' is a usage error, not a write failure" 64 "$bin" simulate samples/abs-vlcc.yaml -o ''
status_is "an option without its value is a usage error" 64 "$bin" simulate samples/abs-vlcc.yaml -o
check "nothing was written for the refused runs" test ! -e "$tmp/x"

t_done
