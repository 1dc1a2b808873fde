#!/bin/sh
# check-bad.sh - every broken input must be refused with its own message,
# and refused input writes nothing.
#
# Usage: sh tests/check-bad.sh vessel|form|template|now WHEELHOUSE_BINARY
#
# Each case is a small fixture, tests/bad*/NN-name.edit: a base file (the
# current sample or template) and one edit that breaks one thing in it.
# tests/edit.awk applies the edit into TMP/NN-name.yaml (see that file for
# the format); an edit whose text is no longer in the base fails the case.
#
#   vessel: tests/bad/, base samples/abs-vlcc.yaml, run as `BIN simulate
#           FILE -o TMP/out`; TMP/out must stay absent or empty.
#   form:   tests/bad-form/, base samples/abs-vlcc-form.yaml, run as `BIN
#           assess --form FILE`; stdout must stay empty (a refused form is
#           not assessed).
#   template: tests/bad-template/, base templates/poster.yaml, run as `BIN
#           poster samples/abs-vlcc.yaml --template FILE -o TMP/out`, and
#           NN-card-name.edit, base a pilot card's template, with
#           pilot-card; TMP/out must stay absent or empty.
#   now:    tests/bad-now/, base samples/abs-vlcc-now.yaml (a pilot card's
#           condition of the day), run as `BIN pilot-card
#           samples/abs-vlcc.yaml --condition FILE -o TMP/out`; TMP/out must
#           stay absent or empty.
#
# The first line of each fixture says what wheelhouse must print about it:
#
#     # expect: :23:9: particulars.lpp must be > 0 (got -3 m)
#
# and each must exit 65 (bad data), not crash, and print the line
# "wheelhouse: TMP/NN-name.yaml" followed by exactly that text on stderr.
# Prints "ok N - name" or "not ok N - name: why" per fixture, then one line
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

# Why fixture $1 failed, or nothing if it passed.  Runs in the current shell.
check_one() {
	IFS= read -r first <"$1" || first=""
	case $first in
	"# expect: "?*) expect=${first#"# expect: "} ;;
	*) reason="first line is not '# expect: <message>'"; return ;;
	esac
	tmp=$(mktemp -d "$work/run.XXXXXX") || { reason="mktemp failed"; return; }
	f=$work/$(basename "$1" .edit).yaml
	if ! awk -f tests/edit.awk "$1" >"$f" 2>"$tmp/stderr"; then
		reason=$(head -n 1 "$tmp/stderr")
		rm -rf "$tmp" "$f"
		return
	fi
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
	elif ! grep -qxF -e "wheelhouse: $f$expect" "$tmp/stderr"; then
		reason="stderr lacks the line 'wheelhouse: $f$expect'; it said: $(head -n 3 "$tmp/stderr" | tr '\n' '|')"
	else
		reason=$(wrote)
	fi
	rm -rf "$tmp" "$f"
}

n=0
pass=0
fail=0
for e in "$DIR"/[0-9]*.edit; do
	[ -e "$e" ] || continue
	n=$((n + 1))
	name=$(basename "$e" .edit)
	reason=""
	check_one "$e"
	if [ -z "$reason" ]; then
		pass=$((pass + 1))
		echo "ok $n - $name"
	else
		fail=$((fail + 1))
		echo "not ok $n - $name: $reason"
	fi
done
# the old form of a case, a whole copy of its base, is no longer read
for old in "$DIR"/[0-9]*.yaml; do
	[ -e "$old" ] || continue
	n=$((n + 1))
	fail=$((fail + 1))
	echo "not ok $n - $(basename "$old"): a full copy; write it as a .edit fixture"
done

if [ "$n" -eq 0 ]; then
	echo "not ok 1 - no test files in $DIR"
	fail=1
fi
echo "$LABEL: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
