# expect: :20:29: turning.tactical_diameter.port: values in ship lengths are pure numbers (got '976 m')
form: surveyor
surveyor: A. Surveyor
trial_date: 2026-06-01
signature: "A. Surveyor, 1 June 2026"
ship:
  name: ABS SAMPLE VLCC
  type: vlcc
  lpp: 349.8 m
  breadth: 58.3 m
  draft: 19.4 m
  block_coefficient: 0.875
  displacement: 355600 t
  approach_speed: 15 kn
  rudders: 1
  rudder_area: 164.8 m2
  propellers: 1
  engine_type: diesel
turning:
  tactical_diameter: {port: 976 m, starboard: 2.79}
  advance: {port: 2.4, starboard: 2.4}
zigzag_10:
  first_overshoot: {port: 11.07 deg, starboard: 11.07 deg}
  second_overshoot: {port: 32.4 deg, starboard: 32.4 deg}
  distance_to_10_deg: {port: 1.59, starboard: 1.59}
zigzag_20:
  first_overshoot: {port: 17.32 deg, starboard: 17.32 deg}
pullout:
  result: unstable
stopping:
  head_reach: 7.64
  track_reach: 9.92
spiral:
  loop_width: 4.5 deg
  type: direct
