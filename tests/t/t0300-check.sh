#!/bin/sh
# t0300-check.sh - check: the early-design estimates of Appendix 1 Tables 2
# and 3, the squat and heel tables, --json.
# usage: sh tests/t/t0300-check.sh path/to/wheelhouse (from the top of the repository)
. "$(dirname "$0")/lib.sh"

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

# twin screw is not modelled: said, not hidden
sed 's/^  count: 1                             # Table 1$/  count: 2/' samples/abs-vlcc.yaml >"$tmp/twin.yaml"
status_is "check a twin-screw ship" 0 "$bin" check "$tmp/twin.yaml"
check "check warns that the model has one propeller" grep -q "propellers.count is 2, but the Guide's coefficient model has one propeller" "$tmp/err"
t_done
