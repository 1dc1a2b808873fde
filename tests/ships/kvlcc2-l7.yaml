# A test ship built from MMG data only: the KVLCC2's 7 m free-running model
# "L7" of Yasukawa & Yoshimura 2015 (YY2015), with the model-scale values
# its Tables 4 and 5 were simulated with: Table 1's model column, R'0 =
# 0.022 (Table 2, measured), w_P0 = 0.40 (section 5.1, model), the rudder
# rate of the full-scale 1.76 deg/s scaled by Froude's law (x sqrt(320/7)).
# Engine, deck and bridge data are the full-scale sample's (samples/kvlcc2.yaml)
# scaled by Froude's law (lengths / 45.714, times / 6.761), the engine
# orders' rpm set at this model's own self-propulsion point: illustrative.  tests/accept/test_mmg.c puts its figures beside the paper's.
# The displacement is in sea-water tonnes (1.025 t/m^3, the model's own
# density) so that m' = 2 nabla / (L^2 d) = 0.2903 as in fresh water.

model: mmg                             # the MMG standard method (docs/model.md section 17)

vessel:
  name: KVLCC2 L7 MODEL                # KRISO Very Large Crude Carrier 2 (research hull)
  call_sign: KVLC2                     # illustrative, not from the paper
  imo_number: "9999981"                # illustrative, not from the paper (valid check digit)
  type: vlcc
  flag: Korea                          # illustrative, not from the paper
  original_name: KVLCC2                # illustrative, not from the paper
  year_built: 2015                     # illustrative, not from the paper
  gross_tonnage: 160000                # illustrative, not from the paper
  net_tonnage: 105000                  # illustrative, not from the paper

particulars:
  lpp: 7.00 m                          # YY2015 Table 1, model
  loa: 7.26 m                          # illustrative, not from the paper
  breadth: 1.27 m                      # YY2015 Table 1, model
  design_draft: 0.46 m                 # YY2015 Table 1, model
  depth: 0.656 m                        # SIMMAN 2008 KVLCC2 geometry page
  block_coefficient: 0.81              # YY2015 Table 1 (0.8098 = nabla / (L B d))
  displacement: 3.35175 t              # YY2015 Table 1: nabla 3.27 m3 x 1.025 t/m3
  x_cg: 0.25 m                         # YY2015 Table 1, model
  k_zz: 1.75 m                         # YY2015 section 5.1: 0.25 L, about G
  bow_profile_area: 0 m2               # illustrative, not from the paper (Section 1/4 A_B)
  stern_type: closed                   # illustrative, not from the paper
  deadweight: 3.14 t                    # illustrative, not from the paper
  air_draft: 1.05 m                    # illustrative, not from the paper
  bulbous_bow: true                    # YY2015 Figure 2 body plan
  parallel_body: 3.9 m                 # illustrative, not from the paper

rudder:
  type: mariner (horn)                 # YY2015 Table 1
  count: 1
  area: 0.0539 m2                      # YY2015 Table 1, model
  chord: 0.156 m                       # A_R / H_R (mean chord)
  span: 0.345 m                        # YY2015 Table 1, model
  max_angle: 35 deg                    # YY2015 section 5.1 (35 deg turns)
  rate: 11.90 deg/s                    # 1.76 deg/s x sqrt(320/7) (docs/model.md section 17)
  hard_over_one_unit: 5.9 s            # illustrative: 70 deg at 1.76 deg/s
  hard_over_two_units: 5.9 s           # illustrative: one rate with either pump
  min_speed_course: 0.6 kn               # illustrative, not from the paper

propellers:
  count: 1
  pitch: fixed
  turning: right                       # illustrative (the MMG model has no side force from it)
  diameter: 0.216 m                    # YY2015 Table 1, model

engine:
  type: diesel                         # illustrative, not from the paper
  mcr_rpm: 810                          # illustrative, not from the paper
  ncr_rpm: 760                          # illustrative, not from the paper
  reverse_rpm: 567                      # illustrative, not from the paper (70 % of MCR)
  time_to_stop: 62 s                   # illustrative, not from the paper
  time_to_full_reverse: 18 s           # illustrative, not from the paper
  camshaft_reversal: 1.5 s             # illustrative, not from the paper
  reaction_delay: 1.5 s                # illustrative, not from the paper
  maker: ILLUSTRATIVE DIESEL WORKS     # illustrative, not from the paper
  mcr_power: 45 W                      # illustrative, not from the paper
  minimum_rpm: 230                      # illustrative, not from the paper

# The engine-order table the poster and pilot card print: rpm illustrative;
# the speeds are the model's own straight running at each rpm (`wheelhouse
# check` prints them), 15.5 kn at the self-propulsion point of YY2015.
engine_orders:
  - { name: full sea,        rpm: 711, speed_loaded: 2.292 kn }
  - { name: full ahead,      rpm: 570, speed_loaded: 1.84 kn }
  - { name: half ahead,      rpm: 440, speed_loaded: 1.42 kn }
  - { name: slow ahead,      rpm: 335, speed_loaded: 1.08 kn }
  - { name: dead slow ahead, rpm: 230, speed_loaded: 0.74 kn }
  - { name: dead slow astern, rpm: -230, speed_loaded: -0.44 kn }  # illustrative
  - { name: slow astern,     rpm: -335,  speed_loaded: -0.65 kn }  # illustrative
  - { name: half astern,     rpm: -440,  speed_loaded: -0.86 kn }  # illustrative
  - { name: full astern,     rpm: -567,  speed_loaded: -1.09 kn }  # illustrative

shackle_length: 0.6 m                 # illustrative, not from the paper
anchors:
  - { position: port,      shackles: 13, heaving_rate: 27 s }  # illustrative
  - { position: starboard, shackles: 13, heaving_rate: 27 s }  # illustrative

bridge:
  eye_x: -2.95 m                        # illustrative, not from the paper
  eye_height: 1.09 m                     # illustrative, not from the paper
  bow_x: 3.63 m                         # illustrative, not from the paper
  obstructions:
    - { name: forecastle, x: 3.5 m, height: 0.72 m }  # illustrative

conditions:
  - name: full load
    data: estimated                    # simulation, not trials
    draft_fwd: 0.46 m                  # YY2015 Table 1, model (even keel)
    draft_aft: 0.46 m
    displacement: 3.35175 t
    test_speed: 1.179 m/s              # YY2015 section 5.1 (Fn 0.142)
    source: MMG, Yasukawa & Yoshimura 2015 Tables 1-3 (KVLCC2 L7 model)
    mmg:
      hull:                            # YY2015 Table 3 (captive model tests)
        R0:      0.022                 # YY2015 Table 2 (measured)
        Xvv:    -0.040
        Xvr:     0.002
        Xrr:     0.011
        Xvvvv:   0.771
        Yv:     -0.315
        Yr:      0.083                 # printed Y'_R: the yaw-rate derivative
        Yvvv:   -1.607
        Yvvr:    0.379
        Yvrr:   -0.391
        Yrrr:    0.008
        Nv:     -0.137
        Nr:     -0.049                 # printed N'_R
        Nvvv:   -0.030
        Nvvr:   -0.294
        Nvrr:    0.055
        Nrrr:   -0.013
      added_mass:                      # YY2015 Table 3 (Motora's charts)
        mx:      0.022
        my:      0.223
        Jz:      0.011
      propeller:
        tP:      0.220                 # YY2015 Table 3
        wP0:     0.40                  # YY2015 section 5.1, model
        xP:     -0.48                  # choice: not printed in YY2015 (docs/model.md section 17)
        k0:      0.2931                # YY2015 section 5.1: K_T = k0 + k1 J + k2 J^2
        k1:     -0.2753
        k2:     -0.1385
        C1:      2.0                   # YY2015 Table 3, wake change with drift (Eq. 16)
        C2_plus: 1.6                   # beta_P > 0
        C2_minus: 1.1                  # beta_P < 0
        k0_astern: -0.205              # illustrative, not from the paper: astern K_T(J) = k0_astern + k1_astern J + k2 J^2, J <= 0
        k1_astern:  0.30               # illustrative (thrust grows with the ship's headway)
      rudder:                          # YY2015 Table 3
        tR:      0.387
        aH:      0.312
        xH:     -0.464
        xR:     -0.5                   # YY2015 section 2.5: x_R = -0.5 L
        gammaR_plus: 0.640             # beta_R > 0 (turning to starboard)
        gammaR_minus: 0.395            # beta_R < 0 (turning to port)
        lR:     -0.710
        epsilon: 1.09
        kappa:   0.50
        f_alpha: 2.747

simulation:
  output_interval: 0.148 s             # 1 s / sqrt(320/7)
  approach: 8.9 s                      # 60 s / sqrt(320/7)
