# expect: :8:15: displacement must be > 0 and <= 391160 t (110 % of the design displacement) (got 500000 t)
date: 2026-12-12
port: Rotterdam
agent: Example Agency
draft_fwd: 18.2 m
draft_aft: 19.0 m
draft_mid: 18.6 m
displacement: 500000 t
air_draft: 47.5 m
gyro_error: -0.5 deg
anchors_ready: true
equipment:
  radar: ready
  arpa: defective
problems: ARPA on radar 2 out of order
