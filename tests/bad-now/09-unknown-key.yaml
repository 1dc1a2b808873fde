# expect: :3:1: unknown key 'prot' at the top level (did you mean 'port'?)
date: 2026-12-12
prot: Rotterdam
agent: Example Agency
draft_fwd: 18.2 m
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
