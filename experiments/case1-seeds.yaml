# Case 1 over 20 seeds: the failure is not one unlucky realisation.
extends: case1
description: "Mercury sim, case 1 over 20 seeds: at least 19 fall"
seeds: 20                 # [-] as case2-seeds; at least 19 must fall (below)
log:
  seeds: 1
  trace_every: 0
expect:
  max_survival_rate: 0.05   # [-] at most 1 of 20 survives
  min_fall_step: ~
  max_fall_step: ~
  min_peak_lateral_velocity: ~
  min_lateral_estimation_error: ~
  ball_inside_feasible: ~
  min_median_landing_error_within_reach: ~   # measured and shown by pab reproduce
  # [m] case 1's band (0.01-0.05; facts: 0.045 m without Eq. 31) on the median
  # seed, which one draw does not move (case1.yaml)
  min_median_seed_landing_error_within_reach: 0.01
  max_median_seed_landing_error_within_reach: 0.05
