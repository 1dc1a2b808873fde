#!/bin/sh
# t0710-jobs.sh - the documents rendered on several threads give the files
# of a serial run byte for byte (WHEELHOUSE_JOBS=1), listed in the same
# order: run, poster with every format and two conditions, the pilot
# cards and several plots; and a WHEELHOUSE_JOBS that is not a number of
# jobs is the default.
# usage: sh tests/t/t0710-jobs.sh path/to/wheelhouse (from the top of the repository)
. "$(dirname "$0")/lib.sh"
SOURCE_DATE_EPOCH=1700000000
export SOURCE_DATE_EPOCH

two_conditions "$tmp/two.yaml"
# each command serially, then with 2 jobs (at most the online CPUs), then
# with the default; "same" compares every file and the printed list
both() { # what, then the command and its arguments up to -o
	what=$1
	shift
	for j in 1 2 ""; do
		rm -rf "$tmp/j$j"
		WHEELHOUSE_JOBS=$j "$@" -o "$tmp/j$j" >"$tmp/list$j" 2>"$tmp/err$j"
		echo $? >"$tmp/rc$j"
		sed "s|$tmp/j$j/||" "$tmp/list$j" >"$tmp/names$j"
	done
	check "$what: serial run succeeds" grep -qx 0 "$tmp/rc1"
	for j in 2 ""; do
		check "$what, WHEELHOUSE_JOBS='$j': the files of the serial run, byte for byte" \
			diff -r "$tmp/j1" "$tmp/j$j"
		check "$what, WHEELHOUSE_JOBS='$j': the same list, in the same order" \
			cmp -s "$tmp/names1" "$tmp/names$j"
		check "$what, WHEELHOUSE_JOBS='$j': the same messages" cmp -s "$tmp/err1" "$tmp/err$j"
		check "$what, WHEELHOUSE_JOBS='$j': the same exit status" cmp -s "$tmp/rc1" "$tmp/rc$j"
	done
}
both "run" "$bin" run samples/abs-vlcc.yaml
both "run, two conditions" "$bin" run "$tmp/two.yaml"
"$bin" simulate "$tmp/two.yaml" -q -o "$tmp/sim" >/dev/null 2>&1
both "poster -r, every format" "$bin" poster "$tmp/two.yaml" -r "$tmp/sim/results.json" \
	--format png,pdf,svg --dpi 72
both "pilot-card -r, every layout" "$bin" pilot-card "$tmp/two.yaml" -r "$tmp/sim/results.json" \
	--format png,pdf
both "plot, three figures" "$bin" plot samples/abs-vlcc.yaml --manoeuvre turning_starboard \
	--manoeuvre zigzag_10_port --manoeuvre stopping --format png,pdf,svg --dpi 72

rm -rf "$tmp/x"
status_is "WHEELHOUSE_JOBS=many: the default" 0 env WHEELHOUSE_JOBS=many \
	"$bin" plot samples/abs-vlcc.yaml --manoeuvre turning_starboard -q -o "$tmp/x"
status_is "WHEELHOUSE_JOBS=0: the default" 0 env WHEELHOUSE_JOBS=0 \
	"$bin" plot samples/abs-vlcc.yaml --manoeuvre turning_starboard -q -o "$tmp/x"
t_done
