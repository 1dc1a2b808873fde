# expect: :9:12: air_draft must be > 0 and <= 64.4 m (the air draft at the design draft plus that draft) (got 80 m)
date: 2026-12-12
port: Rotterdam
agent: Example Agency
draft_fwd: 18.2 m
draft_aft: 19.0 m
draft_mid: 18.6 m
displacement: 330000 t
air_draft: 80 m
gyro_error: -0.5 deg
anchors_ready: true
equipment:
  radar: ready
  arpa: defective
problems: ARPA on radar 2 out of order
