#!/bin/sh
# check.sh - every broken Appendix 5 form must be refused with its own
# message.
#
# Usage: sh tests/bad-form/check.sh WHEELHOUSE_BINARY
#
# Each tests/bad-form/NN-name.yaml is a surveyor's form (the values of
# samples/abs-vlcc-form.yaml) with one thing broken; its first line says
# what wheelhouse must print about it:
#
#     # expect: :23:27: zigzag_10.first_overshoot.port must be >= 0
#
# For each file this runs `BIN assess --form FILE` and requires that
#   - it exits with 65 (bad data) and did not crash (status < 128),
#   - stderr holds "FILE" immediately followed by the expected text, so the
#     file name, line and column are all checked,
#   - stdout is empty: a refused form is not assessed.
# It prints "ok N - name" or "not ok N - name: reason" per file, then
# "bad-form: P passed, F failed", and exits 1 if anything failed.
set -u

if [ $# -ne 1 ] || [ ! -x "$1" ]; then
	echo "usage: sh tests/bad-form/check.sh WHEELHOUSE_BINARY" >&2
	exit 64
fi
BIN=$1
DIR=$(dirname "$0")
TIMEOUT=""
command -v timeout >/dev/null 2>&1 && TIMEOUT="timeout 60"

work=$(mktemp -d "${TMPDIR:-/tmp}/wh-bad-form.XXXXXX") || exit 70
trap 'rm -rf "$work"' EXIT
trap 'exit 130' INT TERM

# Why FILE failed, or nothing if it passed.  Runs in the current shell.
check_one() {
	f=$1
	IFS= read -r first <"$f" || first=""
	case $first in
	"# expect: "?*) expect=${first#"# expect: "} ;;
	*) reason="first line is not '# expect: <message>'"; return ;;
	esac
	tmp=$(mktemp -d "$work/run.XXXXXX") || { reason="mktemp failed"; return; }
	# shellcheck disable=SC2086
	$TIMEOUT "$BIN" assess --form "$f" >"$tmp/stdout" 2>"$tmp/stderr"
	rc=$?
	if [ "$rc" -eq 124 ] && [ -n "$TIMEOUT" ]; then
		reason="timed out"
	elif [ "$rc" -ge 128 ]; then
		reason="crashed (status $rc)"
	elif [ "$rc" -ne 65 ]; then
		reason="exit status $rc, expected 65"
	elif ! grep -qF -e "$f$expect" "$tmp/stderr"; then
		reason="stderr lacks '$f$expect'; it said: $(head -n 3 "$tmp/stderr" | tr '\n' '|')"
	elif [ -s "$tmp/stdout" ]; then
		reason="it printed an assessment: $(head -n 1 "$tmp/stdout")"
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
echo "bad-form: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
