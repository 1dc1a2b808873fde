# expect: :6:12: draft_aft must be within 17.5 m of the forward draft 18.20 m (a trim of 5 % of Lpp) (got 0.5 m)
date: 2026-12-12
port: Rotterdam
agent: Example Agency
draft_fwd: 18.2 m
draft_aft: 0.5 m
draft_mid: 18.6 m
displacement: 330000 t
air_draft: 47.5 m
gyro_error: -0.5 deg
anchors_ready: true
equipment:
  radar: ready
  arpa: defective
problems: ARPA on radar 2 out of order
