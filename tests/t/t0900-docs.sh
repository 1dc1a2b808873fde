#!/bin/sh
# t0900-docs.sh - the manual and the documented formats, as a user meets
# them: every man page renders without a warning, the command list of
# wheelhouse(1) is the command table's, `make install` puts the pages
# where `man` finds them, results.json (of one and of two conditions, and
# with a zig-zag the rudder cannot reach) validates against
# docs/results.schema.json, --json outputs parse, and the repository
# stands alone (cites nothing outside it).
. "$(dirname "$0")/lib.sh"

for page in man/*.1 man/*.5; do
	check "$page renders without warnings" sh -c \
		"groff -man -Tutf8 -ww -z '$page' 2>&1 | grep . && exit 1; exit 0"
	check "man -l $page" sh -c "MANWIDTH=80 man -l '$page' 2>&1 | grep -q '^NAME'"
done
check "wheelhouse(1) lists the command table" sh scripts/man-commands.sh "$bin" --check
for c in run pilot-card poster simulate assess check plot bench help; do
	check "wheelhouse(1) has a section for $c" grep -q "^\\.SS $c\$" man/wheelhouse.1
	check "$c --help exits 0 with its usage" sh -c "'$bin' $c --help | grep -q '^usage: wheelhouse $c'"
	check "$c -h is the same" sh -c "'$bin' $c -h >'$tmp/h' && '$bin' $c --help | cmp -s - '$tmp/h'"
done

# make install, then man finds the pages (a staging prefix)
stage="$tmp/stage"
check "make install into a staging prefix" make -s install PREFIX="$stage" BUILD="$(dirname "$bin")"
check "man wheelhouse after make install" sh -c "MANPATH='$stage/share/man' man wheelhouse | grep -q 'COMMANDS'"
check "man 5 wheelhouse-vessel after make install" \
	sh -c "MANPATH='$stage/share/man' man 5 wheelhouse-vessel | grep -q 'x_cg'"

# results.json against its schema
py=/usr/bin/python3
schema=docs/results.schema.json
if $py -c 'import jsonschema' 2>/dev/null; then
	check "simulate the sample" "$bin" simulate samples/abs-vlcc.yaml -o "$tmp/one"
	check "the sample's results.json validates against the schema" \
		$py scripts/validate-results.py $schema "$tmp/one/results.json"
	check "results.json says its schema_version first" \
		sh -c "sed -n 2p '$tmp/one/results.json' | grep -q '\"schema_version\":[[:space:]]*1,'"
	{
		cat samples/abs-vlcc.yaml
		sed -n '/^  - name: full load/,$p' samples/abs-vlcc.yaml |
			sed 's/name: full load/name: ballast/; s/displacement: 355600 t/displacement: 200000 t/;
			     s/draft_fwd: 19.4 m/draft_fwd: 9.0 m/; s/draft_aft: 19.4 m/draft_aft: 11.5 m/'
	} >"$tmp/two.yaml"
	check "simulate two conditions" "$bin" simulate "$tmp/two.yaml" -o "$tmp/two"
	check "two conditions validate" $py scripts/validate-results.py $schema "$tmp/two/results.json"
	sed 's/^  max_angle: 35 deg/  max_angle: 15 deg/' samples/abs-vlcc.yaml >"$tmp/small.yaml"
	if grep -q '^  max_angle: 15 deg' "$tmp/small.yaml"; then
		check "simulate with a 15 deg rudder" "$bin" simulate "$tmp/small.yaml" -o "$tmp/small"
		check "a zig-zag not run still validates" $py scripts/validate-results.py $schema \
			"$tmp/small/results.json"
	else
		no "the sample's rudder.max_angle line moved: fix tests/t/t0900-docs.sh"
	fi
	sed 's/"schema_version":[[:space:]]*1/"schema_version": 2/' "$tmp/one/results.json" >"$tmp/v2.json"
	if $py scripts/validate-results.py $schema "$tmp/v2.json" >/dev/null 2>&1; then
		no "a wrong schema_version is refused by the schema"
	else
		ok "a wrong schema_version is refused by the schema"
	fi
	check "check --json is JSON" sh -c "'$bin' check samples/abs-vlcc.yaml --json | $py -m json.tool >/dev/null"
	check "assess --json is JSON" sh -c "'$bin' assess samples/abs-vlcc.yaml -r '$tmp/one/results.json' --json | $py -m json.tool >/dev/null"
else
	no "python3-jsonschema is installed (scripts/deps.sh installs it)"
fi

# the repository stands alone
check "README.md is under 250 lines" test "$(wc -l <README.md)" -lt 250
check "nothing cites files outside the repository" sh -c \
	"! git grep -nE 'NOTES\\.md|DESIGN\\.md|\\.\\./shared' -- . ':!tests/t/t0900-docs.sh' | grep ."
check "a LICENSE" test -s LICENSE

t_done
