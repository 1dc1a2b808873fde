#!/bin/sh
# t0400-plot.sh - plot: one figure per manoeuvre in PNG, PDF and SVG, paper
# sizes, reproducible PDFs, usage errors, missing fonts.
# usage: sh tests/t/t0400-plot.sh path/to/wheelhouse (from the top of the repository)
. "$(dirname "$0")/lib.sh"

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

# several figures at once, only what they draw simulated, or -r
status_is "plot two figures in one call" 0 "$bin" plot samples/abs-vlcc.yaml --manoeuvre turning_port \
	--manoeuvre stopping --format png --dpi 72 -o "$tmp/two"
check "both written" sh -c "test -s '$tmp/two/turning_port.png' && test -s '$tmp/two/stopping.png'"
check "plot lists what it wrote" grep -qx "$tmp/two/stopping.png" "$tmp/out"
status_is "simulate for plot -r" 0 "$bin" simulate samples/abs-vlcc.yaml -q -o "$tmp/res"
status_is "plot -r draws from the results" 0 "$bin" plot samples/abs-vlcc.yaml -r "$tmp/res/results.json" \
	--manoeuvre crash_stop --format svg -o "$tmp/pr"
check "plot -r writes the figure" test -s "$tmp/pr/crash_stop.svg"
# -r reads the CSVs of what it draws only: a spoilt spiral does not stop a
# turning circle, which comes out as from the intact results
status_is "plot -r turning_starboard" 0 env SOURCE_DATE_EPOCH=1700000000 "$bin" plot \
	samples/abs-vlcc.yaml -r "$tmp/res/results.json" \
	--manoeuvre turning_starboard --format png,pdf -q -o "$tmp/pr1"
cp -r "$tmp/res" "$tmp/spoilt"
printf 'not a number\n' >>"$tmp/spoilt/full-load/spiral_port.csv"
status_is "plot -r with another run's CSV spoilt" 0 env SOURCE_DATE_EPOCH=1700000000 "$bin" plot \
	samples/abs-vlcc.yaml \
	-r "$tmp/spoilt/results.json" --manoeuvre turning_starboard --format png,pdf -q -o "$tmp/pr2"
check "draws the same figure, byte for byte" diff -r "$tmp/pr1" "$tmp/pr2"
status_is "plot -r of the spoilt run itself fails" 65 "$bin" plot samples/abs-vlcc.yaml \
	-r "$tmp/spoilt/results.json" --manoeuvre spiral --format png -q -o "$tmp/pr3"
check "and names the file" grep -q "spiral_port.csv" "$tmp/err"
t_done
