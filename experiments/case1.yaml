# Paper case 1 (Sec. VI, Fig. 7(a), 7(c) top) in the ODE simulator: the same
# controller and planner as case 2, but kinematics-only estimation (encoders
# through the gear, spring deflection ignored, gyro-integrated orientation)
# and no swing-leg adjustment. The paper's Mercury fell after six steps.
extends: case2
description: "Mercury sim, paper case 1 (kinematics only, no Eq. 31): falls"
steps: 30
sim:
  estimator: kinematics
  swing_adjustment: false
  skip_steps: 0       # it falls within a few steps: every step counts
expect:
  min_steps: ~
  max_median_landing_error: ~
  max_lateral_estimation_error: ~
  max_lateral_velocity: ~
  max_survival_rate: 0.0               # falls within the 30 steps
  min_fall_step: 3                     # paper: after six steps; band 3-15
  max_fall_step: 15
  min_peak_lateral_velocity: 0.3       # [m/s] paper: over 0.5 m/s
  min_lateral_estimation_error: 0.03   # [m] paper: over 0.05 m
  ball_inside_feasible: false          # the analysis predicts the failure
