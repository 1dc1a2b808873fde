#!/bin/sh
# run.sh - run the fuzz targets (`make fuzz`), or minimise the committed
# corpus (`make fuzz-merge`).  Run from the top of the repository, after
# the targets are built ($BUILD/fuzz/fuzz_NAME, by make).
#
# Usage: sh tests/fuzz/run.sh fuzz|merge TARGET...
#   env: BUILD (build), FUZZ_SECONDS (60), FUZZ_JOBS (1: targets at once),
#        FUZZ_FLAGS (more libFuzzer flags, e.g. -fork=1 -ignore_crashes=1
#        to go on after a crash)
#
# fuzz: each target's working corpus, $BUILD/fuzz/corpus/NAME/, is seeded
# from the committed corpus tests/fuzz/corpus/NAME/ and the raw seeds
# (tests/fuzz/seed.sh), then the target runs for FUZZ_SECONDS under nice
# with a 1 s timeout per input and 2 GB of memory, its stderr closed
# (the loaders' messages are noise here; libFuzzer keeps its own).  What
# it finds goes to $BUILD/fuzz/artifacts/NAME/ (crash-*, leak-*,
# timeout-*, oom-*), its log to $BUILD/fuzz/NAME.log.  Ends with a table:
# seconds, executions, executions per second, corpus files, findings;
# exits 1 when anything was found.
#
# merge: tests/fuzz/corpus/NAME/ becomes the fewest inputs of its current
# files and of the working corpus that add to what the raw seeds and the
# reproducers cover (libFuzzer -merge=1), the smallest FUZZ_KEEP (200) of
# them; the seeds are made again on every run and not committed; the
# reproducers, the files named "repro-*", are always kept.
set -u
mode=${1:-}
[ $# -ge 1 ] && shift
case $mode in
fuzz | merge) ;;
*)
	echo "usage: sh tests/fuzz/run.sh fuzz|merge TARGET..." >&2
	exit 64 ;;
esac
B=${BUILD:-build}
secs=${FUZZ_SECONDS:-60}
jobs=${FUZZ_JOBS:-1}
extra=${FUZZ_FLAGS:-}
keep=${FUZZ_KEEP:-200}
top=$(pwd)
LSAN_OPTIONS="suppressions=$top/tests/lsan.supp:print_suppressions=0"
export LSAN_OPTIONS
WHEELHOUSE_FONT_CACHE="$top/build/fontcache"
FUZZ_SIM=$B/fuzz/sim
export WHEELHOUSE_FONT_CACHE FUZZ_SIM
# the targets' input files (tests/fuzz/common.c), in one folder for the
# run: a process killed by a finding or by -fork's end leaves its own
shm=/dev/shm
[ -w "$shm" ] || shm=${TMPDIR:-/tmp}
WH_FUZZ_TMP=$(mktemp -d "$shm/wh-fuzz-run.XXXXXX") || exit 73
export WH_FUZZ_TMP
trap 'rm -rf "$WH_FUZZ_TMP"' EXIT
trap 'exit 130' INT TERM HUP PIPE

# The string literals of the sources a target reads its keys and names
# from, as a libFuzzer dictionary (YAML keys, enumeration values, JSON
# keys, run names); quantity gets the unit names.
dict() { # target, output file
	case $1 in
	vessel) src="src/vessel/vessel.c src/model/model.c" ;;
	form) src=src/trials/form.c ;;
	now) src=src/vessel/now.c ;;
	template) src="src/docs/template.c src/docs/poster.c src/docs/pilot.c" ;;
	results) src="src/app/results.c src/measure/manoeuvre.c" ;;
	csv) src="src/measure/csv.c src/measure/manoeuvre.c" ;;
	quantity) src=src/core/core.c ;;
	nmea) src="src/trials/nmea.c" ;;
	trialmap) src="src/trials/map.c src/trials/segment.c src/measure/manoeuvre.c" ;;
	esac
	# shellcheck disable=SC2086
	grep -ho '"[A-Za-z_][A-Za-z0-9_ ./^-]\{0,30\}"' $src | sort -u >"$2"
	case $1 in
	results | csv | nmea) ;;
	*) printf '%s\n' '": "' '"\x0A  - "' '"\x0A    "' '"{}"' '"[]"' '"- "' '"&a"' '"*a"' \
		'"!!str"' '"---"' '"~"' '"null"' >>"$2" ;;
	esac
}

one() { # target
	t=$1
	bin=$B/fuzz/fuzz_$t
	work=$B/fuzz/corpus/$t
	art=$B/fuzz/artifacts/$t
	mkdir -p "$work" "$art"
	[ -d "tests/fuzz/corpus/$t" ] && cp -p "tests/fuzz/corpus/$t"/* "$work"/ 2>/dev/null
	sh tests/fuzz/seed.sh "$t" "$work" "$B/wheelhouse"
	dict "$t" "$B/fuzz/$t.dict"
	# shellcheck disable=SC2086
	nice "$bin" -max_total_time="$secs" -timeout=1 -rss_limit_mb=2048 \
		-close_fd_mask=2 -print_final_stats=1 -dict="$B/fuzz/$t.dict" \
		-artifact_prefix="$art/" $extra "$work" >"$B/fuzz/$t.log" 2>&1
	echo $? >"$B/fuzz/$t.status"
}

summary() {
	printf '%-10s %8s %12s %9s %8s %9s  %s\n' target seconds executions "exec/s" corpus findings status
	found=0
	for t in "$@"; do
		log=$B/fuzz/$t.log
		st=$(cat "$B/fuzz/$t.status" 2>/dev/null || echo "?")
		ex=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
		eps=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
		tm=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)
		# -fork=1 prints no final stats: its last status line instead
		# ("#N: cov: ... exec/s E oom/timeout/crash: ... time: Ts ...")
		last=$(grep '^#[0-9]*: cov:' "$log" | tail -1)
		if [ -z "$ex" ] && [ -n "$last" ]; then
			ex=$(echo "$last" | sed -n 's/^#\([0-9]*\):.*/\1/p')
			eps=$(echo "$last" | sed -n 's/.* exec\/s:* \([0-9]*\).*/\1/p')
			tm=$(echo "$last" | sed -n 's/.* time: \([0-9]*\)s.*/\1/p')
		fi
		n=$(find "$B/fuzz/corpus/$t" -type f | wc -l)
		k=$(find "$B/fuzz/artifacts/$t" -type f | wc -l)
		[ "$k" -gt 0 ] || [ "$st" != 0 ] && found=1
		printf '%-10s %8s %12s %9s %8s %9s  %s\n' "$t" "${tm:-?}" "${ex:-?}" "${eps:-?}" \
			"$n" "$k" "$st"
	done
	for t in "$@"; do
		for a in "$B/fuzz/artifacts/$t"/*; do
			[ -e "$a" ] && echo "found: $a (see $B/fuzz/$t.log)"
		done
	done
	return $found
}

if [ "$mode" = merge ]; then
	for t in "$@"; do
		c=tests/fuzz/corpus/$t
		new=$B/fuzz/merge/$t
		rm -rf "$new"
		mkdir -p "$new" "$c" "$B/fuzz/corpus/$t"
		# what the seeds and the reproducers cover is covered already
		sh tests/fuzz/seed.sh "$t" "$new" "$B/wheelhouse"
		for r in "$c"/repro-*; do
			[ -e "$r" ] && cp "$r" "$new"/
		done
		"$B/fuzz/fuzz_$t" -merge=1 -timeout=5 -rss_limit_mb=2048 -close_fd_mask=2 \
			"$new" "$c" "$B/fuzz/corpus/$t" >"$B/fuzz/$t.merge.log" 2>&1 ||
			{ echo "merge: $t failed (see $B/fuzz/$t.merge.log)"; continue; }
		rm -f "$new"/seed-* "$new"/repro-*
		find "$c" -type f ! -name 'repro-*' -exec rm -f {} +
		# at most $keep, the smallest
		ls -S -r "$new" | head -n "$keep" | while read -r f; do
			cp "$new/$f" "$c/$f"
		done
		echo "merge: $t: $(find "$c" -type f | wc -l) files," \
			"$(find "$c" -type f -exec cat {} + | wc -c) bytes" \
			"(of $(find "$new" -type f | wc -l) that add to the seeds)"
	done
	exit 0
fi

# FUZZ_JOBS lanes, each running its share of the targets one after another
for t in "$@"; do
	[ -x "$B/fuzz/fuzz_$t" ] || { echo "run.sh: no $B/fuzz/fuzz_$t (make fuzz-build)" >&2; exit 64; }
done
if [ "$jobs" -le 1 ]; then
	for t in "$@"; do one "$t"; done
else
	for lane in $(seq 0 $((jobs - 1))); do
		(
			i=0
			for t in "$@"; do
				[ $((i % jobs)) -eq "$lane" ] && one "$t"
				i=$((i + 1))
			done
		) &
	done
	wait
fi
summary "$@"
