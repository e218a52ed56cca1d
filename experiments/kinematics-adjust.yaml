# Ablation, the third corner of the 2 x 2: kinematics-only estimation with
# the swing-leg adjustment of Eq. 31. Reported, no claim from the paper.
extends: case2
description: "Mercury sim, ablation: kinematics estimator with Eq. 31"
sim:
  estimator: kinematics
log:
  trace_every: 0   # no figure needs it
expect:
  min_steps: ~
  max_median_landing_error: ~
  max_lateral_estimation_error: ~
  max_lateral_velocity: ~
  max_typical_window_lateral_velocity: ~
  ball_inside_feasible: ~
