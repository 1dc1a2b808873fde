#!/bin/sh
# run.sh - run the whole suite once per build folder given (the plain build
# and the ASan+UBSan one): cmocka unit and acceptance tests, the bad-input
# fixtures (vessel files, Appendix 5 forms, templates, conditions of the
# day), the fuzz corpus replayed through each fuzz target (one test per
# target), the command-line scripts tests/t/tNNNN-*.sh (one per command,
# two at a time).  Ends with one line "N passed, N failed".
set -u
# leaks inside third-party libraries are theirs, not ours (see the file)
LSAN_OPTIONS="suppressions=$(pwd)/tests/lsan.supp:print_suppressions=0"
export LSAN_OPTIONS
# the font cache stays in the build tree
WHEELHOUSE_FONT_CACHE="$(pwd)/build/fontcache"
export WHEELHOUSE_FONT_CACHE
passed=0
failed=0
log=$(mktemp)
trap 'rm -f "$log"' EXIT

count() { # $1 = label; reads a cmocka run's output in $log, its status in $2
	p=$(sed -n 's/^\[  PASSED  \] \([0-9]*\) test.*/\1/p' "$log" | tail -1)
	f=$(sed -n 's/^\[  FAILED  \] \([0-9]*\) test.*/\1/p' "$log" | tail -1)
	p=${p:-0}
	f=${f:-0}
	if [ "$2" -ne 0 ] && [ "$f" -eq 0 ]; then
		f=1 # crashed or a sanitizer stopped it
		tail -20 "$log"
	fi
	[ "$f" -gt 0 ] && grep -E '^\[  (FAILED|  ERROR ) \]|error|got' "$log" | head -20
	echo "$1: $p passed, $f failed"
	passed=$((passed + p))
	failed=$((failed + f))
}

script() { # $1 = label; runs sh $2 ..., which ends "label: P passed, F failed"
	label=$1
	shift
	sh "$@" >"$log" 2>&1
	tally "$label" $?
}

tally() { # $1 = label; adds up the script output in $log, its status in $2
	label=$1
	st=$2
	grep '^not ok' "$log"
	line=$(grep "^$label: " "$log" | tail -1)
	echo "${line:-$label: no summary (status $st)}"
	p=$(echo "$line" | sed -n 's/^[a-z0-9-]*: \([0-9]*\) passed, \([0-9]*\) failed.*/\1/p')
	f=$(echo "$line" | sed -n 's/^[a-z0-9-]*: \([0-9]*\) passed, \([0-9]*\) failed.*/\2/p')
	[ -z "$p" ] && p=0 && f=1
	passed=$((passed + p))
	failed=$((failed + f))
}

# The committed fuzz corpus, tests/fuzz/corpus/NAME/, through the replay
# binary of each target (tests/fuzz/replay.c): one test per target, failed
# by a crash, a sanitizer's report (a leak, under ASan) or a hang.
replay() { # $1 = the build folder
	for bin in "$1"/tests/fuzz/replay_*; do
		[ -x "$bin" ] || continue
		name=${bin##*/replay_}
		if [ ! -d "tests/fuzz/corpus/$name" ]; then
			echo "fuzz-$name: 0 passed, 1 failed (no tests/fuzz/corpus/$name)"
			failed=$((failed + 1))
		elif "$bin" "tests/fuzz/corpus/$name" >"$log" 2>&1; then
			echo "fuzz-$name: 1 passed, 0 failed ($(tail -n 1 "$log"))"
			passed=$((passed + 1))
		else
			tail -20 "$log"
			echo "fuzz-$name: 0 passed, 1 failed"
			failed=$((failed + 1))
		fi
	done
}

# The command-line scripts, in two lanes at once (each script has its own
# temporary folder; they share nothing but the font cache); their output
# is then read in order, as if they had run one after the other.
cli() { # $1 = the wheelhouse binary
	lanes=$(mktemp -d)
	for lane in 0 1; do
		(
			i=0
			for t in tests/t/t[0-9]*.sh; do
				if [ $((i % 2)) -eq "$lane" ]; then
					name=$(basename "$t" .sh)
					sh "$t" "$1" >"$lanes/$name.log" 2>&1
					echo $? >"$lanes/$name.status"
				fi
				i=$((i + 1))
			done
		) &
	done
	wait
	for t in tests/t/t[0-9]*.sh; do
		name=$(basename "$t" .sh)
		cp "$lanes/$name.log" "$log" 2>/dev/null || : >"$log"
		tally "$name" "$(cat "$lanes/$name.status" 2>/dev/null || echo 1)"
	done
	rm -rf "$lanes"
}

for build in "$@"; do
	echo "== $build"
	for t in "$build"/tests/unit/test_* "$build"/tests/accept/test_*; do
		[ -x "$t" ] || continue
		CMOCKA_MESSAGE_OUTPUT=stdout "$t" >"$log" 2>&1
		count "$(basename "$t")" $?
	done
	script bad tests/check-bad.sh vessel "$build/wheelhouse"
	script bad-form tests/check-bad.sh form "$build/wheelhouse"
	script bad-template tests/check-bad.sh template "$build/wheelhouse"
	script bad-now tests/check-bad.sh now "$build/wheelhouse"
	replay "$build"
	cli "$build/wheelhouse"
done
# the main job, and a filled pilot card, valgrind-clean (plain build only:
# ASan and valgrind do not mix)
vg() { # label, then the wheelhouse arguments
	label=$1
	shift
	if valgrind -q --error-exitcode=9 --leak-check=full \
		--errors-for-leak-kinds=definite,indirect \
		--suppressions=tests/valgrind.supp "$@" >"$log" 2>&1; then
		passed=$((passed + 1))
		vg_pass=$((vg_pass + 1))
	else
		tail -30 "$log"
		echo "valgrind: $label failed"
		failed=$((failed + 1))
		vg_fail=$((vg_fail + 1))
	fi
}
if command -v valgrind >/dev/null 2>&1 && [ -x "$1/wheelhouse" ]; then
	out=$(mktemp -d)
	vg_pass=0
	vg_fail=0
	vg run "$1/wheelhouse" run samples/abs-vlcc.yaml -o "$out/run"
	vg pilot-card "$1/wheelhouse" pilot-card samples/abs-vlcc.yaml --layout all \
		--condition samples/abs-vlcc-now.yaml --draft-aft 18.9 -o "$out/card"
	echo "valgrind: $vg_pass passed, $vg_fail failed"
	rm -rf "$out"
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$passed" -gt 0 ]
