#!/bin/sh
# cli.sh - the command line as a user meets it: help and version, exit
# codes, the files `simulate` writes, atomic replacement, determinism.
# usage: sh tests/cli.sh path/to/wheelhouse
set -u
bin=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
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

status_is "--version exits 0" 0 "$bin" --version
check "--version names the program" grep -q '^wheelhouse [0-9]' "$tmp/out"
status_is "--help exits 0" 0 "$bin" --help
check "--help lists simulate" grep -q 'simulate' "$tmp/out"
status_is "help simulate exits 0" 0 "$bin" help simulate
check "help simulate gives the usage" grep -q 'usage: wheelhouse simulate' "$tmp/out"
status_is "help of an unknown subcommand is a usage error" 64 "$bin" help frobnicate
status_is "no subcommand is a usage error" 64 "$bin"
status_is "an unknown subcommand is a usage error" 64 "$bin" frobnicate
status_is "simulate without -o is a usage error" 64 "$bin" simulate samples/abs-vlcc.yaml
status_is "an unknown option is a usage error" 64 "$bin" simulate samples/abs-vlcc.yaml -o "$tmp/x" --fast
status_is "a missing vessel file exits 66" 66 "$bin" simulate "$tmp/none.yaml" -o "$tmp/x"
check "a missing file is named" grep -q "none.yaml" "$tmp/err"
check "nothing written for a missing file" test ! -e "$tmp/x"

status_is "simulate the sample" 0 "$bin" simulate samples/abs-vlcc.yaml -o "$tmp/a"
r=$tmp/a/results.json
check "results.json written" test -s "$r"
for key in '"neutral_rudder_deg"' '"turning_starboard"' '"turning_port"' \
	'"advance_m"' '"transfer_m"' '"tactical_diameter_m"' '"steady_diameter_m"' \
	'"steady_speed_kn"' '"time_to_heading_s"' '"speed_at_heading_kn"' \
	'"zigzag_10_starboard"' '"zigzag_10_port"' '"zigzag_20_starboard"' \
	'"zigzag_20_port"' '"execute_times_s"' '"first_overshoot_deg"' \
	'"second_overshoot_deg"' '"distance_to_execute_m"' '"pullout_starboard"' \
	'"pullout_port"' '"residual_yaw_rate_rad_s"' '"spiral"' '"stable"' \
	'"loop_width_deg"' '"loop_height_rad_s"' '"crash_stop"' '"head_reach_m"' \
	'"track_reach_m"' '"lateral_deviation_m"' '"time_to_stop_s"' '"stopping"' \
	'"full sea"' '"stopping_envelope"' '"points"' '"x_m"' '"y_m"' \
	'"williamson_starboard"' '"williamson_port"' '"270"' '"360"'; do
	check "results.json has $key" grep -q "$key" "$r"
done
check "results.json has no NaN or inf" sh -c "! grep -qiE '[:[,][[:space:]]*-?(nan|inf)' '$r'"
c=$tmp/a/full-load/turning_starboard.csv
check "a CSV per manoeuvre" test -s "$c"
check "the CSV header names every column with its unit" grep -q '^# columns: t_s time (s)' "$c"
check "the CSV has its column line" grep -q '^t_s,x_m,y_m,heading_deg,u_mps,v_mps,r_rad_s,rudder_deg,rpm,speed_kn,x_bow_m,y_bow_m,x_stern_m,y_stern_m$' "$c"
check "the CSV records the execute times" grep -q '^# execute times (s): 60.000' "$c"
check "stopping from each engine order has a CSV" test -s "$tmp/a/full-load/stopping-half-ahead.csv"

status_is "simulate again" 0 "$bin" simulate samples/abs-vlcc.yaml -o "$tmp/b"
check "same input, same results.json" cmp -s "$tmp/a/results.json" "$tmp/b/results.json"
check "same input, same CSV" cmp -s "$c" "$tmp/b/full-load/turning_starboard.csv"

# a bad file must not touch the outputs of a good run
cp "$r" "$tmp/good.json"
sed 's/^  lpp: 349.8 m/  lpp: -349.8 m/' samples/abs-vlcc.yaml >"$tmp/bad.yaml"
status_is "a bad vessel file exits 65" 65 "$bin" simulate "$tmp/bad.yaml" -o "$tmp/a"
check "the earlier results are intact" cmp -s "$r" "$tmp/good.json"
check "no temporary files are left" sh -c "[ -z \"\$(find '$tmp/a' -name '*.tmp.*')\" ]"

# a write that fails half-way puts back what it had replaced
cp -r "$tmp/a" "$tmp/rb"
echo "# marker" >>"$tmp/rb/full-load/turning_starboard.csv"
rm "$tmp/rb/full-load/pullout_port.csv"
mkdir "$tmp/rb/full-load/pullout_port.csv" # a folder where a file must go
status_is "a write that cannot complete exits 73" 73 "$bin" simulate samples/abs-vlcc.yaml -o "$tmp/rb"
check "the files replaced before the failure are put back" grep -q '^# marker' "$tmp/rb/full-load/turning_starboard.csv"
check "results.json is untouched" cmp -s "$tmp/rb/results.json" "$tmp/good.json"
check "no backup or temporary files are left" sh -c "[ -z \"\$(find '$tmp/rb' -name '*.old.*' -o -name '*.tmp.*')\" ]"

# two engine orders whose names make one file name
sed 's/{ name: slow ahead, /{ name: half-ahead, /' samples/abs-vlcc.yaml >"$tmp/clash.yaml"
status_is "two outputs with one file name are refused" 65 "$bin" simulate "$tmp/clash.yaml" -o "$tmp/clash"
check "the clash is named" grep -q "both be written to .*stopping-half-ahead.csv" "$tmp/err"
check "nothing written for a clash" test ! -e "$tmp/clash/results.json"

# a model that blows up is a solver failure, exit 70, and writes nothing
sed 's/^      Nr: .*/      Nr:        0.9/' samples/abs-vlcc.yaml >"$tmp/div.yaml"
status_is "a diverging model exits 70" 70 "$bin" simulate "$tmp/div.yaml" -o "$tmp/d"
check "the solver failure names a manoeuvre and a time" grep -qE '(turning|zigzag|crash|pullout|spiral|williamson|straight).*(t = |equilibrium)' "$tmp/err"
check "nothing written after a solver failure" test ! -e "$tmp/d/results.json"

# a second loading condition: its own directory, its own speed column
{
	cat samples/abs-vlcc.yaml
	sed -n '/^  - name: full load/,$p' samples/abs-vlcc.yaml |
		sed 's/name: full load/name: ballast/; s/displacement: 355600 t/displacement: 200000 t/;
		     s/test_speed: 15 kn/test_speed: 16 kn/; s/draft_fwd: 19.4 m/draft_fwd: 9.0 m/;
		     s/draft_aft: 19.4 m/draft_aft: 11.5 m/'
} >"$tmp/two.yaml"
status_is "simulate two loading conditions" 0 "$bin" simulate "$tmp/two.yaml" -o "$tmp/two"
check "the ballast condition is in results.json" grep -qE '"name":[[:space:]]*"ballast"' "$tmp/two/results.json"
check "ballast runs at NCR through its own speed column (16 kn at 87 rpm)" \
	sh -c "[ \$(grep -cE '\"test_rpm\":[[:space:]]*87,' '$tmp/two/results.json') -eq 2 ]"
check "the ballast condition has its CSVs" test -s "$tmp/two/ballast/turning_port.csv"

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

# early design (Appendix 1 Tables 2 and 3)
status_is "check the sample" 0 "$bin" check samples/abs-vlcc.yaml
for v in 'STD/L     2.41' 'TD/L       3.21' 'Ad/L       2.99' 'Tr/L       1.53' \
	'V_T        5.79 kn' 'C 7.20 (A4.8)' 'C_L 0.80' 'track reach 13.78 to 18.29 L' \
	'straight-line unstable'; do
	check "check prints $v" grep -qF "$v" "$tmp/out"
done
check "check prints the squat table (ICORELS)" grep -q '^squat (ICORELS, PIANC 1997' "$tmp/out"
check "squat at 2 m UKC and 8 kn is 0.57 m (the formula by hand)" sh -c "grep '^    2.0 m' '$tmp/out' | awk '{print \$5}' | grep -qx 0.57"
check "the heel table: 5 deg gives 2.47 m" grep -q '5 deg 2.47 m' "$tmp/out"
status_is "check --json" 0 "$bin" check samples/abs-vlcc.yaml --json
check "check --json has the eigenvalues" grep -q '"eigenvalues"' "$tmp/out"

# one figure (the rendering foundation)
status_is "plot a turning circle" 0 "$bin" plot samples/abs-vlcc.yaml --manoeuvre turning_starboard --format png,pdf,svg -o "$tmp/plot"
check "plot writes the PNG" sh -c "head -c 4 '$tmp/plot/turning_starboard.png' | grep -q PNG"
check "plot writes the PDF" sh -c "head -c 5 '$tmp/plot/turning_starboard.pdf' | grep -q '%PDF-'"
check "plot writes the SVG" grep -q '<svg' "$tmp/plot/turning_starboard.svg"
if command -v pdftotext >/dev/null 2>&1; then
	check "the PDF's text is selectable" sh -c "pdftotext '$tmp/plot/turning_starboard.pdf' - | grep -q 'Transfer, cables'"
fi
if command -v pdffonts >/dev/null 2>&1; then
	check "the PDF embeds the bundled fonts" sh -c "pdffonts '$tmp/plot/turning_starboard.pdf' | grep -q 'DejaVuSans .*yes'"
fi
SOURCE_DATE_EPOCH=1700000000 "$bin" plot samples/abs-vlcc.yaml --manoeuvre zigzag_10_port --format pdf -o "$tmp/p1" >/dev/null 2>&1
SOURCE_DATE_EPOCH=1700000000 "$bin" plot samples/abs-vlcc.yaml --manoeuvre zigzag_10_port --format pdf -o "$tmp/p2" >/dev/null 2>&1
check "PDFs honour SOURCE_DATE_EPOCH: same input, same bytes" cmp -s "$tmp/p1/zigzag_10_port.pdf" "$tmp/p2/zigzag_10_port.pdf"
check "the PDF's date is the epoch" grep -qa '20231114221320' "$tmp/p1/zigzag_10_port.pdf"
for m in turning_port zigzag_20_starboard pullout_port spiral crash_stop stopping stopping_envelope williamson_port; do
	check "plot $m" "$bin" plot samples/abs-vlcc.yaml --manoeuvre "$m" --format png --dpi 72 -o "$tmp/plots"
done
status_is "plot on A4 portrait" 0 "$bin" plot samples/abs-vlcc.yaml --manoeuvre turning_port --paper A4 --portrait --format pdf -o "$tmp/a4"
if command -v pdfinfo >/dev/null 2>&1; then
	check "the A4 portrait page is 595 x 842 pt" sh -c "pdfinfo '$tmp/a4/turning_port.pdf' | grep -q 'Page size: *595.* x 841.*\\|Page size: *595.* x 842'"
fi
status_is "plot on an unknown paper is a usage error" 64 "$bin" plot samples/abs-vlcc.yaml --manoeuvre spiral --paper B9 -o "$tmp/x"
status_is "plot an unknown manoeuvre is a usage error" 64 "$bin" plot samples/abs-vlcc.yaml --manoeuvre loop -o "$tmp/x"
check "the unknown manoeuvre message lists the known ones" grep -q 'turning_starboard' "$tmp/err"
status_is "plot an unknown format is a usage error" 64 "$bin" plot samples/abs-vlcc.yaml --manoeuvre spiral --format gif -o "$tmp/x"
WHEELHOUSE_FONTS=/nonexistent status_is "missing fonts are a clear error" 70 "$bin" plot samples/abs-vlcc.yaml --manoeuvre spiral -o "$tmp/nofonts"
check "missing fonts are named" grep -q 'WHEELHOUSE_FONTS' "$tmp/err"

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
	# the simulation's straight-line equilibrium (NOTES.md 3: 0.87 deg to
	# starboard for the sample), rounded as the poster prints it
	nr=$(awk -F'\t' '/"neutral_rudder_deg"/ { gsub(/[ ,]/, "", $NF); printf "%.1f", $NF; exit }' "$tmp/a/results.json")
	check "the poster prints the simulation's rudder angle for neutral effect ($nr deg starboard)" sh -c "grep -q '^$nr ° starboard$' '$tmp/poster.txt'"
	check "which is NOTES.md's 0.87 deg, rounded" test "$nr" = 0.9
fi
status_is "poster on A3, portrait, as SVG too" 0 "$bin" poster samples/abs-vlcc.yaml --paper A3 --portrait --format pdf,svg -o "$tmp/pa3"
check "the A3 portrait poster is an SVG too" grep -q '<svg' "$tmp/pa3/poster.svg"
if command -v pdfinfo >/dev/null 2>&1; then
	check "the A3 portrait poster is 842 x 1191 pt" sh -c "pdfinfo '$tmp/pa3/poster.pdf' | grep -q 'Page size: *841.* x 1190'"
fi
status_is "poster --ballast names a condition that is not there" 64 "$bin" poster samples/abs-vlcc.yaml --ballast light -o "$tmp/pnob"
check "the missing ballast condition is named" grep -q 'no condition "light"' "$tmp/err"
check "and nothing is written" test ! -e "$tmp/pnob/poster.pdf"
sed 's/^type_size: 8.5 /type_size: 30 /' templates/poster.yaml >"$tmp/bigtype.yaml"
status_is "a template whose parts cannot hold their type is refused" 65 "$bin" poster samples/abs-vlcc.yaml --template "$tmp/bigtype.yaml" -o "$tmp/pbig"
check "it names the part that does not fit" grep -q 'part 1 (drafts_propulsion.*does not fit its cell' "$tmp/err"
check "and writes nothing" test ! -e "$tmp/pbig/poster.pdf"
status_is "a poster on Letter is drawn" 0 "$bin" poster samples/abs-vlcc.yaml --paper Letter --format pdf -o "$tmp/pletter"
check "with a warning that its text is too small to read" grep -q 'poster: text as small as .* pt, below the 5 pt' "$tmp/err"
status_is "poster on an unknown paper is a usage error" 64 "$bin" poster samples/abs-vlcc.yaml --paper B9 -o "$tmp/x"
sed -e '/^anchors:/,/^$/d' -e '/^shackle_length/d' samples/abs-vlcc.yaml >"$tmp/noanchor.yaml"
status_is "poster of a vessel without anchor data" 0 "$bin" poster "$tmp/noanchor.yaml" --format pdf -o "$tmp/pna"
check "it warns that the anchor data are blank" grep -q 'no anchor data (anchors)' "$tmp/err"
WHEELHOUSE_TEMPLATES=/nonexistent status_is "a missing template folder is a clear error" 65 "$bin" poster samples/abs-vlcc.yaml -o "$tmp/pnt"
check "it names WHEELHOUSE_TEMPLATES" grep -q 'WHEELHOUSE_TEMPLATES' "$tmp/err"

# the main job
status_is "run: simulate, assess, poster" 0 "$bin" run samples/abs-vlcc.yaml -o "$tmp/run"
for f in results.json assessment.txt poster.pdf poster.png full-load/turning_starboard.csv \
	pilot-card-imo.pdf pilot-card-imo.png pilot-card-abs-one-sided.pdf pilot-card-abs-one-sided.png \
	pilot-card-abs-double-sided.pdf pilot-card-abs-double-sided-1.png pilot-card-abs-double-sided-2.png; do
	check "run writes $f" test -s "$tmp/run/$f"
done
check "run prints the notation" grep -q 'MAN' "$tmp/out"
check "run's assessment file is what it printed" cmp -s "$tmp/out" "$tmp/run/assessment.txt"

# pilot cards
status_is "pilot-card: the IMO card, blank" 0 "$bin" pilot-card samples/abs-vlcc.yaml -o "$tmp/card"
check "it writes pilot-card-imo.pdf and .png" sh -c "test -s '$tmp/card/pilot-card-imo.pdf' && test -s '$tmp/card/pilot-card-imo.png'"
if command -v pdfinfo >/dev/null 2>&1; then
	check "the card is A4 portrait" sh -c "pdfinfo '$tmp/card/pilot-card-imo.pdf' | grep -q 'Page size: *595.* x 841'"
	status_is "pilot-card --layout abs-double-sided on Letter" 0 "$bin" pilot-card samples/abs-vlcc.yaml --layout abs-double-sided --paper Letter -o "$tmp/card2"
	check "the double-sided card has two Letter pages" sh -c "pdfinfo '$tmp/card2/pilot-card-abs-double-sided.pdf' | grep -q 'Pages: *2' && pdfinfo '$tmp/card2/pilot-card-abs-double-sided.pdf' | grep -q 'Page size: *612 x 792'"
	check "and a PNG per page" sh -c "test -s '$tmp/card2/pilot-card-abs-double-sided-1.png' && test -s '$tmp/card2/pilot-card-abs-double-sided-2.png'"
fi
if command -v pdftotext >/dev/null 2>&1; then
	check "the blank card prints the fixed data" sh -c "pdftotext '$tmp/card/pilot-card-imo.pdf' - | grep -q 'ABSV1'"
	# the steady turning diameter: both sides of results.json, averaged,
	# over Lpp (349.8 m), as the card prints it
	std=$(awk -F'\t' '/"steady_diameter_m"/ { gsub(/[ ,]/, "", $NF); s += $NF; n++ } END { printf "%.2f", s / n / 349.8 }' "$tmp/a/results.json")
	check "the blank card prints the simulated steady turning diameter ($std L)" sh -c "pdftotext '$tmp/card/pilot-card-imo.pdf' - | grep -q '^$std$'"
	status_is "pilot-card filled from options" 0 "$bin" pilot-card samples/abs-vlcc.yaml --layout abs-one-sided --draft-fwd 12.1 --draft-aft 13.0 --agent "Example Agency" --gyro-error 0.5 -o "$tmp/cardf"
	check "the filled card prints the drafts" sh -c "pdftotext '$tmp/cardf/pilot-card-abs-one-sided.pdf' - | grep -q '^13.00$'"
	check "and the agent" sh -c "pdftotext '$tmp/cardf/pilot-card-abs-one-sided.pdf' - | grep -q 'Example Agency'"
	printf 'draft_fwd: 18.2 m\ndraft_aft: 19.0 m\nproblems: radar 2 down\n' >"$tmp/now.yaml"
	status_is "pilot-card --condition NOW.yaml, an option over the file" 0 "$bin" pilot-card samples/abs-vlcc.yaml --condition "$tmp/now.yaml" --draft-aft 18.8 -o "$tmp/cardc"
	check "the option wins over the file" sh -c "pdftotext '$tmp/cardc/pilot-card-imo.pdf' - | grep -q '^18.80$'"
	check "the file's defect is printed" sh -c "pdftotext '$tmp/cardc/pilot-card-imo.pdf' - | grep -q 'radar 2 down'"
fi
printf 'draft_fwd: 25 m\n' >"$tmp/now25.yaml"
status_is "an option corrects a value of the condition file" 0 "$bin" pilot-card samples/abs-vlcc.yaml --condition "$tmp/now25.yaml" --draft-fwd 19 --format pdf -o "$tmp/cardo"
status_is "the file's value alone is refused, with its line" 65 "$bin" pilot-card samples/abs-vlcc.yaml --condition "$tmp/now25.yaml" -o "$tmp/cardo2"
check "the message names the file's line" grep -q "now25.yaml:1:12: draft_fwd must be" "$tmp/err"
status_is "an over-long text option is refused" 64 "$bin" pilot-card samples/abs-vlcc.yaml --date "$(printf '%040d' 0)" -o "$tmp/cardo3"
status_is "an SVG per page of the double-sided card" 0 "$bin" pilot-card samples/abs-vlcc.yaml --layout abs-double-sided --format svg -o "$tmp/cardsvg"
check "page 1 and page 2" sh -c "grep -q '<svg' '$tmp/cardsvg/pilot-card-abs-double-sided-1.svg' && grep -q '<svg' '$tmp/cardsvg/pilot-card-abs-double-sided-2.svg'"
status_is "an out-of-range draft option is refused" 65 "$bin" pilot-card samples/abs-vlcc.yaml --draft-fwd 30 -o "$tmp/cardx"
check "the message says the range" grep -q -- '--draft-fwd must be > 0 and <= 21.34 m' "$tmp/err"
check "and nothing is written" test ! -e "$tmp/cardx"
status_is "a draft option with the wrong unit is a usage error" 64 "$bin" pilot-card samples/abs-vlcc.yaml --draft-fwd 12kn -o "$tmp/cardx"
status_is "an unknown layout is a usage error" 64 "$bin" pilot-card samples/abs-vlcc.yaml --layout fancy -o "$tmp/cardx"
status_is "a missing condition file" 66 "$bin" pilot-card samples/abs-vlcc.yaml --condition "$tmp/none.yaml" -o "$tmp/cardx"
sed 's/  name: ABS SAMPLE VLCC  /  name: "远洋之星"  /' samples/abs-vlcc.yaml >"$tmp/zh.yaml"
status_is "a Chinese ship name" 0 "$bin" pilot-card "$tmp/zh.yaml" --format pdf -o "$tmp/cardzh"
check "prints with no missing-glyph warning" sh -c "! grep -q 'no glyph' '$tmp/err'"
if command -v pdffonts >/dev/null 2>&1; then
	check "and embeds the CJK face" sh -c "pdffonts '$tmp/cardzh/pilot-card-imo.pdf' | grep -q DroidSansFallback"
fi
WHEELHOUSE_CJK_FONTS=/nonexistent status_is "without a CJK face the card is still drawn" 0 "$bin" pilot-card "$tmp/zh.yaml" --format pdf -o "$tmp/cardzh2"
check "with a clear warning" grep -q 'no glyph in the bundled fonts (no CJK face: install the Debian package fonts-droid-fallback)' "$tmp/err"

# the poster from the files of an earlier run
if command -v pdftotext >/dev/null 2>&1; then
	status_is "poster -r reuses the results of run" 0 "$bin" poster samples/abs-vlcc.yaml -r "$tmp/run/results.json" --format pdf -o "$tmp/preuse"
	check "and prints the same as a fresh simulation" sh -c "pdftotext '$tmp/preuse/poster.pdf' - | cmp -s - '$tmp/poster.txt'"
fi
status_is "poster -r with no such file" 66 "$bin" poster samples/abs-vlcc.yaml -r "$tmp/none/results.json" -o "$tmp/pr2"
mkdir -p "$tmp/other"
sed 's/"full load"/"light ship"/' "$tmp/run/results.json" >"$tmp/other/results.json"
status_is "poster -r with the results of another file" 65 "$bin" poster samples/abs-vlcc.yaml -r "$tmp/other/results.json" -o "$tmp/pr3"
check "names the condition it lacks" grep -q 'no condition "full load" in it' "$tmp/err"

status_is "bench runs" 0 "$bin" bench samples/abs-vlcc.yaml
check "bench reports steps per manoeuvre" grep -q 'turning_starboard' "$tmp/out"

echo "cli: $((n - bad)) passed, $bad failed"
[ "$bad" -eq 0 ]
