#!/bin/sh
# t0200-assess.sh - assess: Table 11 from a fresh simulation, from a
# results file (-r) and from an Appendix 5 form, --json, --side, and the
# exit status of a failed mandatory criterion.
# usage: sh tests/t/t0200-assess.sh path/to/wheelhouse (from the top of the repository)
. "$(dirname "$0")/lib.sh"

# one simulation, for the -r checks
status_is "simulate the sample, for -r" 0 "$bin" simulate samples/abs-vlcc.yaml -o "$tmp/a"
r=$tmp/a/results.json
two_conditions "$tmp/two.yaml"

# assessment (issue: Table 11 from the simulation, the form and -r)
t11='ratings: Rtd 3  Rta10 2  Rta20 3  Rta 2.5  Rti 5  Rts 5  overall 3.875 (1.1)'
status_is "assess the sample" 0 "$bin" assess samples/abs-vlcc.yaml
check "the sample earns MAN-A" grep -q '^notation: MAN-A' "$tmp/out"
check "the assessment prints the Table 11 rows" grep -q '^Tactical diameter .*2.214 L < TD <= 3.054 L .*rating 3' "$tmp/out"
status_is "assess the starboard side" 0 "$bin" assess samples/abs-vlcc.yaml --side starboard
check "the starboard side gives Table 11's ratings" grep -qF "$t11" "$tmp/out"
status_is "assess a results file" 0 "$bin" assess samples/abs-vlcc.yaml -r "$r" --side starboard
check "a results file gives the same ratings" grep -qF "$t11" "$tmp/out"
status_is "assess the Appendix 5 form" 0 "$bin" assess --form samples/abs-vlcc-form.yaml
check "the form gives Table 11's ratings" grep -qF "$t11" "$tmp/out"
check "the form's notation is MAN-A" grep -q '^notation: MAN-A' "$tmp/out"
status_is "assess --json" 0 "$bin" assess samples/abs-vlcc.yaml -r "$r" --json
check "assess --json has the ratings" grep -qE '"Rtd":[[:space:]]*3' "$tmp/out"
for key in '"assessment"' '"ratings"' '"Rta10"' '"Rta20"' '"Rti"' '"Rts"' \
	'"overall"' '"notation"' '"criteria"'; do
	check "results.json has $key" grep -q "$key" "$r"
done
status_is "--side takes only starboard, port or both" 64 "$bin" assess samples/abs-vlcc.yaml --side aft
status_is "a results file without the condition is bad data" 65 \
	"$bin" assess "$tmp/two.yaml" -r "$r"
sed 's/^      Nd:       -0.00216 .*/      Nd:       -0.0006/; s/^      Ndeta:    -0.00216 .*/      Ndeta:    -0.0006/' \
	samples/abs-vlcc.yaml >"$tmp/weak.yaml"
status_is "a failed mandatory criterion exits 1" 1 "$bin" assess "$tmp/weak.yaml"
check "a weak rudder earns no notation" grep -q '^notation: none' "$tmp/out"

t_done
