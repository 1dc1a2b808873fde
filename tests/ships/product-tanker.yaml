# A test ship that is not the Guide's VLCC: a 174 m product tanker with a
# ballast condition and its centre of gravity 0.03 L aft of midships.
# None of it is a real ship.  The hydrodynamic coefficients are the
# Guide's non-dimensional (prime-system) Table 4 of the sample VLCC,
# which scale with L and U: a smaller, fuller-than-real tanker that
# behaves like the VLCC at its own size and speed.  The tests use it to
# check that nothing in the program holds the sample's numbers.
#
# Units: a bare number takes the default unit listed in wheelhouse-vessel(5).
vessel:
  name: TEST PRODUCT TANKER
  call_sign: TPT42
  imo_number: "9074729"
  type: product_tanker
  flag: Malta
  original_name: TEST PRODUCT TANKER
  year_built: 2015
  gross_tonnage: 29500
  net_tonnage: 13200

particulars:
  lpp: 174.0 m
  loa: 183.0 m
  breadth: 32.2 m
  design_draft: 11.0 m
  depth: 18.0 m
  block_coefficient: 0.80
  displacement: 50500 t
  x_cg: -5.22 m                        # 0.03 L aft
  k_zz: 43.5 m                         # 0.25 L
  bow_profile_area: 4.0 m2
  stern_type: closed                   # Table 1, ST = 1
  deadweight: 40000 t
  air_draft: 38 m
  bulbous_bow: true                    # illustrative, not from the Guide
  parallel_body: 80 m

rudder:
  type: semi-balanced                  # illustrative, not from the Guide
  count: 1
  area: 42.0 m2
  chord: 5.6 m
  span: 7.5 m
  max_angle: 35 deg                    # Appendix 1 3.3
  rate: 0.04 rad/s                     # Table 1, r_delta
  hard_over_one_unit: 58 s
  hard_over_two_units: 29 s
  min_speed_course: 4 kn               # illustrative, not from the Guide

propellers:
  count: 1                             # Table 1
  pitch: fixed                         # illustrative, not from the Guide
  turning: right                       # illustrative, not from the Guide

engine:
  type: diesel                         # Table 1
  mcr_rpm: 127
  ncr_rpm: 118
  reverse_rpm: 89
  time_to_stop: 4 min
  time_to_full_reverse: 90 s
  camshaft_reversal: 10 s              # Table 1
  reaction_delay: 10 s                 # Appendix 1 3.8
  maker: ILLUSTRATIVE DIESEL WORKS     # illustrative, not from the Guide
  mcr_power: 9500 kW
  critical_rpm: [62, 70]
  minimum_rpm: 30
  time_limit_astern: 1800 s            # illustrative, not from the Guide
  time_limit_minimum_rpm: 3600 s       # illustrative, not from the Guide
  ahead_to_astern: 540 s               # illustrative, not from the Guide
  stop_to_astern: 130 s                # illustrative, not from the Guide
  astern_power: 70                     # illustrative, not from the Guide
  max_consecutive_starts: 12           # illustrative, not from the Guide

# The engine-order table a poster and pilot card print.  Only "full sea"
# (NCR, 15 kn loaded) is the Guide's; the rest follow the propeller law
# (speed proportional to rpm) and are illustrative, not from the Guide.
engine_orders:
  - { name: full sea,    rpm: 118, speed_loaded: 14.5 kn, speed_ballast: 15.3 kn }
  - { name: full ahead,  rpm: 95,  speed_loaded: 11.7 kn, speed_ballast: 12.3 kn }
  - { name: half ahead,  rpm: 75,  speed_loaded: 9.2 kn,  speed_ballast: 9.7 kn }
  - { name: slow ahead,  rpm: 55,  speed_loaded: 6.8 kn,  speed_ballast: 7.1 kn }
  - { name: dead slow ahead, rpm: 35, speed_loaded: 4.3 kn, speed_ballast: 4.5 kn }
  - { name: dead slow astern, rpm: -35, speed_loaded: -3.0 kn, speed_ballast: -3.2 kn }
  - { name: slow astern, rpm: -55, speed_loaded: -4.6 kn, speed_ballast: -4.9 kn }
  - { name: half astern, rpm: -75, speed_loaded: -6.2 kn, speed_ballast: -6.6 kn }
  - { name: full astern, rpm: -89, speed_loaded: -7.4 kn, speed_ballast: -7.8 kn }

# What the wheelhouse poster and pilot card print about the deck: none of it
# is in the Guide.  No stern anchor.
shackle_length: 27.5 m                 # illustrative, not from the Guide
anchors:
  - { position: port,      shackles: 10, heaving_rate: 150 s }
  - { position: starboard, shackles: 10, heaving_rate: 150 s }

thrusters:
  - name: bow thruster                 # illustrative, not from the Guide
    position: bow                      # illustrative, not from the Guide
    x: 80 m
    power: 800 kW

bridge:
  eye_x: -68 m
  eye_height: 32 m
  bow_x: 91.5 m
  obstructions:
    - { name: forecastle, x: 85 m, height: 21 m }
    - { name: mast,       x: 60 m,  height: 28 m }

conditions:
  - name: full load
    data: estimated                    # simulation, not trials
    draft_fwd: 11.0 m
    draft_aft: 11.0 m
    displacement: 50500 t
    test_speed: 14.5 kn
    source: Guide App. 1 Table 4 (prime system), test ship
    # Table 4 as reconstructed in docs/model.md section 2: the OCR lost which of
    # each pair is the acceleration derivative; this assignment alone
    # reproduces Tables 5 to 10.  Naming grammar: wheelhouse-vessel(5).
    coefficients:
      Xudot:    -0.00086               # X'u-dot
      Xvr:       0.01095               # X'vr
      Xvv:       0.00287               # X'vv
      Xrr:       0.0                   # X'rr
      Xvveta:    0.0                   # X'vv eta: v^2 (eta - 1)
      Xdd:      -0.001                 # X'delta delta
      Xddee:    -0.00135               # X'delta delta eta eta: delta^2 eta^2 (not (eta-1)^2)
      Yvdot:    -0.0146                # reconstructed: Table 4 prints it as a second "Y'v"
      Yrdot:    -0.00025               # reconstructed: printed as a second "Y'r"
      Yv:       -0.011                 # Y'v
      Yr:        0.00394               # Y'r
      Yvav:     -0.0398                # Y'v|v|
      Yvar:     -0.0152                # Y'v|r|
      Yveta:    -0.00266               # Y'v eta: v (eta - 1)
      Yreta:     0.00138               # Y'r eta: r (eta - 1)
      Yvaveta:   0.0                   # Y'v|v| eta
      Yd:        0.00416               # Y'delta
      Ydar:      0.0                   # Y'delta|r| (printed Y'r|delta|)
      Ydeta:     0.00416               # Y'delta eta
      Ystar:     0.000063              # Y'*, propeller side force
      Ystareta:  0.000063              # Y'* eta
      Nvdot:    -0.00005               # reconstructed: printed as a second "N'v"
      Nrdot:    -0.000964              # reconstructed: printed as a second "N'r"
      Nv:       -0.00798               # N'v
      Nr:       -0.00294               # N'r
      Nvav:      0.00754               # N'v|v|
      Nrar:      0.0                   # N'r|r|
      Navr:     -0.00495               # reconstructed: N'|v|r, not v|r| (docs/model.md section 2)
      Nveta:     0.00138               # N'v eta
      Nreta:    -0.00072               # N'r eta
      Nvaveta:   0.0                   # N'v|v| eta
      Nd:       -0.00216               # N'delta
      Ndar:      0.0                   # N'delta|r|
      Ndeta:    -0.00216               # N'delta eta
      Nstar:    -0.000033              # N'*
      Nstareta: -0.000033              # N'* eta
    # (A3.55) by eta = u_c / u; boundaries as docs/model.md section 2 gives them
    # (2.032 is where sets 1 and 2 meet).  The last set covers all below.
    thrust_resistance:
      - { eta_min: 2.032, a: -0.001331, b: -0.001011, c: 0.001827 }   # set 1
      - { eta_min: 0,     a: -0.000894, b: -0.000649, c: 0.001543 }   # set 2
      - { eta_min: -1,    a: -0.000894, b:  0.001016, c: 0.0000004 }  # set 3
      - {                 a: -0.001722, b: -0.000619, c: -0.000813 }  # set 4
  - name: ballast
    role: ballast
    data: estimated                    # simulation, not trials
    draft_fwd: 5.2 m
    draft_aft: 7.0 m
    displacement: 26500 t
    test_speed: 15.3 kn
    source: Guide App. 1 Table 4 (prime system), test ship
    # Table 4 as reconstructed in docs/model.md section 2: the OCR lost which of
    # each pair is the acceleration derivative; this assignment alone
    # reproduces Tables 5 to 10.  Naming grammar: wheelhouse-vessel(5).
    coefficients:
      Xudot:    -0.00086               # X'u-dot
      Xvr:       0.01095               # X'vr
      Xvv:       0.00287               # X'vv
      Xrr:       0.0                   # X'rr
      Xvveta:    0.0                   # X'vv eta: v^2 (eta - 1)
      Xdd:      -0.001                 # X'delta delta
      Xddee:    -0.00135               # X'delta delta eta eta: delta^2 eta^2 (not (eta-1)^2)
      Yvdot:    -0.0146                # reconstructed: Table 4 prints it as a second "Y'v"
      Yrdot:    -0.00025               # reconstructed: printed as a second "Y'r"
      Yv:       -0.011                 # Y'v
      Yr:        0.00394               # Y'r
      Yvav:     -0.0398                # Y'v|v|
      Yvar:     -0.0152                # Y'v|r|
      Yveta:    -0.00266               # Y'v eta: v (eta - 1)
      Yreta:     0.00138               # Y'r eta: r (eta - 1)
      Yvaveta:   0.0                   # Y'v|v| eta
      Yd:        0.00416               # Y'delta
      Ydar:      0.0                   # Y'delta|r| (printed Y'r|delta|)
      Ydeta:     0.00416               # Y'delta eta
      Ystar:     0.000063              # Y'*, propeller side force
      Ystareta:  0.000063              # Y'* eta
      Nvdot:    -0.00005               # reconstructed: printed as a second "N'v"
      Nrdot:    -0.000964              # reconstructed: printed as a second "N'r"
      Nv:       -0.00798               # N'v
      Nr:       -0.00294               # N'r
      Nvav:      0.00754               # N'v|v|
      Nrar:      0.0                   # N'r|r|
      Navr:     -0.00495               # reconstructed: N'|v|r, not v|r| (docs/model.md section 2)
      Nveta:     0.00138               # N'v eta
      Nreta:    -0.00072               # N'r eta
      Nvaveta:   0.0                   # N'v|v| eta
      Nd:       -0.00216               # N'delta
      Ndar:      0.0                   # N'delta|r|
      Ndeta:    -0.00216               # N'delta eta
      Nstar:    -0.000033              # N'*
      Nstareta: -0.000033              # N'* eta
    # (A3.55) by eta = u_c / u; boundaries as docs/model.md section 2 gives them
    # (2.032 is where sets 1 and 2 meet).  The last set covers all below.
    thrust_resistance:
      - { eta_min: 2.032, a: -0.001331, b: -0.001011, c: 0.001827 }   # set 1
      - { eta_min: 0,     a: -0.000894, b: -0.000649, c: 0.001543 }   # set 2
      - { eta_min: -1,    a: -0.000894, b:  0.001016, c: 0.0000004 }  # set 3
      - {                 a: -0.001722, b: -0.000619, c: -0.000813 }  # set 4
