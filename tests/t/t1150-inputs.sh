#!/bin/sh
# t1150-inputs.sh - every input read as strictly, and as once, as the
# vessel file: unreadable inputs (a directory) exit 66 for every kind; a
# FIFO works for each (opened once); the YAML limits refuse a huge file at
# once; results.json read back strictly (trailing garbage, NUL bytes,
# invalid UTF-8, line:col of a syntax error); SOURCE_DATE_EPOCH out of
# range; --paper and --dpi refused up front when the raster is too large
# or the paper too small for the layout.
# usage: sh tests/t/t1150-inputs.sh path/to/wheelhouse (from the top of the repository)
. "$(dirname "$0")/lib.sh"
TIMEOUT=""
command -v timeout >/dev/null 2>&1 && TIMEOUT="timeout 60"

# one simulation, read back (-r) wherever a check needs results
status_is "simulate the sample, to read it back" 0 "$bin" simulate samples/abs-vlcc.yaml -o "$tmp/sim" -q
r=$tmp/sim/results.json

# ---- an unreadable input (a directory) is a missing input: 66 ----------
mkdir "$tmp/dir"
status_is "simulate: the vessel file is a directory" 66 "$bin" simulate "$tmp/dir" -o "$tmp/o"
check "the message says why" grep -qxF "wheelhouse: cannot read '$tmp/dir': Is a directory" "$tmp/err"
status_is "assess --form: the form is a directory" 66 "$bin" assess --form "$tmp/dir"
status_is "pilot-card --condition: the condition file is a directory" 66 "$bin" pilot-card samples/abs-vlcc.yaml --condition "$tmp/dir" -o "$tmp/o"
status_is "poster --template: a missing template" 66 "$bin" poster samples/abs-vlcc.yaml --template "$tmp/none.yaml" -o "$tmp/o"
check "the message names it" grep -qxF "wheelhouse: cannot read '$tmp/none.yaml': No such file or directory" "$tmp/err"
status_is "pilot-card --template: a template that is a directory" 66 "$bin" pilot-card samples/abs-vlcc.yaml --template "$tmp/dir" -o "$tmp/o"
status_is "assess -r: results.json is a directory" 66 "$bin" assess samples/abs-vlcc.yaml -r "$tmp/dir"
check "and nothing was written" test ! -e "$tmp/o"

# ---- every input opened once: a FIFO works ------------------------------
if command -v mkfifo >/dev/null 2>&1; then
	mkfifo "$tmp/now.fifo" "$tmp/ship.fifo" "$tmp/form.fifo" "$tmp/tpl.fifo"
	cat samples/abs-vlcc-now.yaml >"$tmp/now.fifo" &
	status_is "pilot-card --condition FIFO" 0 $TIMEOUT "$bin" pilot-card samples/abs-vlcc.yaml -r "$r" --condition "$tmp/now.fifo" --format pdf -o "$tmp/fifo1"
	check "the card was written" test -s "$tmp/fifo1/pilot-card-imo.pdf"
	cat samples/abs-vlcc.yaml >"$tmp/ship.fifo" &
	status_is "check FIFO (the vessel file)" 0 $TIMEOUT "$bin" check "$tmp/ship.fifo"
	cat samples/abs-vlcc-form.yaml >"$tmp/form.fifo" &
	status_is "assess --form FIFO" 0 $TIMEOUT "$bin" assess --form "$tmp/form.fifo"
	cat templates/pilot-card-imo.yaml >"$tmp/tpl.fifo" &
	status_is "pilot-card --template FIFO" 0 $TIMEOUT "$bin" pilot-card samples/abs-vlcc.yaml -r "$r" --template "$tmp/tpl.fifo" --format pdf -o "$tmp/fifo2"
	wait
fi

# ---- the YAML limits: a 2 MB vessel file of 100,000 keys ---------------
awk '{ print } /^    coefficients:$/ && !done { for (i = 0; i < 100000; i++) printf "      Xk%06d: 0.0\n", i; done = 1 }' \
	samples/abs-vlcc.yaml >"$tmp/keys.yaml"
check "the generated file is over 2 MB" sh -c "[ \$(wc -c <'$tmp/keys.yaml') -gt 2000000 ]"
t0=$(date +%s%N)
status_is "100,000 coefficients are refused" 65 "$bin" simulate "$tmp/keys.yaml" -o "$tmp/o"
t1=$(date +%s%N)
line=$(grep -n '^    coefficients:$' samples/abs-vlcc.yaml | head -n 1 | cut -d: -f1)
check "at the key beyond the limit, naming it" grep -qxF "wheelhouse: $tmp/keys.yaml:$((line + 1001)):7: a mapping may hold at most 1000 keys (the one from line $((line + 1)) holds more)" "$tmp/err"
check "in well under a second ($(((t1 - t0) / 1000000)) ms)" test $(((t1 - t0) / 1000000)) -lt 1000
head -c 5000000 /dev/zero | tr '\0' '#' >"$tmp/huge.yaml"
status_is "a 5 MB vessel file is refused" 65 "$bin" simulate "$tmp/huge.yaml" -o "$tmp/o"
check "naming the limit" grep -qxF "wheelhouse: $tmp/huge.yaml: larger than 4 MiB, the most wheelhouse reads from a file of its kind" "$tmp/err"

# ---- SOURCE_DATE_EPOCH: refused (64) unless 0 to 9999-12-31T23:59:59Z --
for e in -1 abc 12x 0x10 1e9 " 5" 253402300800 99999999999999999999; do
	SOURCE_DATE_EPOCH=$e status_is "SOURCE_DATE_EPOCH='$e' is refused" 64 "$bin" plot samples/abs-vlcc.yaml --manoeuvre turning_starboard --format pdf -o "$tmp/sde"
done
check "naming the range and the value" grep -qxF "wheelhouse: plot: SOURCE_DATE_EPOCH must be a whole number of seconds from 0 to 253402300799 (9999-12-31T23:59:59Z, the last date a PDF can hold) (got '99999999999999999999')" "$tmp/err"
check "and nothing is written" test ! -e "$tmp/sde"
SOURCE_DATE_EPOCH=253402300799 status_is "the last second a PDF can date is taken" 0 "$bin" plot samples/abs-vlcc.yaml --manoeuvre turning_starboard --format pdf -o "$tmp/sde1" -q
SOURCE_DATE_EPOCH=253402300799 status_is "twice" 0 "$bin" plot samples/abs-vlcc.yaml --manoeuvre turning_starboard --format pdf -o "$tmp/sde2" -q
check "the same bytes both times" cmp -s "$tmp/sde1/turning_starboard.pdf" "$tmp/sde2/turning_starboard.pdf"
check "dated 9999-12-31 23:59:59 UTC" grep -aq "/CreationDate (99991231235959Z)" "$tmp/sde1/turning_starboard.pdf"
SOURCE_DATE_EPOCH=abc status_is "a command that draws nothing does not care" 0 "$bin" check samples/abs-vlcc.yaml

# ---- results.json read back strictly ------------------------------------
status_is "the results read back as written" 0 "$bin" assess samples/abs-vlcc.yaml -r "$r"
lines=$(wc -l <"$r")
# bad_results NAME COMMAND...: a copy of the set in $tmp/NAME whose
# results.json the command (run in that folder) breaks
bad_results() {
	rm -rf "$tmp/$1"
	cp -r "$tmp/sim" "$tmp/$1"
	into=$tmp/$1
	shift
	(cd "$into" && "$@")
}
bad_results trail sh -c 'echo "garbage" >>results.json'
status_is "trailing garbage is refused" 65 "$bin" assess samples/abs-vlcc.yaml -r "$tmp/trail/results.json"
check "at its line and column" grep -qxF "wheelhouse: $tmp/trail/results.json:$((lines + 1)):1: text after the end of the JSON document" "$tmp/err"
bad_results ws sh -c 'printf "\n \t\n" >>results.json'
status_is "trailing white space is not" 0 "$bin" assess samples/abs-vlcc.yaml -r "$tmp/ws/results.json"
bad_results two sh -c 'echo "{}" >>results.json'
status_is "a second JSON value is refused" 65 "$bin" assess samples/abs-vlcc.yaml -r "$tmp/two/results.json"
# line 5 is '<TAB><TAB>"name":<TAB>"ABS SAMPLE VLCC",': the name's first
# letter is at column 12, its fifth (after "ABS ") at 16
check "line 5 holds the vessel's name" sh -c "sed -n 5p '$r' | grep -q '\"name\":.\"ABS SAMPLE VLCC\"'"
bad_results nul sh -c 'sed "5s/ABS SAMPLE/ABS @SAMPLE/" results.json | tr "@" "\000" >r && mv r results.json'
status_is "a NUL byte is refused" 65 "$bin" assess samples/abs-vlcc.yaml -r "$tmp/nul/results.json"
check "at its line and column" grep -qxF "wheelhouse: $tmp/nul/results.json:5:16: a NUL byte: results.json is text" "$tmp/err"
bad_results utf8 sh -c 'sed "5s/ABS SAMPLE/ABS \xff SAMPLE/" results.json >r && mv r results.json'
status_is "invalid UTF-8 is refused" 65 "$bin" assess samples/abs-vlcc.yaml -r "$tmp/utf8/results.json"
check "at its line and column" grep -qxF "wheelhouse: $tmp/utf8/results.json:5:16: not valid UTF-8 (byte 0xFF): results.json is UTF-8 text" "$tmp/err"
bad_results surrogate sh -c 'sed "5s/ABS SAMPLE/ABS \xed\xa0\x80 SAMPLE/" results.json >r && mv r results.json'
status_is "an encoded surrogate is refused" 65 "$bin" assess samples/abs-vlcc.yaml -r "$tmp/surrogate/results.json"
printf '5s/VLCC"/VLCC \303\251 \\\\"1e999\\\\""/\n' >"$tmp/uni.sed"
bad_results uni sed -i -f "$tmp/uni.sed" results.json
check "an escaped quote and a number in a string are text" grep -q 'VLCC é \\"1e999\\"' "$tmp/uni/results.json"
status_is "and are read" 0 "$bin" assess samples/abs-vlcc.yaml -r "$tmp/uni/results.json"
al=$(grep -n '"advance_m"' "$r" | head -n 1 | cut -d: -f1)
# (lib.sh keeps its counts in n and bad, and status_is uses want)
for x in 1e999 -1e400 +936.22 0936.22 936. .5 0x3A8 NaN Infinity; do
	bad_results num sed -i "${al}s/\"advance_m\":.[-0-9.]*/\"advance_m\":\t$x/" results.json
	status_is "advance $x is refused" 65 "$bin" assess samples/abs-vlcc.yaml -r "$tmp/num/results.json"
	at=19
	case $x in
	1e999 | -1e400) msg="a number must be finite (got '$x', beyond the range of a double)" ;;
	NaN | Infinity) msg="not a JSON file: a syntax error here" ;;
	0x3A8) msg="not a JSON file: a syntax error here" at=20 ;; # "0", then x
	*) msg="a number must be written as JSON writes it (got '$x')" ;;
	esac
	check "at line $al, column $at: $msg" grep -qxF "wheelhouse: $tmp/num/results.json:$al:$at: $msg" "$tmp/err"
done
bad_results dup sed -i "${al}s/\"advance_m\":/\"advance_m\": 1, \"advance_m\":/" results.json
status_is "a repeated key is refused" 65 "$bin" assess samples/abs-vlcc.yaml -r "$tmp/dup/results.json"
check "naming its object" grep -qxF "wheelhouse: $tmp/dup/results.json: duplicate key 'advance_m' in conditions[0].manoeuvres.turning_starboard" "$tmp/err"
bad_results comma sed -i "${al}s/,\$//" results.json
status_is "a missing comma is refused" 65 "$bin" assess samples/abs-vlcc.yaml -r "$tmp/comma/results.json"
check "at line:col, not a byte offset" grep -qxF "wheelhouse: $tmp/comma/results.json:$((al + 1)):6: not a JSON file: a syntax error here" "$tmp/err"
# the CSVs beside it: a value strtod takes, but the writer never writes
csv=$tmp/sim/full-load/turning_starboard.csv
check "the time history has its header on line 7" sh -c "sed -n 7p '$csv' | grep -q '^t_s,x_m,'"
bad_results csvnan sed -i '8s/^\([^,]*\),[^,]*,/\1,nan,/' full-load/turning_starboard.csv
status_is "poster -r: nan in a time history is refused" 65 "$bin" poster samples/abs-vlcc.yaml -r "$tmp/csvnan/results.json" -o "$tmp/pn"
check "at its line and column" grep -qF "wheelhouse: $tmp/csvnan/full-load/turning_starboard.csv:8:7: x_m must be a decimal number such as -12.5 (got 'nan')" "$tmp/err"
check "and nothing is written" test ! -e "$tmp/pn"
bad_results csvhex sed -i '8s/^\([^,]*\),[^,]*,/\1,0x1p3,/' full-load/turning_starboard.csv
status_is "poster -r: a hex float in a time history is refused" 65 "$bin" poster samples/abs-vlcc.yaml -r "$tmp/csvhex/results.json" -o "$tmp/pn"
bad_results csvbig sed -i '8s/^\([^,]*\),[^,]*,/\1,1e308,/' full-load/turning_starboard.csv
status_is "poster -r: 1e308 in a time history is refused" 65 "$bin" poster samples/abs-vlcc.yaml -r "$tmp/csvbig/results.json" -o "$tmp/pn"

# ---- --paper and --dpi: refused up front (64), before any simulation ----
t0=$(date +%s%N)
status_is "poster --paper 4999x4999mm --dpi 600 is refused" 64 "$bin" poster samples/abs-vlcc.yaml --paper 4999x4999mm --dpi 600 -o "$tmp/pp"
t1=$(date +%s%N)
check "naming paper, dpi and the limit" grep -qxF "wheelhouse: poster: --paper 4999x4999mm at --dpi 600 makes a PNG of 118087 x 118087 pixels (13945 megapixels); a PNG may be at most 32767 pixels a side and 268 megapixels (a 1024 MiB image): lower --dpi, or leave png out of --format" "$tmp/err"
check "at once ($(((t1 - t0) / 1000000)) ms), not after 37 s and 3.4 GB" test $(((t1 - t0) / 1000000)) -lt 1000
check "writing nothing" test ! -e "$tmp/pp"
# 600 dpi: A1 is 19867 x 14032 px (279 Mpx, over 2^28); A2 9921 x 14032 (139 Mpx)
status_is "run --paper A1 --dpi 600 is refused (279 megapixels)" 64 "$bin" run samples/abs-vlcc.yaml --paper A1 --dpi 600 -o "$tmp/pp"
check "run has no --format to suggest" grep -q "(a 1024 MiB image): lower --dpi\$" "$tmp/err"
status_is "poster --paper A1 --dpi 600 as PDF alone is taken" 0 "$bin" poster samples/abs-vlcc.yaml --paper A1 --dpi 600 --format pdf -q -r "$r" -o "$tmp/pa1"
# the smallest paper: the type (12 pt on the poster's A2, 7.5 pt on the
# IMO card's A4, 8 pt on a figure's A5) kept at 4 pt or more, each side
# at least 4/type of the document's own paper
status_is "poster --paper 1x1mm is refused" 64 "$bin" poster samples/abs-vlcc.yaml --paper 1x1mm -o "$tmp/pp"
check "saying why and the smallest it takes" grep -qxF "wheelhouse: poster: --paper 1x1mm is too small: its type of 12 pt would print at 0.024 pt, below 4 pt; the paper must be at least 140 x 198 mm" "$tmp/err"
status_is "poster --paper A5 is taken" 0 "$bin" poster samples/abs-vlcc.yaml --paper A5 --format pdf -q -r "$r" -o "$tmp/pa5"
status_is "pilot-card --paper 1x1mm is refused" 64 "$bin" pilot-card samples/abs-vlcc.yaml --paper 1x1mm -o "$tmp/pp"
check "with the card's own minimum" grep -qxF "wheelhouse: pilot-card: --paper 1x1mm is too small: its type of 7.5 pt would print at 0.03 pt, below 4 pt; the paper must be at least 112 x 159 mm" "$tmp/err"
status_is "plot --paper 73x105mm is refused" 64 "$bin" plot samples/abs-vlcc.yaml --manoeuvre turning_starboard --paper 73x105mm -o "$tmp/pp"
check "a figure takes A7 (74 x 105 mm) at the least" grep -qxF "wheelhouse: plot: --paper 73x105mm is too small: its type of 8 pt would print at 3.97 pt, below 4 pt; the paper must be at least 74 x 105 mm" "$tmp/err"
status_is "plot --paper 74x105mm is taken" 0 "$bin" plot samples/abs-vlcc.yaml --manoeuvre turning_starboard --paper 74x105mm --format pdf -q -r "$r" -o "$tmp/pa7"
for p in 210x297 0x10x297mm 1e2x297mm 210x297mmm -210x297mm; do
	status_is "--paper $p is not a paper" 64 "$bin" plot samples/abs-vlcc.yaml --manoeuvre turning_starboard --paper "$p" -o "$tmp/pp"
done
check "and nothing was written" test ! -e "$tmp/pp"

t_done
