# Ablation, the fourth corner of the 2 x 2: MoCap fusion without Eq. 31.
# Reported, no claim from the paper (Sec. V-C argues Eq. 31 is needed).
extends: case2
description: "Mercury sim, ablation: MoCap fusion without Eq. 31"
steps: 30         # [-] as case1, its no-Eq.-31 counterpart: room past its fall (step 4)
sim:
  swing_adjustment: false
  skip_steps: 1     # as case1: the release step left out (its target is beyond reach in every run)
log:
  trace_every: 0   # no figure needs it
expect:
  min_steps: ~
  max_median_landing_error: ~
  max_lateral_estimation_error: ~
  max_lateral_velocity: ~
  max_typical_window_lateral_velocity: ~
  ball_inside_feasible: ~
