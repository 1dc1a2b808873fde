# Appendix 5 form 1 (by surveyor) for the sample VLCC of the ABS Guide for
# Vessel Maneuverability, Appendix 1.  The results are the Guide's
# simulated values of Appendix 1 Table 11 (the Guide gives one value per
# result, so both columns hold it) and Table 8 (pull-out), the ship data
# its Table 1.  Names, the date and the signature are illustrative, not
# from the Guide.
#
# Results in ship lengths (TD/L, Ad/L, ...) are pure numbers; angles take a
# unit (deg by default).  A pair may also be one number: it then fills both
# the port and the starboard column.  wheelhouse-form(5) lists every key.

form: surveyor                         # Appendix 5 form 1
surveyor: A. Surveyor                  # illustrative, not from the Guide
trial_date: 2026-06-01                 # illustrative, not from the Guide
signature: "A. Surveyor, 1 June 2026, 16:30"   # illustrative, not from the Guide

ship:
  name: ABS SAMPLE VLCC                # illustrative, not from the Guide
  type: vlcc                           # Appendix 1 1: "a typical VLCC"
  lpp: 349.8 m                         # Table 1, L
  breadth: 58.3 m                      # Table 1, B
  draft: 19.4 m                        # Table 1, T (full load)
  block_coefficient: 0.875             # Table 1
  displacement: 355600 t               # Table 1
  approach_speed: 15 kn                # Table 1, V_s
  trim: 0 m                            # even keel: Table 1 gives one full-load draft
  rudders: 1                           # Table 1 (one movable rudder area)
  rudder_area: 164.8 m2                # Table 1, A_R
  propellers: 1                        # Table 1
  engine_type: diesel                  # Table 1
  low_powered_large: false             # not claimed (Section 2/4.2)

turning:
  tactical_diameter: {port: 2.79, starboard: 2.79}   # Table 11, TD/L
  advance: {port: 2.4, starboard: 2.4}               # Table 11, Ad/L

zigzag_10:
  first_overshoot: {port: 11.07 deg, starboard: 11.07 deg}   # Table 11
  second_overshoot: {port: 32.4 deg, starboard: 32.4 deg}    # Table 11
  distance_to_10_deg: {port: 1.59, starboard: 1.59}          # Table 11, l_10/L

zigzag_20:
  first_overshoot: {port: 17.32 deg, starboard: 17.32 deg}   # Table 11

pullout:
  result: unstable                     # Table 11: "straight-line unstable"
  residual_yaw_rate: 0.0038 rad/s      # Table 8 (one value: both columns)

stopping:
  head_reach: 7.64                     # Table 11, HR/L
  track_reach: 9.92                    # Table 11, TR/L

spiral:                                # the pull-out showed instability
  loop_width: 4.5 deg                  # Table 11, alpha_w
  type: direct                         # Appendix 1 3.7: a direct spiral
