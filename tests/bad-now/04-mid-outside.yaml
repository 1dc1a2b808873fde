# expect: :7:12: draft_mid must be between 17.70 and 19.50 m (the drafts at the ends, 0.5 m of hog or sag either way) (got 21 m)
date: 2026-12-12
port: Rotterdam
agent: Example Agency
draft_fwd: 18.2 m
draft_aft: 19.0 m
draft_mid: 21 m
displacement: 330000 t
air_draft: 47.5 m
gyro_error: -0.5 deg
anchors_ready: true
equipment:
  radar: ready
  arpa: defective
problems: ARPA on radar 2 out of order
