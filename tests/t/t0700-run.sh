#!/bin/sh
# t0700-run.sh - run, the main job: every file it writes, what it prints,
# and a poster drawn again from its results (poster -r).
# usage: sh tests/t/t0700-run.sh path/to/wheelhouse (from the top of the repository)
. "$(dirname "$0")/lib.sh"

# the main job
status_is "run: simulate, assess, poster" 0 "$bin" run samples/abs-vlcc.yaml -o "$tmp/run"
for f in results.json assessment.txt poster.pdf poster.png full-load/turning_starboard.csv \
	pilot-card-imo.pdf pilot-card-imo.png pilot-card-abs-one-sided.pdf pilot-card-abs-one-sided.png \
	pilot-card-abs-double-sided.pdf pilot-card-abs-double-sided-1.png pilot-card-abs-double-sided-2.png; do
	check "run writes $f" test -s "$tmp/run/$f"
done
check "run prints the notation" grep -q 'MAN' "$tmp/out"
grep -v "^$tmp/run/" "$tmp/out" >"$tmp/printed"
check "run's assessment file is what it printed" cmp -s "$tmp/printed" "$tmp/run/assessment.txt"
check "run lists every file it wrote, one path a line" sh -c \
	"[ \$(grep -c '^$tmp/run/' '$tmp/out') -eq \$(find '$tmp/run' -type f ! -name .wheelhouse-set | wc -l) ]"
check "the list names results.json" grep -qx "$tmp/run/results.json" "$tmp/out"
status_is "run -q" 0 "$bin" run samples/abs-vlcc.yaml -q -o "$tmp/runq"
check "run -q lists nothing" sh -c "! grep -q '^$tmp/runq/' '$tmp/out'"
check "progress is not shown when stderr is not a terminal" sh -c "! grep -q 'simulating' '$tmp/err'"

# the poster from the files of an earlier run, the same as run's own
if command -v pdftotext >/dev/null 2>&1; then
	pdftotext "$tmp/run/poster.pdf" "$tmp/poster.txt" 2>/dev/null
	status_is "poster -r reuses the results of run" 0 "$bin" poster samples/abs-vlcc.yaml -r "$tmp/run/results.json" --format pdf -o "$tmp/preuse"
	check "and prints the same as a fresh simulation" sh -c "pdftotext '$tmp/preuse/poster.pdf' - | cmp -s - '$tmp/poster.txt'"
fi

# a rudder that cannot reach 20 deg: no 20/20 zig-zag, no empty CSV, and
# what run wrote reads back
sed 's/^  max_angle: 35 deg/  max_angle: 15 deg/' samples/abs-vlcc.yaml >"$tmp/r15.yaml"
status_is "run with a 15 deg rudder (20/20 not run: a mandatory criterion fails)" 1 "$bin" run "$tmp/r15.yaml" -o "$tmp/r15"
check "no CSV for the zig-zag not run" test ! -e "$tmp/r15/full-load/zigzag_20_starboard.csv"
status_is "poster -r reads back what run wrote" 0 "$bin" poster "$tmp/r15.yaml" -r "$tmp/r15/results.json" --format pdf -o "$tmp/r15p"
status_is "pilot-card -r reads back what run wrote" 0 "$bin" pilot-card "$tmp/r15.yaml" -r "$tmp/r15/results.json" --format pdf -o "$tmp/r15c"
t_done
