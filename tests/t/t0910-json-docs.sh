#!/bin/sh
# t0910-json-docs.sh - the documented --json outputs: `check --json`
# validates against docs/check.schema.json and `assess --json` against
# docs/assess.schema.json (docs/check-json.md, docs/assess-json.md), for
# the sample, two conditions, a 15 deg rudder (no 20/20 zig-zag), a
# vessel without a bridge, the product tanker of tests/ships/ (whose full
# load fails: every condition is still written), an Appendix 5 form and
# assess -r; "forced" is there only when --force used another vessel
# file's results; the assessment is results.json's; and each schema
# refuses a wrong type.
. "$(dirname "$0")/lib.sh"

py=/usr/bin/python3
cs=docs/check.schema.json
as=docs/assess.schema.json

# stdout of the last status_is into $tmp/$1.json
keep() { cp "$tmp/out" "$tmp/$1.json"; }
valid() { # description, schema, file
	check "$1" $py scripts/validate-results.py "$2" "$3"
}
refused() { # description, schema, file
	if $py scripts/validate-results.py "$2" "$3" >/dev/null 2>&1; then
		no "$1"
	else
		ok "$1"
	fi
}
# a Python expression on the JSON document d of file $2 must be true
holds() { # description, file, expression
	check "$1" $py -c 'import json, sys
d = json.load(open(sys.argv[1]))
sys.exit(0 if eval(sys.argv[2]) else 1)' "$2" "$3"
}

for f in docs/check-json.md docs/assess-json.md $cs $as; do
	check "$f exists" test -s "$f"
done

if ! $py -c 'import jsonschema' 2>/dev/null; then
	no "python3-jsonschema is installed (scripts/deps.sh installs it)"
	t_done
fi

check "$cs is a valid draft 2020-12 schema" $py -c 'import json, sys, jsonschema
jsonschema.Draft202012Validator.check_schema(json.load(open(sys.argv[1])))' $cs
check "$as is a valid draft 2020-12 schema" $py -c 'import json, sys, jsonschema
jsonschema.Draft202012Validator.check_schema(json.load(open(sys.argv[1])))' $as
check "the assessment definitions of $as are those of docs/results.schema.json" \
	$py -c 'import json, sys
a = json.load(open(sys.argv[1]))["$defs"]
r = json.load(open(sys.argv[2]))["$defs"]
sys.exit(0 if all(a[k] == r[k] for k in ("num", "rating", "assessment", "criterion")) else 1)' \
	$as docs/results.schema.json

# the vessel files
two_conditions "$tmp/two.yaml"
sed 's/^  max_angle: 35 deg/  max_angle: 15 deg/' samples/abs-vlcc.yaml >"$tmp/small.yaml"
check "the 15 deg rudder file differs from the sample (rudder.max_angle line found)" \
	grep -q '^  max_angle: 15 deg' "$tmp/small.yaml"
sed 's/^  max_angle: 35 deg/  max_angle: 15 deg/' "$tmp/two.yaml" >"$tmp/two-small.yaml"
sed '/^bridge:/,/^$/d' samples/abs-vlcc.yaml >"$tmp/nobridge.yaml"
check "the file without a bridge has none (bridge section found)" \
	sh -c "grep -q '^bridge:' samples/abs-vlcc.yaml && ! grep -q '^bridge:' '$tmp/nobridge.yaml'"
sed 's/^  call_sign: ABSV1/  call_sign: ABSV2/' samples/abs-vlcc.yaml >"$tmp/other.yaml"
check "the other version of the sample differs (call_sign line found)" \
	grep -q '^  call_sign: ABSV2' "$tmp/other.yaml"

# check --json
status_is "check --json of the sample" 0 "$bin" check samples/abs-vlcc.yaml --json
keep check-one
valid "check --json of the sample validates" $cs "$tmp/check-one.json"
holds "check --json of the sample: one condition, unstable, radius null" "$tmp/check-one.json" \
	'len(d["conditions"]) == 1 and d["conditions"][0]["linear_stability"]["stable"] is False and d["conditions"][0]["linear_stability"]["turning_radius_L"] is None'
status_is "check --json of two conditions" 0 "$bin" check "$tmp/two.yaml" --json
keep check-two
valid "check --json of two conditions validates" $cs "$tmp/check-two.json"
holds "check --json of two conditions has both, full load first" "$tmp/check-two.json" \
	'[c["name"] for c in d["conditions"]] == ["full load", "ballast"]'
status_is "check --json with a 15 deg rudder" 0 "$bin" check "$tmp/small.yaml" --json
keep check-small
valid "check --json with a 15 deg rudder validates" $cs "$tmp/check-small.json"
status_is "check --json without a bridge" 0 "$bin" check "$tmp/nobridge.yaml" --json
keep check-nobridge
valid "check --json without a bridge validates" $cs "$tmp/check-nobridge.json"
holds "without a bridge the blind sector is null, its limit is not" "$tmp/check-nobridge.json" \
	'd["conditions"][0]["poster_tables"]["blind_sector_m"] is None and d["conditions"][0]["poster_tables"]["blind_sector_limit_m"] > 0'

# assess --json: simulated, from a form, read back
status_is "assess --json of the sample" 0 "$bin" assess samples/abs-vlcc.yaml --json
keep assess-one
valid "assess --json of the sample validates" $as "$tmp/assess-one.json"
holds "assess --json of the sample: source simulation, no forced" "$tmp/assess-one.json" \
	'd["source"] == "simulation" and "forced" not in d'
status_is "assess --json of two conditions" 0 "$bin" assess "$tmp/two.yaml" --json
keep assess-two
valid "assess --json of two conditions validates" $as "$tmp/assess-two.json"
status_is "assess --json with a 15 deg rudder exits 1 (20/20 zig-zag not run)" 1 \
	"$bin" assess "$tmp/small.yaml" --json
keep assess-small
valid "assess --json with a 15 deg rudder validates" $as "$tmp/assess-small.json"
holds "with a 15 deg rudder the 20/20 overshoot is null, rated 0, not measured" "$tmp/assess-small.json" \
	'[(c["value"], c["rating"], c.get("note")) for c in d["conditions"][0]["assessment"]["criteria"] if c["id"] == "overshoot_20_first"] == [(None, 0, "not measured")]'
ship=tests/ships/product-tanker.yaml
status_is "check --json of the product tanker" 0 "$bin" check $ship --json
keep check-tanker
valid "check --json of the product tanker validates" $cs "$tmp/check-tanker.json"
holds "the product tanker is outside Appendix 4 Table 1 (L/B)" "$tmp/check-tanker.json" \
	'"L/B" in [w["parameter"] for w in d["conditions"][0]["appendix4_turning"]["outside_table_1"]]'
status_is "assess --json of the product tanker exits 1 (full load fails)" 1 "$bin" assess $ship --json
keep assess-tanker
valid "assess --json of the product tanker validates" $as "$tmp/assess-tanker.json"
holds "assess --json goes on past a failed full load" "$tmp/assess-tanker.json" \
	'len(d["conditions"]) == 2 and d["conditions"][0]["assessment"]["mandatory_failed"] is True'
status_is "assess --json of two conditions with a 15 deg rudder exits 1" 1 \
	"$bin" assess "$tmp/two-small.yaml" --json
keep assess-two-small
valid "assess --json of two conditions with a 15 deg rudder validates" $as "$tmp/assess-two-small.json"
holds "... and has both conditions" "$tmp/assess-two-small.json" \
	'[c["name"] for c in d["conditions"]] == ["full load", "ballast"]'
status_is "assess --form --json" 0 "$bin" assess --form samples/abs-vlcc-form.yaml --json
keep assess-form
valid "assess --form --json validates" $as "$tmp/assess-form.json"
holds "assess --form --json has the form keys, no source" "$tmp/assess-form.json" \
	'd["form"] == "samples/abs-vlcc-form.yaml" and "source" not in d and "conditions" not in d'

check "simulate the sample" "$bin" simulate samples/abs-vlcc.yaml -o "$tmp/one"
check "simulate two conditions" "$bin" simulate "$tmp/two.yaml" -o "$tmp/two"
check "simulate with a 15 deg rudder" "$bin" simulate "$tmp/small.yaml" -o "$tmp/small"
status_is "assess -r --json of the sample" 0 "$bin" assess samples/abs-vlcc.yaml -r "$tmp/one/results.json" --json
keep assess-r-one
valid "assess -r --json of the sample validates" $as "$tmp/assess-r-one.json"
holds "assess -r --json names its source, no forced" "$tmp/assess-r-one.json" \
	'd["source"].endswith("one/results.json") and "forced" not in d'
status_is "assess -r --json of two conditions" 0 "$bin" assess "$tmp/two.yaml" -r "$tmp/two/results.json" --json
keep assess-r-two
valid "assess -r --json of two conditions validates" $as "$tmp/assess-r-two.json"
status_is "assess -r --json with a 15 deg rudder exits 1" 1 \
	"$bin" assess "$tmp/small.yaml" -r "$tmp/small/results.json" --json
keep assess-r-small
valid "assess -r --json with a 15 deg rudder validates" $as "$tmp/assess-r-small.json"

# the assessment is results.json's, simulated or read back
same() { # description, assess output, results.json
	check "$1" $py -c 'import json, sys
a = json.load(open(sys.argv[1]))["conditions"]
r = json.load(open(sys.argv[2]))["conditions"]
sys.exit(0 if [c["assessment"] for c in a] == [c["assessment"] for c in r] else 1)' "$2" "$3"
}
for k in one two; do
	same "assess --json ($k): the assessment is results.json's" "$tmp/assess-$k.json" "$tmp/$k/results.json"
	same "assess -r --json ($k): the assessment is results.json's" "$tmp/assess-r-$k.json" "$tmp/$k/results.json"
done

# "forced" only with --force, and only when it used another file's results
status_is "assess -r of another version of the vessel file is refused" 65 \
	"$bin" assess "$tmp/other.yaml" -r "$tmp/one/results.json" --json
check "... and writes nothing on standard output" test ! -s "$tmp/out"
status_is "assess -r --force --json of another version" 0 \
	"$bin" assess "$tmp/other.yaml" -r "$tmp/one/results.json" --force --json
keep assess-forced
valid "assess -r --force --json validates" $as "$tmp/assess-forced.json"
holds "assess -r --force --json has forced, after source" "$tmp/assess-forced.json" \
	'list(d)[:3] == ["vessel", "source", "forced"] and d["forced"].startswith("FORCED (--force): ")'
status_is "assess -r --force --json of the same vessel file" 0 \
	"$bin" assess samples/abs-vlcc.yaml -r "$tmp/one/results.json" --force --json
keep assess-force-same
holds "no forced when --force was not needed" "$tmp/assess-force-same.json" '"forced" not in d'

# a wrong type is refused by each schema
sed 's/"steady_diameter_L":[[:space:]]*\([-0-9.e+]*\)/"steady_diameter_L": "\1"/' \
	"$tmp/check-one.json" >"$tmp/bad-check-type.json"
check "(a string made of check's steady_diameter_L)" grep -q '"steady_diameter_L": "' "$tmp/bad-check-type.json"
refused "$cs refuses a string for a number" $cs "$tmp/bad-check-type.json"
sed 's/"stable":[[:space:]]*false/"stable": 0/' "$tmp/check-one.json" >"$tmp/bad-check-bool.json"
refused "$cs refuses a number for a boolean" $cs "$tmp/bad-check-bool.json"
sed 's/"vessel":/"extra": 1, "vessel":/' "$tmp/check-one.json" >"$tmp/bad-check-key.json"
refused "$cs refuses an unknown key" $cs "$tmp/bad-check-key.json"
sed 's/"froude_number":[[:space:]]*\([-0-9.e+]*\)/"froude_number": "\1"/' \
	"$tmp/assess-one.json" >"$tmp/bad-assess-type.json"
check "(a string made of assess's froude_number)" grep -q '"froude_number": "' "$tmp/bad-assess-type.json"
refused "$as refuses a string for a number" $as "$tmp/bad-assess-type.json"
sed 's/"Rtd":[[:space:]]*\([0-9]*\)/"Rtd": 2.5/' "$tmp/assess-one.json" >"$tmp/bad-assess-rating.json"
refused "$as refuses a rating that is not an integer" $as "$tmp/bad-assess-rating.json"
sed 's/"trial_date":[[:space:]]*"\([0-9-]*\)"/"trial_date": 20260601/' \
	"$tmp/assess-form.json" >"$tmp/bad-form-type.json"
refused "$as refuses a number for the form's trial_date" $as "$tmp/bad-form-type.json"
sed 's/"source":/"form": "x", "source":/' "$tmp/assess-one.json" >"$tmp/bad-assess-mixed.json"
refused "$as refuses a mix of the vessel and form keys" $as "$tmp/bad-assess-mixed.json"
refused "$as refuses check's output" $as "$tmp/check-one.json"
refused "$cs refuses assess's output" $cs "$tmp/assess-one.json"

t_done
