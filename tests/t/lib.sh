# lib.sh - what every tests/t/tNNNN-*.sh script shares, in the manner of
# git's t/test-lib.sh.  Source it, then call the checks and end with t_done:
#
#   . "$(dirname "$0")/lib.sh"     (sets bin to $1, the wheelhouse to test)
#   status_is "simulate the sample" 0 "$bin" simulate samples/abs-vlcc.yaml -o "$tmp/a"
#   check "results.json written" test -s "$tmp/a/results.json"
#   t_done
#
# Each check prints "ok N - what" or "not ok N - what"; t_done prints the
# summary line "tNNNN-name: P passed, F failed" that tests/run.sh adds up,
# and exits 1 if anything failed.  $tmp is a fresh folder, removed at exit;
# status_is leaves the command's stdout in $tmp/out and stderr in $tmp/err.
# Run from the top of the repository: sh tests/t/t0100-simulate.sh build/wheelhouse
set -u
T_NAME=$(basename "$0" .sh)
if [ $# -ne 1 ] || [ ! -x "$1" ]; then
	echo "usage: sh tests/t/$T_NAME.sh WHEELHOUSE_BINARY" >&2
	exit 64
fi
bin=$1
tmp=$(mktemp -d "${TMPDIR:-/tmp}/wh-$T_NAME.XXXXXX") || exit 70
trap 'rm -rf "$tmp"' EXIT
trap 'exit 130' INT TERM
n=0
bad=0

ok() { n=$((n + 1)); echo "ok $n - $1"; }
no() { n=$((n + 1)); bad=$((bad + 1)); echo "not ok $n - $1"; }
check() { # description, then a command that must succeed
	d=$1
	shift
	if "$@" >/dev/null 2>&1; then ok "$d"; else no "$d"; fi
}
status_is() { # description, expected status, command...
	d=$1
	want=$2
	shift 2
	"$@" >"$tmp/out" 2>"$tmp/err"
	got=$?
	if [ "$got" -eq "$want" ]; then ok "$d"; else no "$d (status $got, want $want)"; fi
}

# The sample with a second loading condition, "ballast", into $1.
two_conditions() {
	{
		cat samples/abs-vlcc.yaml
		sed -n '/^  - name: full load/,$p' samples/abs-vlcc.yaml |
			sed 's/name: full load/name: ballast/; s/displacement: 355600 t/displacement: 200000 t/;
			     s/test_speed: 15 kn/test_speed: 16 kn/; s/draft_fwd: 19.4 m/draft_fwd: 9.0 m/;
			     s/draft_aft: 19.4 m/draft_aft: 11.5 m/'
	} >"$1"
}

t_done() {
	echo "$T_NAME: $((n - bad)) passed, $bad failed"
	[ "$bad" -eq 0 ]
	exit
}
