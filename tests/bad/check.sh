#!/bin/sh
# check.sh - every broken vessel file must be refused with its own message.
#
# Usage: sh tests/bad/check.sh WHEELHOUSE_BINARY
#
# Each tests/bad/NN-name.yaml is the sample vessel with one thing broken;
# its first line says what wheelhouse must print about it:
#
#     # expect: :23:9: particulars.lpp must be > 0 (got -3 m)
#
# For each file this runs `BIN simulate FILE -o TMP/out` in a fresh
# temporary directory and requires that
#   - it exits with 65 (bad data) and did not crash (status < 128),
#   - stderr holds "FILE" immediately followed by the expected text, so the
#     file name, line and column are all checked,
#   - TMP/out is absent or empty: refused input writes nothing.
# It prints "ok N - name" or "not ok N - name: reason" per file, then
# "bad: P passed, F failed", and exits 1 if anything failed.
set -u

if [ $# -ne 1 ] || [ ! -x "$1" ]; then
	echo "usage: sh tests/bad/check.sh WHEELHOUSE_BINARY" >&2
	exit 64
fi
BIN=$1
DIR=$(dirname "$0")
TIMEOUT=""
command -v timeout >/dev/null 2>&1 && TIMEOUT="timeout 60"

work=$(mktemp -d "${TMPDIR:-/tmp}/wh-bad.XXXXXX") || exit 70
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
	$TIMEOUT "$BIN" simulate "$f" -o "$tmp/out" >"$tmp/stdout" 2>"$tmp/stderr"
	rc=$?
	if [ "$rc" -eq 124 ] && [ -n "$TIMEOUT" ]; then
		reason="timed out"
	elif [ "$rc" -ge 128 ]; then
		reason="crashed (status $rc)"
	elif [ "$rc" -ne 65 ]; then
		reason="exit status $rc, expected 65"
	elif ! grep -qF -e "$f$expect" "$tmp/stderr"; then
		reason="stderr lacks '$f$expect'; it said: $(head -n 3 "$tmp/stderr" | tr '\n' '|')"
	elif [ -e "$tmp/out" ] && [ ! -d "$tmp/out" ]; then
		reason="it wrote $tmp/out"
	elif [ -d "$tmp/out" ] && [ -n "$(ls -A "$tmp/out")" ]; then
		reason="it wrote into the output directory: $(ls -A "$tmp/out" | head -n 3 | tr '\n' ' ')"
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
echo "bad: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
