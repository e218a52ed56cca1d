# Paper case 1 (Sec. VI, Fig. 7(a), 7(c) top) in the ODE simulator: the same
# controller and planner as case 2, but kinematics-only estimation (encoders
# through the gear, spring deflection ignored, gyro-integrated orientation)
# and no swing-leg adjustment. The paper's Mercury fell after six steps.
extends: case2
description: "Mercury sim, paper case 1 (kinematics only, no Eq. 31): falls"
steps: 30                 # [-] case 1 falls within 3-15 steps (expect below): 30 leaves room
sim:
  estimator: kinematics
  swing_adjustment: false
  # The release step is left out of the landing statistics, as case 2 leaves
  # out its first 10: every run's first target is beyond reach (the robot
  # starts from standing, its CoM 0.13 m beside the stance foot; case 2 and
  # the oracle miss it by 0.10-0.11 m too). Case 1 falls within a few steps.
  skip_steps: 1           # [-] the release step
expect:
  min_steps: ~
  max_median_landing_error: ~
  max_lateral_estimation_error: ~
  max_lateral_velocity: ~
  max_typical_window_lateral_velocity: ~
  max_survival_rate: 0.0               # [-] falls within the 30 steps
  min_fall_step: 3                     # [-] paper: after six steps; the issue's band 3-15
  max_fall_step: 15
  min_peak_lateral_velocity: 0.3       # [m/s] the issue's band, looser than the paper's over 0.5 m/s
  min_lateral_estimation_error: 0.03   # [m] the issue's band, looser than the paper's over 0.05 m
  # [m] the landing errors of the steps before the fall, i.e. before the first
  # target beyond the leg's reach (from there on the foot chases a point it
  # cannot reach). Facts: 0.045 m without Eq. 31; asked: 0.01-0.05. This run's
  # value is one step's (the second; the third is planned beyond reach): over
  # seeds 1-20 it spreads over 0.037-0.054, 4 of 20 above 0.05 (2026-12-21
  # 08:43 UTC; 0.037-0.053, 3 of 20, before the condensed WBDC QP), so the
  # band's upper end is asserted on the median seed (case1-seeds, 0.042);
  # pab reproduce shows this run's value (0.041) against the whole band.
  min_median_landing_error_within_reach: 0.01
  ball_inside_feasible: false          # the analysis predicts the failure
