# Paper case 1 at LIP level: kinematics-only estimation, no swing adjustment.
# Observation error 0.03 and landing error 0.045 (paper Sec. IV-B, the orange
# circle of Fig. 5(b)). Same as case 2 but for the two error bounds.
extends: lip-case2
description: "LIP, paper case 1 errors (delta 0.03, eta 0.045): the ball leaves the feasible set"
noise:
  delta_max: 0.03    # [m, m/s] paper Sec. IV-B, kinematics-only estimate
  eta_max: 0.045     # [m] paper Sec. IV-B, without swing adjustment
expect:
  min_steps: ~
  min_survival_rate: ~
  max_lateral_velocity: ~
  max_survival_rate: 0.05      # [-] at least 95 of the 100 seeds exceed the step limit within 1000 steps (as case 1's 19 of 20); measured: all 100
  ball_inside_feasible: false  # paper Fig. 5(b): the orange ball leaves the feasible set
