# The condition of the day for the test product tanker's pilot cards:
# every field given, so each card can be checked to print all of it.
date: 2026-12-17
port: Antwerp, Kallo lock
agent: Test Agency N.V.
draft_fwd: 9.8 m
draft_aft: 10.4 m
draft_mid: 10.1 m
displacement: 45200 t
air_draft: 36.2 m
gyro_error: 0.3 deg
anchors_ready: true
equipment:
  anchors: ready
  whistle: ready
  radar: ready
  arpa: ready
  speed_log: defective
  rate_of_turn: ready
  gyro: ready
  vhf: ready
  position_fixing: ready
  echo_sounder: ready
  steering_gear: ready
problems: "Speed log reads 0.5 kn low."
remarks: "Manifold amidships; tugs fore and aft."
