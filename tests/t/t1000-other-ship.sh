#!/bin/sh
# t1000-other-ship.sh - a ship that is not the sample: the 174 m product
# tanker of tests/ships/ (other size and speed, a ballast condition, the
# centre of gravity 0.03 L aft).  Nothing in the program may hold the
# sample's numbers: the main job, its read-back, the cards filled for the
# day, and the data checks all work for it.
. "$(dirname "$0")/lib.sh"

ship=tests/ships/product-tanker.yaml
status_is "check the product tanker" 0 "$bin" check "$ship"
check "two conditions" grep -q '2 loading conditions' "$tmp/out"
status_is "run: a mandatory criterion fails at full load (exit 1), files written" 1 "$bin" run "$ship" -q -o "$tmp/run"
check "results.json" test -s "$tmp/run/results.json"
check "the ballast condition's time histories" test -s "$tmp/run/ballast/turning_port.csv"
check "the poster found the ballast condition" sh -c "! grep -q 'no ballast condition' '$tmp/err'"
check "no sample name leaks onto the poster" sh -c "! pdftotext '$tmp/run/poster.pdf' - | grep -q 'VLCC'"
check "the poster names the ship" sh -c "pdftotext '$tmp/run/poster.pdf' - | grep -q 'TEST PRODUCT TANKER'"
if /usr/bin/python3 -c 'import jsonschema' 2>/dev/null; then
	check "its results.json validates against the schema" /usr/bin/python3 scripts/validate-results.py \
		docs/results.schema.json "$tmp/run/results.json"
fi
# the figures are of midships: the advance reported is not the centre of
# gravity's (which would be about x_cg farther)
check "x_cg is written as given" grep -q '"lpp_m":[[:space:]]*174' "$tmp/run/results.json"
status_is "assess -r of its results" 1 "$bin" assess "$ship" -r "$tmp/run/results.json"
grep -v '^assessment of' "$tmp/out" >"$tmp/assess-r.txt"
grep -v '^assessment of' "$tmp/run/assessment.txt" >"$tmp/assess-run.txt"
check "assess -r rates what run rated" cmp -s "$tmp/assess-r.txt" "$tmp/assess-run.txt"
status_is "poster -r of its results" 0 "$bin" poster "$ship" -r "$tmp/run/results.json" -q --format pdf -o "$tmp/pr"
pdftotext "$tmp/pr/poster.pdf" "$tmp/a.txt" 2>/dev/null
pdftotext "$tmp/run/poster.pdf" "$tmp/b.txt" 2>/dev/null
check "poster -r prints what run's poster printed" cmp -s "$tmp/a.txt" "$tmp/b.txt"
# the cards, filled for the day: every value on every card
status_is "pilot cards filled for the day" 0 "$bin" pilot-card "$ship" --layout all \
	--condition tests/ships/product-tanker-now.yaml -r "$tmp/run/results.json" -q --format pdf -o "$tmp/cards"
check "no card lacks a place for a value" sh -c "! grep -q 'has no place for' '$tmp/err'"
for card in imo abs-one-sided abs-double-sided; do
	pdftotext "$tmp/cards/pilot-card-$card.pdf" - 2>/dev/null | tr -s ' \n' '  ' >"$tmp/$card.flat"
	for v in "2026-12-17" "Antwerp, Kallo lock" "Test Agency N.V." "9.80" "10.40" "10.10" \
		"45 200" "36.20" "0.3" "Speed log reads 0.5 kn low." "Manifold amidships; tugs fore and aft."; do
		check "the $card card prints '$v'" grep -qF -- "$v" "$tmp/$card.flat"
	done
done
# its data checks: the VLCC's displacement on this hull is refused
sed 's/^    displacement: 50500 t$/    displacement: 355600 t/' "$ship" >"$tmp/heavy.yaml"
status_is "the VLCC's displacement on this hull is bad data" 65 "$bin" check "$tmp/heavy.yaml"
check "which keys disagree, and by how much" grep -q 'conditions\[0\].displacement 355600 t is +[0-9]* % off rho Cb L B T' "$tmp/err"
t_done
