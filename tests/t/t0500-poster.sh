#!/bin/sh
# t0500-poster.sh - poster: the PDF, PNG and SVG of the sample, its text
# and the simulated values it prints, paper sizes, templates that do not
# fit, blank fields, -r with a results file.
# usage: sh tests/t/t0500-poster.sh path/to/wheelhouse (from the top of the repository)
. "$(dirname "$0")/lib.sh"

# one simulation: the values the poster must print, and a results file for -r
status_is "simulate the sample, for its results" 0 "$bin" simulate samples/abs-vlcc.yaml -o "$tmp/a"

# the wheelhouse poster
status_is "poster of the sample" 0 "$bin" poster samples/abs-vlcc.yaml -o "$tmp/poster"
check "poster writes the PDF" sh -c "head -c 5 '$tmp/poster/poster.pdf' | grep -q '%PDF-'"
check "poster writes the PNG" sh -c "head -c 4 '$tmp/poster/poster.png' | grep -q PNG"
check "poster warns that the sample has no ballast condition" grep -q 'no ballast condition; the poster prints a blank field' "$tmp/err"
check "poster warns once per missing value" sh -c "[ \$(grep -c 'no ballast condition' '$tmp/err') -eq 1 ]"
if command -v pdfinfo >/dev/null 2>&1; then
	check "the poster is A2 landscape" sh -c "pdfinfo '$tmp/poster/poster.pdf' | grep -q 'Page size: *1683.* x 1190'"
	check "the poster PDF has its title" sh -c "pdfinfo '$tmp/poster/poster.pdf' | grep -q 'Title: *ABS SAMPLE VLCC: wheelhouse poster'"
fi
if command -v pdftotext >/dev/null 2>&1; then
	pdftotext "$tmp/poster/poster.pdf" "$tmp/poster.txt" 2>/dev/null
	for w in "Part 1" "Part 2" "Part 3" "Part 4" "Part 5" "Part 6" "Part 7" "Part 8" "Part 9" \
		"PERFORMANCE MAY DIFFER" "ABSV1" "9999993" "Rudder angle for neutral effect" "ICORELS"; do
		check "the poster prints '$w'" grep -q "$w" "$tmp/poster.txt"
	done
	# the simulation's straight-line equilibrium (docs/model.md section 3:
	# 0.87 deg to starboard for the sample), rounded as the poster prints it
	nr=$(awk -F'\t' '/"neutral_rudder_deg"/ { gsub(/[ ,]/, "", $NF); printf "%.1f", $NF; exit }' "$tmp/a/results.json")
	check "the poster prints the simulation's rudder angle for neutral effect ($nr deg starboard)" sh -c "grep -q '^$nr° starboard$' '$tmp/poster.txt'"
	check "which is docs/model.md section 3's 0.87 deg, rounded" test "$nr" = 0.9
fi
status_is "poster on A3, portrait, as SVG too" 0 "$bin" poster samples/abs-vlcc.yaml --paper A3 --portrait --format pdf,svg -o "$tmp/pa3"
check "the A3 portrait poster is an SVG too" grep -q '<svg' "$tmp/pa3/poster.svg"
if command -v pdfinfo >/dev/null 2>&1; then
	check "the A3 portrait poster is 842 x 1191 pt" sh -c "pdfinfo '$tmp/pa3/poster.pdf' | grep -q 'Page size: *841.* x 1190'"
fi
status_is "poster --ballast names a condition that is not there" 64 "$bin" poster samples/abs-vlcc.yaml --ballast light -o "$tmp/pnob"
check "the missing ballast condition is named" grep -q 'no condition "light"' "$tmp/err"
check "and nothing is written" test ! -e "$tmp/pnob/poster.pdf"
sed -e 's/^type_size: 12 /type_size: 40 /' -e 's/^paper: A2/paper: A5/' templates/poster.yaml >"$tmp/bigtype.yaml"
status_is "a template whose parts cannot hold their type is refused" 65 "$bin" poster samples/abs-vlcc.yaml --template "$tmp/bigtype.yaml" -o "$tmp/pbig"
check "it names the part that does not fit" grep -q 'part 1 (drafts_propulsion.*does not fit its cell' "$tmp/err"
check "and writes nothing" test ! -e "$tmp/pbig/poster.pdf"
status_is "a poster on Letter is drawn" 0 "$bin" poster samples/abs-vlcc.yaml --paper Letter --format pdf -o "$tmp/pletter"
status_is "a poster on A5 is drawn" 0 "$bin" poster samples/abs-vlcc.yaml --paper A5 --format pdf -o "$tmp/pa5"
check "with a warning that its text is too small to read" grep -q 'poster: text as small as .* pt, below the 5 pt' "$tmp/err"
status_is "poster on an unknown paper is a usage error" 64 "$bin" poster samples/abs-vlcc.yaml --paper B9 -o "$tmp/x"
sed -e '/^anchors:/,/^$/d' -e '/^shackle_length/d' samples/abs-vlcc.yaml >"$tmp/noanchor.yaml"
status_is "poster of a vessel without anchor data" 0 "$bin" poster "$tmp/noanchor.yaml" --format pdf -o "$tmp/pna"
check "it warns that the anchor data are blank" grep -q 'no anchor data (anchors)' "$tmp/err"
WHEELHOUSE_TEMPLATES=/nonexistent status_is "a missing template folder is a clear error" 65 "$bin" poster samples/abs-vlcc.yaml -o "$tmp/pnt"
check "it names WHEELHOUSE_TEMPLATES" grep -q 'WHEELHOUSE_TEMPLATES' "$tmp/err"

# the poster from the results of an earlier simulation
# a time history whose run no manoeuvre of the table makes: an error
cp -r "$tmp/a" "$tmp/odd"
sed 's/; manoeuvre: turning_port$/; manoeuvre: turning_aft/' "$tmp/a/full-load/turning_port.csv" \
	>"$tmp/odd/full-load/turning_port.csv"
sed 's/"turning_port"/"turning_aft"/' "$tmp/a/results.json" >"$tmp/odd/results.json"
status_is "poster -r with an unknown run name is bad data" 65 "$bin" poster samples/abs-vlcc.yaml -r "$tmp/odd/results.json" -o "$tmp/pr4"
check "the unknown run is named" grep -q "unknown manoeuvre 'turning_aft'" "$tmp/err"
check "nothing written for an unknown run" test ! -e "$tmp/pr4"
status_is "assess -r with an unknown run name is bad data" 65 "$bin" assess samples/abs-vlcc.yaml -r "$tmp/odd/results.json"
check "assess names the unknown key" grep -q "manoeuvres.turning_aft: no manoeuvre of wheelhouse has that name" "$tmp/err"
# results of another vessel file: refused, or with --force said on the page
sed 's/^  call_sign: ABSV1/  call_sign: ABSV2/' samples/abs-vlcc.yaml >"$tmp/renamed.yaml"
status_is "poster -r with the results of another version of the file is bad data" 65 \
	"$bin" poster "$tmp/renamed.yaml" -r "$tmp/a/results.json" -o "$tmp/pf"
check "the refusal names both fingerprints and --force" \
	grep -q "results of another version of this vessel file: .*fingerprint .*give --force" "$tmp/err"
check "nothing written for refused results" test ! -e "$tmp/pf"
status_is "poster -r --force uses them" 0 "$bin" poster "$tmp/renamed.yaml" -r "$tmp/a/results.json" --force --format pdf -o "$tmp/pf"
check "--force warns" grep -q "used as --force says" "$tmp/err"
if command -v pdftotext >/dev/null 2>&1; then
	check "the forced poster says so on its page" sh -c "pdftotext '$tmp/pf/poster.pdf' - | grep -q '^FORCED (--force): drawn from'"
fi
status_is "assess -r of another file is bad data" 65 "$bin" assess "$tmp/renamed.yaml" -r "$tmp/a/results.json"
status_is "assess -r --force" 0 "$bin" assess "$tmp/renamed.yaml" -r "$tmp/a/results.json" --force
check "the forced assessment says so" grep -q '^FORCED (--force)' "$tmp/out"
status_is "poster -r with no such file" 66 "$bin" poster samples/abs-vlcc.yaml -r "$tmp/none/results.json" -o "$tmp/pr2"
mkdir -p "$tmp/other"
sed 's/"full load"/"light ship"/' "$tmp/a/results.json" >"$tmp/other/results.json"
status_is "poster -r with the results of another file" 65 "$bin" poster samples/abs-vlcc.yaml -r "$tmp/other/results.json" -o "$tmp/pr3"
check "names the condition it lacks" grep -q 'no condition "full load" in it' "$tmp/err"

# the ballast condition found by its name in any case, or by role
{
	cat samples/abs-vlcc.yaml
	sed -n '/^  - name: full load/,$p' samples/abs-vlcc.yaml |
		sed 's/name: full load/name: Ballast/; s/displacement: 355600 t/displacement: 200000 t/;
		     s/draft_fwd: 19.4 m/draft_fwd: 9.0 m/; s/draft_aft: 19.4 m/draft_aft: 11.5 m/'
} >"$tmp/capital.yaml"
status_is "a condition named Ballast is the ballast condition" 0 "$bin" poster "$tmp/capital.yaml" --format pdf -o "$tmp/cap"
check "no 'no ballast condition' warning for it" sh -c "! grep -q 'no ballast condition' '$tmp/err'"
sed 's/name: Ballast/name: light/; s/^    data: estimated  *# simulation, not trials$/    data: estimated/' "$tmp/capital.yaml" |
	awk '/name: light/ { print; print "    role: ballast"; next } { print }' >"$tmp/role.yaml"
status_is "role: ballast marks the ballast condition" 0 "$bin" poster "$tmp/role.yaml" --format pdf -o "$tmp/role"
check "found by its role" sh -c "! grep -q 'no ballast condition' '$tmp/err'"
status_is "--ballast in any case" 0 "$bin" poster "$tmp/capital.yaml" --ballast BALLAST --format pdf -o "$tmp/cap2"
status_is "--ballast naming no condition" 64 "$bin" poster "$tmp/capital.yaml" --ballast heavy --format pdf -o "$tmp/cap3"
check "the message lists the conditions" grep -q 'the conditions are "full load", "Ballast"' "$tmp/err"

# -r reads the CSVs of the tracks the poster draws only (doc_draws_track):
# a spoilt zig-zag or spiral, which it takes from results.json, changes
# nothing; a spoilt turning circle is said
status_is "poster -r" 0 env SOURCE_DATE_EPOCH=1700000000 "$bin" poster samples/abs-vlcc.yaml -r "$tmp/a/results.json" \
	--format png,pdf --dpi 72 -q -o "$tmp/pk1"
cp -r "$tmp/a" "$tmp/spoilt"
for f in zigzag_10_port spiral_starboard pullout_port; do
	printf 'not a number\n' >>"$tmp/spoilt/full-load/$f.csv"
done
status_is "poster -r with untracked runs' CSVs spoilt" 0 env SOURCE_DATE_EPOCH=1700000000 "$bin" poster samples/abs-vlcc.yaml \
	-r "$tmp/spoilt/results.json" --format png,pdf --dpi 72 -q -o "$tmp/pk2"
check "the same poster, byte for byte" diff -r "$tmp/pk1" "$tmp/pk2"
printf 'not a number\n' >>"$tmp/spoilt/full-load/turning_port.csv"
status_is "poster -r with a turning circle's CSV spoilt" 65 "$bin" poster samples/abs-vlcc.yaml \
	-r "$tmp/spoilt/results.json" --format pdf -q -o "$tmp/pk3"
check "names the file" grep -q "turning_port.csv" "$tmp/err"
t_done
