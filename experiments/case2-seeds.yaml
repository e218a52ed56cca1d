# Case 2 over 20 seeds (sensor noise, IMU bias, MoCap noise and occlusion):
# the success rate of the paper's claim. 50 steps each (the paper's run length).
extends: case2
description: "Mercury sim, case 2 over 20 seeds: at least 19 balance 50 steps"
seeds: 20                 # [-] a success rate over 20 seeds (19 asked, below)
steps: 50                 # [-] the paper's run length
log:
  seeds: 1
  trace_every: 0
expect:
  min_steps: ~
  ball_inside_feasible: ~
  max_lateral_velocity: ~
  max_typical_window_lateral_velocity: ~   # reported (worst seed) by pab reproduce, not asserted
  max_median_landing_error: ~
  max_lateral_estimation_error: ~
  min_survival_rate: 0.95   # [-] 19 of 20
