#!/bin/sh
# bench.sh - `make bench`: what the whole job costs, as a later change can
# compare it.  In process (`wheelhouse bench`): each manoeuvre's wall time
# and solver counts, the rendering of a figure, the poster and the cards.
# Per process: instructions (valgrind's callgrind, which counts the same
# whatever else the machine does; left out where valgrind is missing), CPU
# and wall time and peak memory (GNU time) of `simulate`, `run` and a
# poster PNG.  All of it on the terminal and in build/bench.json.
#
#   sh scripts/bench.sh [WHEELHOUSE [SHIP.yaml]]
#   (BENCH_JSON=FILE writes elsewhere; BENCH_NO_VALGRIND=1 leaves out the
#   instruction counts, for tests/t/t0800-bench.sh)
set -eu
bin=${1:-build/wheelhouse}
ship=${2:-samples/abs-vlcc.yaml}
json=${BENCH_JSON:-build/bench.json}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/wh-bench.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
SOURCE_DATE_EPOCH=${SOURCE_DATE_EPOCH:-1700000000}
export SOURCE_DATE_EPOCH

"$bin" bench "$ship" | tee "$tmp/bench.txt"

have_vg=0 # BENCH_NO_VALGRIND=1: without instructions (the suite's quick check)
[ -z "${BENCH_NO_VALGRIND:-}" ] && command -v valgrind >/dev/null 2>&1 && have_vg=1
# one process: "name instructions cpu_s wall_s peak_kib" into $tmp/rows
measure() {
	name=$1
	shift
	rm -rf "$tmp/o"
	/usr/bin/time -f '%e %U %S %M' -o "$tmp/time" "$@" >/dev/null 2>"$tmp/err" || {
		cat "$tmp/err" >&2
		echo "bench: '$*' failed" >&2
		exit 70
	}
	read -r wall user sys kib <"$tmp/time"
	ins=null
	if [ $have_vg -eq 1 ]; then
		rm -rf "$tmp/o"
		valgrind --tool=callgrind --callgrind-out-file="$tmp/cg" "$@" \
			>/dev/null 2>&1
		ins=$(sed -n 's/^summary: //p' "$tmp/cg")
	fi
	cpu=$(awk "BEGIN { printf \"%.3f\", $user + $sys }")
	echo "$name $ins $cpu $wall $kib" >>"$tmp/rows"
}
: >"$tmp/rows"
measure simulate "$bin" simulate "$ship" -q -o "$tmp/o"
measure run "$bin" run "$ship" -q -o "$tmp/o"
"$bin" simulate "$ship" -q -o "$tmp/r"
measure poster_png "$bin" poster "$ship" -r "$tmp/r/results.json" --format png -q -o "$tmp/o"

echo "processes (instructions: callgrind; CPU and wall: GNU time; memory: peak RSS)"
awk '{ printf "  %-12s %14s instructions %8s s CPU %8s s wall %8.1f MiB\n",
	$1, $2 == "null" ? "-" : $2, $3, $4, $5 / 1024 }' "$tmp/rows"

# the in-process figures of the four manoeuvres the Guide's tables check
four=$(awk '$1 ~ /^(turning_starboard|zigzag_10_starboard|zigzag_20_starboard|crash_stop)$/ \
	{ s += $2 } END { printf "%.3f", s }' "$tmp/bench.txt")
total=$(awk '$1 == "all" && $2 == "manoeuvres" { print $3 }' "$tmp/bench.txt")
mkdir -p "$(dirname "$json")"
{
	printf '{\n  "ship": "%s",\n  "date": "%s",\n  "valgrind": %s,\n' "$ship" \
		"$(date -u +%Y-%m-%dT%H:%M:%SZ)" "$([ $have_vg -eq 1 ] && echo true || echo false)"
	printf '  "in_process_ms": {"turning_zigzags_crash_stop": %s, "all_manoeuvres": %s},\n' \
		"$four" "${total:-null}"
	printf '  "processes": {\n'
	awk '{ if (NR > 1) printf ",\n"
	       printf "    \"%s\": {\"instructions\": %s, \"cpu_s\": %s, \"wall_s\": %s, \"peak_kib\": %s}",
		$1, $2, $3, $4, $5 } END { print "" }' "$tmp/rows"
	printf '  }\n}\n'
} >"$json"
echo "bench: written to $json"
