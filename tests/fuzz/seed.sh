#!/bin/sh
# seed.sh - the raw seeds of a fuzz target, written into a folder: the
# files the project already has of that kind, and each bad-input fixture
# applied to its base (tests/edit.awk).  tests/fuzz/run.sh adds them to the
# working corpus before each run; `make fuzz-merge` keeps, of them and of
# what fuzzing found, the few that cover the most, in tests/fuzz/corpus/.
#
# Usage: sh tests/fuzz/seed.sh TARGET OUTDIR [WHEELHOUSE_BINARY]
#
# results and csv need a simulation: the sample's, made with the binary
# given (default build/wheelhouse) into $FUZZ_SIM (build/fuzz/sim) once and
# kept; the CSVs are cut to about 100 rows (every k-th) so that a seed stays small.
set -u
if [ $# -lt 2 ]; then
	echo "usage: sh tests/fuzz/seed.sh TARGET OUTDIR [WHEELHOUSE_BINARY]" >&2
	exit 64
fi
target=$1
out=$2
bin=${3:-build/wheelhouse}
mkdir -p "$out" || exit 73

copy() { # files...
	for f in "$@"; do
		[ -f "$f" ] && cp "$f" "$out/seed-$(basename "$f")"
	done
}
fixtures() { # folder of NN-name.edit
	for e in "$1"/[0-9]*.edit; do
		[ -e "$e" ] || continue
		awk -f tests/edit.awk "$e" >"$out/seed-$(basename "$1")-$(basename "$e" .edit)" 2>/dev/null ||
			rm -f "$out/seed-$(basename "$1")-$(basename "$e" .edit)"
	done
}
simulated() { # the sample's results, simulated once
	sim=${FUZZ_SIM:-build/fuzz/sim}
	if [ ! -s "$sim/results.json" ]; then
		if [ ! -x "$bin" ]; then
			echo "seed.sh: $target: no $bin to simulate the sample with; committed corpus only" >&2
			return 1
		fi
		"$bin" simulate samples/abs-vlcc.yaml -o "$sim" -q >/dev/null 2>&1 ||
			{ echo "seed.sh: simulating the sample failed" >&2; return 1; }
	fi
}

case $target in
vessel)
	copy samples/abs-vlcc.yaml tests/ships/product-tanker.yaml
	fixtures tests/bad ;;
form)
	copy samples/abs-vlcc-form.yaml
	fixtures tests/bad-form ;;
now)
	copy samples/abs-vlcc-now.yaml tests/ships/product-tanker-now.yaml
	fixtures tests/bad-now ;;
template)
	copy templates/*.yaml
	fixtures tests/bad-template ;;
results)
	simulated && cp "$sim/results.json" "$out/seed-results.json" ;;
csv)
	if simulated; then
		for f in "$sim"/*/*.csv; do
			rows=$(grep -vc '^#' "$f")
			awk -v k=$(((rows + 99) / 100)) '/^#/ || ++n == 1 || n % k == 2 % k' \
				"$f" >"$out/seed-$(basename "$f")"
		done
	fi ;;
nmea)
	# the sample recording in pieces of a few minutes
	for k in 1 2 3 4; do
		sed -n "$((k * 7000)),$((k * 7000 + 1500))p" samples/abs-vlcc-trial.nmea \
			>"$out/seed-trial-$k.nmea"
	done ;;
trialmap)
	copy samples/abs-vlcc-trial.yaml
	printf 'format: nmea\nantennas:\n  - {talker: GP, x: 150 m}\n  - {talker: GN, x: -150 m}\n' \
		>"$out/seed-map-two.yaml"
	printf 'format: csv\ndelimiter: ";"\ncolumns:\n  time: {column: t, unit: s}\n  lat: {column: la, unit: deg}\n  lon: {column: lo, unit: deg}\n  heading: {column: h, unit: deg}\n  rudder: {column: r, unit: deg, positive: port}\n' \
		>"$out/seed-map-csv.yaml" ;;
quantity)
	# the first byte picks the dimension (fuzz_quantity.c's table)
	i=0
	while IFS='|' read -r k text; do
		i=$((i + 1))
		# shellcheck disable=SC2059
		printf "\\$k%s" "$text" >"$out/seed-$i"
	done <<'END'
000|0.8
001|3.5
001|976 m
002|320 m
002|1.2 cable
002|3 nmi
002|1050 ft
002|12 mm
003|m2
003|45.5 m^2
003|45.5 m²
004|15 kn
004|7.7 m/s
004|-3.5
005|35 deg
005|35°
005|0.61 rad
006|2.3 deg/s
006|2.3 °/s
006|140 deg/min
006|0.04 rad/s
007|28 s
007|1.5 min
007|2 h
010|355600 t
010|3e8 kg
011|76 rpm
012|27160 kW
012|27.16 MW
012|1e7 W
002|15 knots
004|15 m
005|1,5 deg
002|nan
002|-inf m
002|0x1p3 m
END
	;;
*)
	echo "seed.sh: no target '$target'" >&2
	exit 64 ;;
esac
