# The manoeuvres of samples/abs-vlcc-trial.nmea (made up from the simulation:
# not a real trial) and the conditions of the trial (Section 4/2).
#   wheelhouse import samples/abs-vlcc-trial.nmea --ship samples/abs-vlcc.yaml \
#     --segments samples/abs-vlcc-trial.yaml -o output/trial
trial:
  date: 2026-03-14
  place: "test area, 35.000 N 129.000 E"
  depth: 120 m
  sea_state: 2
  beaufort: 3
manoeuvres:
  - {run: turning_starboard, execute: 60.000 s}
  - {run: zigzag_10_starboard, execute: 3295.368 s}
  - {run: crash_stop, execute: 4696.283 s}
