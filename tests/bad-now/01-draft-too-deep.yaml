# expect: :5:12: draft_fwd must be > 0 and <= 21.34 m (110 % of the design draft 19.40 m) (got 25 m)
date: 2026-12-12
port: Rotterdam
agent: Example Agency
draft_fwd: 25 m
draft_aft: 19.0 m
draft_mid: 18.6 m
displacement: 330000 t
air_draft: 47.5 m
gyro_error: -0.5 deg
anchors_ready: true
equipment:
  radar: ready
  arpa: defective
problems: ARPA on radar 2 out of order
