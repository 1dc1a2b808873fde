#!/bin/sh
# check-bad.sh - every broken input file must be refused with its own
# message, and refused input writes nothing.
#
# Usage: sh tests/check-bad.sh vessel|form|template|now WHEELHOUSE_BINARY
#
#   vessel: tests/bad/NN-name.yaml, each the sample vessel with one thing
#           broken, run as `BIN simulate FILE -o TMP/out`; TMP/out must stay
#           absent or empty.
#   form:   tests/bad-form/NN-name.yaml, each the sample Appendix 5 form
#           with one thing broken, run as `BIN assess --form FILE`; stdout
#           must stay empty (a refused form is not assessed).
#   template: tests/bad-template/NN-name.yaml, each templates/poster.yaml
#           with one thing broken, run as `BIN poster samples/abs-vlcc.yaml
#           --template FILE -o TMP/out`, and NN-card-name.yaml, a pilot card's
#           template, with pilot-card; TMP/out must stay absent or empty.
#   now:    tests/bad-now/NN-name.yaml, each a pilot card's condition of the
#           day with one thing broken or out of range, run as `BIN
#           pilot-card samples/abs-vlcc.yaml --condition FILE -o TMP/out`;
#           TMP/out must stay absent or empty.
#
# The first line of each file says what wheelhouse must print about it:
#
#     # expect: :23:9: particulars.lpp must be > 0 (got -3 m)
#
# and each must exit 65 (bad data), not crash, and print
# "wheelhouse: FILE" followed by that text on stderr.  Prints "ok N - name"
# or "not ok N - name: why" per file, then one line
# "bad: P passed, F failed" (or "bad-form: ..."), and exits 1 if anything
# failed.
set -u

case ${1:-} in
vessel) DIR=tests/bad LABEL=bad ;;
form) DIR=tests/bad-form LABEL=bad-form ;;
template) DIR=tests/bad-template LABEL=bad-template ;;
now) DIR=tests/bad-now LABEL=bad-now ;;
*) DIR="" ;;
esac
if [ -z "$DIR" ] || [ $# -ne 2 ] || [ ! -x "$2" ]; then
	echo "usage: sh tests/check-bad.sh vessel|form|template|now WHEELHOUSE_BINARY" >&2
	exit 64
fi
MODE=$1
BIN=$2
TIMEOUT=""
command -v timeout >/dev/null 2>&1 && TIMEOUT="timeout 60"

work=$(mktemp -d "${TMPDIR:-/tmp}/wh-$LABEL.XXXXXX") || exit 70
trap 'rm -rf "$work"' EXIT
trap 'exit 130' INT TERM

# What the run wrote that a refused input must not have, or nothing.
wrote() {
	if [ "$MODE" = form ]; then
		[ -s "$tmp/stdout" ] && echo "it printed an assessment: $(head -n 1 "$tmp/stdout")"
	elif [ -e "$tmp/out" ] && [ ! -d "$tmp/out" ]; then
		echo "it wrote $tmp/out"
	elif [ -d "$tmp/out" ] && [ -n "$(ls -A "$tmp/out")" ]; then
		echo "it wrote into the output directory: $(ls -A "$tmp/out" | head -n 3 | tr '\n' ' ')"
	fi
}

# Why FILE failed, or nothing if it passed.  Runs in the current shell.
check_one() {
	f=$1
	IFS= read -r first <"$f" || first=""
	case $first in
	"# expect: "?*) expect=${first#"# expect: "} ;;
	*) reason="first line is not '# expect: <message>'"; return ;;
	esac
	tmp=$(mktemp -d "$work/run.XXXXXX") || { reason="mktemp failed"; return; }
	if [ "$MODE" = form ]; then
		# shellcheck disable=SC2086
		$TIMEOUT "$BIN" assess --form "$f" >"$tmp/stdout" 2>"$tmp/stderr"
	elif [ "$MODE" = now ]; then
		# shellcheck disable=SC2086
		$TIMEOUT "$BIN" pilot-card samples/abs-vlcc.yaml --condition "$f" -o "$tmp/out" \
			>"$tmp/stdout" 2>"$tmp/stderr"
	elif [ "$MODE" = template ] && case $f in *-card-*) true ;; *) false ;; esac; then
		# shellcheck disable=SC2086
		$TIMEOUT "$BIN" pilot-card samples/abs-vlcc.yaml --template "$f" -o "$tmp/out" \
			>"$tmp/stdout" 2>"$tmp/stderr"
	elif [ "$MODE" = template ]; then
		# shellcheck disable=SC2086
		$TIMEOUT "$BIN" poster samples/abs-vlcc.yaml --template "$f" -o "$tmp/out" \
			>"$tmp/stdout" 2>"$tmp/stderr"
	else
		# shellcheck disable=SC2086
		$TIMEOUT "$BIN" simulate "$f" -o "$tmp/out" >"$tmp/stdout" 2>"$tmp/stderr"
	fi
	rc=$?
	if [ "$rc" -eq 124 ] && [ -n "$TIMEOUT" ]; then
		reason="timed out"
	elif [ "$rc" -ge 128 ]; then
		reason="crashed (status $rc)"
	elif [ "$rc" -ne 65 ]; then
		reason="exit status $rc, expected 65"
	elif ! grep -qF -e "$f$expect" "$tmp/stderr"; then
		reason="stderr lacks '$f$expect'; it said: $(head -n 3 "$tmp/stderr" | tr '\n' '|')"
	else
		reason=$(wrote)
	fi
	rm -rf "$tmp"
}

n=0
pass=0
fail=0
for f in "$DIR"/[0-9]*.yaml; do
	[ -e "$f" ] || continue
	n=$((n + 1))
	name=$(basename "$f" .yaml)
	reason=""
	check_one "$f"
	if [ -z "$reason" ]; then
		pass=$((pass + 1))
		echo "ok $n - $name"
	else
		fail=$((fail + 1))
		echo "not ok $n - $name: $reason"
	fi
done

if [ "$n" -eq 0 ]; then
	echo "not ok 1 - no test files in $DIR"
	fail=1
fi
echo "$LABEL: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
