#!/bin/sh
# t0100-simulate.sh - simulate: its usage errors, the files it writes,
# determinism, atomic replacement, refused and failing inputs, and two
# loading conditions.
# usage: sh tests/t/t0100-simulate.sh path/to/wheelhouse (from the top of the repository)
. "$(dirname "$0")/lib.sh"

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
check "nothing is left beside the folder" sh -c "[ -z \"\$(ls -A '$tmp' | grep '^\.a\.wh-')\" ]"
check "simulate lists what it wrote in the folder's manifest" grep -qx 'results	full-load/turning_starboard.csv' "$tmp/a/.wheelhouse-set"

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
two_conditions "$tmp/two.yaml"
status_is "simulate two loading conditions" 0 "$bin" simulate "$tmp/two.yaml" -o "$tmp/two"
check "the ballast condition is in results.json" grep -qE '"name":[[:space:]]*"ballast"' "$tmp/two/results.json"
check "ballast runs at NCR through its own speed column (16 kn at 87 rpm)" \
	sh -c "[ \$(grep -cE '\"test_rpm\":[[:space:]]*87,' '$tmp/two/results.json') -eq 2 ]"
check "the ballast condition has its CSVs" test -s "$tmp/two/ballast/turning_port.csv"

t_done
