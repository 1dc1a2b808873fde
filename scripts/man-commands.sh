#!/bin/sh
# man-commands.sh - the COMMANDS section of man/wheelhouse.1 from the
# program's command table (`wheelhouse help --roff`), between its markers.
#
# Usage: sh scripts/man-commands.sh WHEELHOUSE [--check]
#   without --check: rewrite man/wheelhouse.1 in place;
#   with --check: exit 1 (and say so) when the page is not up to date.
set -eu
bin=$1
page=man/wheelhouse.1
new=$(mktemp)
gen=$(mktemp)
trap 'rm -f "$new" "$gen"' EXIT
"$bin" help --roff >"$gen"
awk -v gen="$gen" '
	index($0, "BEGIN COMMANDS") == 5 { print; while ((getline l < gen) > 0) print l; skip = 1; next }
	index($0, "END COMMANDS") == 5 { skip = 0 }
	!skip { print }' "$page" >"$new"
if [ "${2:-}" = --check ]; then
	if cmp -s "$new" "$page"; then
		echo "man: $page is up to date"
	else
		echo "man: $page is not what 'wheelhouse help --roff' gives: run 'make man'" >&2
		exit 1
	fi
else
	cat "$new" >"$page"
fi
