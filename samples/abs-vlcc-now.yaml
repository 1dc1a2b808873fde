# The condition of the day for the sample VLCC's pilot card, as a master
# fills it in before the pilot boards (all of it illustrative).  Use:
#   wheelhouse pilot-card samples/abs-vlcc.yaml --condition samples/abs-vlcc-now.yaml -o DIR
# Keys, units and the ranges each value must lie in: wheelhouse-vessel(5), "THE CONDITION OF THE DAY".

date: 2026-12-12
port: Rotterdam, Maasvlakte
agent: Example Shipping Agency B.V.
draft_fwd: 18.2 m
draft_aft: 19.0 m
draft_mid: 18.6 m
displacement: 330000 t
air_draft: 47.5 m
gyro_error: -0.5 deg            # + to starboard, - to port
anchors_ready: true
equipment:
  anchors: ready
  whistle: ready
  radar: ready
  arpa: defective
  speed_log: ready
  rate_of_turn: ready
  gyro: ready
  vhf: ready
  position_fixing: ready
  echo_sounder: ready
  steering_gear: ready
problems: "ARPA on radar 2 out of order; radar 1 with ARPA works."
remarks: "Bow thruster limited to 80 % power."
