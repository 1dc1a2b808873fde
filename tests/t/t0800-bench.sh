#!/bin/sh
# t0800-bench.sh - bench: timings and solver counts of the sample's
# manoeuvres.
# usage: sh tests/t/t0800-bench.sh path/to/wheelhouse (from the top of the repository)
. "$(dirname "$0")/lib.sh"

status_is "bench runs" 0 "$bin" bench samples/abs-vlcc.yaml
check "bench reports steps per manoeuvre" grep -q 'turning_starboard' "$tmp/out"

t_done
