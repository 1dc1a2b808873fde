#!/bin/sh
# t0210-figures.sh - figures no manoeuvre measures are refused, where they
# are read back (-r: exit 65, the file, the field and the rule) and where
# they are simulated (exit 70); a run that cannot advance fails fast with
# its likely cause; a rudder beyond the model's range is simulated at it.
# docs/model.md sections 10, 11 ("Bounds") and 15 ("Sanity of the figures").
# usage: sh tests/t/t0210-figures.sh path/to/wheelhouse (from the top of the repository)
. "$(dirname "$0")/lib.sh"

status_is "simulate the sample" 0 "$bin" simulate samples/abs-vlcc.yaml -o "$tmp/a"
r=$tmp/a/results.json

# $2 with the first value of key $1 replaced by $3, into $4
tamper() {
	awk -v key="\"$1\":" -v val="$3" '
		!done && index($0, key) { sub(/:[^,]*/, ": " val); done = 1 }
		{ print }' "$2" >"$4"
}

# issue 12 defect 4: a tactical diameter and an advance of -1 m were rated 5
tamper tactical_diameter_m "$r" -1 "$tmp/a/td1.json"
tamper advance_m "$tmp/a/td1.json" -1 "$tmp/a/bad.json"
check "the tampered file differs from the real one" sh -c "! cmp -s '$r' '$tmp/a/bad.json'"
why="a turn's advance, transfer and diameters are distances ahead of the execute and toward the side it turns to"
status_is "assess -r refuses a negative tactical diameter" 65 \
	"$bin" assess samples/abs-vlcc.yaml -r "$tmp/a/bad.json"
check "it names the file, the field and the rule" grep -qxF \
	"wheelhouse: $tmp/a/bad.json: condition \"full load\": manoeuvres.turning_starboard.tactical_diameter_m must be > 0 (got -1): $why" "$tmp/err"
check "and the advance too" grep -qxF \
	"wheelhouse: $tmp/a/bad.json: condition \"full load\": manoeuvres.turning_starboard.advance_m must be > 0 (got -1): $why" "$tmp/err"
check "no rating is printed" sh -c "! grep -q 'Rtd' '$tmp/out'"
status_is "poster -r refuses it" 65 "$bin" poster samples/abs-vlcc.yaml -r "$tmp/a/bad.json" -o "$tmp/p"
check "poster -r writes nothing" test ! -e "$tmp/p"
status_is "pilot-card -r refuses it" 65 "$bin" pilot-card samples/abs-vlcc.yaml -r "$tmp/a/bad.json" -o "$tmp/c"
check "pilot-card -r writes nothing" test ! -e "$tmp/c"

tamper first_overshoot_deg "$r" -2.5 "$tmp/a/os.json"
status_is "assess -r refuses a negative overshoot" 65 \
	"$bin" assess samples/abs-vlcc.yaml -r "$tmp/a/os.json"
check "it names the overshoot" grep -qF \
	"manoeuvres.zigzag_10_starboard.first_overshoot_deg must be >= 0 (got -2.5)" "$tmp/err"
tamper peak_yaw_rate_rad_s "$r" -0.005 "$tmp/a/peak.json"
status_is "assess -r refuses a starboard turn turning to port" 65 \
	"$bin" assess samples/abs-vlcc.yaml -r "$tmp/a/peak.json"
check "it says which way a starboard turn turns" grep -qF \
	"manoeuvres.turning_starboard.peak_yaw_rate_rad_s must be > 0 (got -0.005): a turn with the rudder to starboard turns to starboard" "$tmp/err"

# issue 12 defect 4: max_angle 90 deg turned "turning_starboard" to port
sed 's/^  max_angle: 35 deg/  max_angle: 90 deg/' samples/abs-vlcc.yaml >"$tmp/r90.yaml"
check "the sample's max_angle line is there to edit" grep -q '^  max_angle: 90 deg' "$tmp/r90.yaml"
status_is "a 90 deg rudder simulates" 0 "$bin" simulate "$tmp/r90.yaml" -o "$tmp/b"
check "with a warning that it is simulated at 35 deg" grep -qF \
	"r90.yaml:42:14: warning: rudder.max_angle 90 deg is beyond the 35 deg the simulation's models hold for: the simulation puts the rudder hard over at 35 deg, the documents print 90 deg" "$tmp/err"
grep '"tactical_diameter_m"\|"advance_m"' "$r" >"$tmp/td35"
grep '"tactical_diameter_m"\|"advance_m"' "$tmp/b/results.json" >"$tmp/td90"
check "its turns are the 35 deg sample's" cmp -s "$tmp/td35" "$tmp/td90"

# a rudder too small for the propeller's bias turns the ship the other way
sed 's/^  max_angle: 35 deg/  max_angle: 0.5 deg/' samples/abs-vlcc.yaml >"$tmp/r05.yaml"
status_is "a starboard turn to port fails the simulation" 70 "$bin" simulate "$tmp/r05.yaml" -o "$tmp/c5"
check "it says the ship turned the other way" grep -qF \
	"wheelhouse: turning_starboard: condition \"full load\": the ship turned to port: its rudder was put to starboard" "$tmp/err"
check "and writes nothing" test ! -e "$tmp/c5"

# issue 12 defect 3: without the second thrust-resistance set the 20/20
# zig-zag chattered at eta = 2.032 for 100 s; now it fails at once
sed '/# set 2$/d' samples/abs-vlcc.yaml >"$tmp/noset2.yaml"
check "the sample's set 2 line is there to delete" sh -c "! grep -q '# set 2\$' '$tmp/noset2.yaml' && grep -q '# set 2\$' samples/abs-vlcc.yaml"
status_is "a jump between thrust sets fails in time" 70 timeout 60 "$bin" simulate "$tmp/noset2.yaml" -o "$tmp/d"
check "it names the run, the stall and the boundary" grep -qE \
	'^wheelhouse: zigzag_20_starboard: condition "full load": the integration stalled at t = [0-9.]+ s: 1000 steps advanced t by [0-9.e-]+ s, less than 0.1 L / U = 4.5 s; likely a discontinuous force: eta = u_c / u = 2.032 is where thrust-resistance sets 1 and 2 jump by 0.00299 \(make them meet at eta = 2.032\)$' "$tmp/err"
check "and writes nothing" test ! -e "$tmp/d"

t_done
