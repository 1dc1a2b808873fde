#!/bin/sh
# t1010-mmg-ship.sh - a ship of the other model family: the KVLCC2 of
# samples/kvlcc2.yaml (model: mmg) through every command, its documents
# naming the model, its read-back, and its 7 m model (tests/ships/).
. "$(dirname "$0")/lib.sh"

ship=samples/kvlcc2.yaml
status_is "check the KVLCC2" 0 "$bin" check "$ship"
check "check names the model" grep -q '^model: MMG standard method' "$tmp/out"
check "and its linear stability" grep -q 'straight-line unstable: c <= 0' "$tmp/out"
# the sample's track reach (illustrative astern data) fails Section 2: exit 1
status_is "run: every document, a mandatory criterion failed (exit 1)" 1 "$bin" run "$ship" -q -o "$tmp/run"
for f in results.json assessment.txt poster.pdf poster.png pilot-card-imo.pdf \
	pilot-card-abs-one-sided.pdf pilot-card-abs-double-sided.pdf \
	full-load/turning_starboard.csv full-load/crash_stop.csv; do
	check "run wrote $f" test -s "$tmp/run/$f"
done
# golden: its results and assessment as they stand (make golden-update
# rewrites them, WH_GOLDEN_UPDATE=1, after a change that means to move them)
for g in results.json assessment.txt; do
	[ -n "${WH_GOLDEN_UPDATE:-}" ] && cp "$tmp/run/$g" "tests/golden/kvlcc2-$g"
	check "$g as tests/golden/kvlcc2-$g" cmp -s "$tmp/run/$g" "tests/golden/kvlcc2-$g"
done
check "results.json names the equations" grep -q '"equations":[[:space:]]*"MMG standard method' "$tmp/run/results.json"
check "the self-propulsion rpm at 15.5 kn" grep -q '"test_rpm":[[:space:]]*73.7' "$tmp/run/results.json"
pdftotext "$tmp/run/poster.pdf" "$tmp/poster.txt" 2>/dev/null
check "the poster's source line names the MMG model" grep -q 'MMG standard method' "$tmp/poster.txt"
check "and not the Guide's" sh -c "! grep -q '3-DOF model of the ABS Guide' '$tmp/poster.txt'"
check "no markup error from the ampersand" sh -c "! grep -q 'Pango' '$tmp/err'"
if /usr/bin/python3 -c 'import jsonschema' 2>/dev/null; then
	check "its results.json validates against the schema" /usr/bin/python3 scripts/validate-results.py \
		docs/results.schema.json "$tmp/run/results.json"
fi
status_is "assess -r of its results" 1 "$bin" assess "$ship" -r "$tmp/run/results.json"
grep -v '^assessment of' "$tmp/out" >"$tmp/assess-r.txt"
grep -v '^assessment of' "$tmp/run/assessment.txt" >"$tmp/assess-run.txt"
check "assess -r rates what run rated" cmp -s "$tmp/assess-r.txt" "$tmp/assess-run.txt"
status_is "poster -r of its results" 0 "$bin" poster "$ship" -r "$tmp/run/results.json" -q --format pdf -o "$tmp/pr"
pdftotext "$tmp/pr/poster.pdf" "$tmp/a.txt" 2>/dev/null
check "poster -r prints what run's poster printed" cmp -s "$tmp/a.txt" "$tmp/poster.txt"
# the 7 m model: simulated at its own scale
status_is "simulate the 7 m model" 0 "$bin" simulate tests/ships/kvlcc2-l7.yaml -q -o "$tmp/l7"
check "at its own self-propulsion point" grep -q '"test_rpm":[[:space:]]*711' "$tmp/l7/results.json"
t_done
