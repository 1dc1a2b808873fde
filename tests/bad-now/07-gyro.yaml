# expect: :10:13: gyro_error must be within -10 and 10 deg (a larger error is a defect: write it under problems) (got 12 deg)
date: 2026-12-12
port: Rotterdam
agent: Example Agency
draft_fwd: 18.2 m
draft_aft: 19.0 m
draft_mid: 18.6 m
displacement: 330000 t
air_draft: 47.5 m
gyro_error: 12 deg
anchors_ready: true
equipment:
  radar: ready
  arpa: defective
problems: ARPA on radar 2 out of order
