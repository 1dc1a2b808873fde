# expect: :13:3: unknown key 'raddar' in equipment (did you mean 'radar'?)
date: 2026-12-12
port: Rotterdam
agent: Example Agency
draft_fwd: 18.2 m
draft_aft: 19.0 m
draft_mid: 18.6 m
displacement: 330000 t
air_draft: 47.5 m
gyro_error: -0.5 deg
anchors_ready: true
equipment:
  raddar: ready
  arpa: defective
problems: ARPA on radar 2 out of order
