# Eq. 30 as the sufficient condition the paper states (Sec. IV-B): over a grid
# of observation and landing error bounds, from none to past case 1's
# (0.03 m / 0.045 m), on the LIP the analysis is derived for, with every error
# drawn at its bound (the worst case the ball bounds). Each point whose ball
# lies inside the feasible set must balance every seed; `pab reproduce`
# asserts it (no seed of a certified point falls).
description: "LIP, a 4 x 5 grid of error bounds at their bounds: every point Eq. 30 certifies balances"
experiment: lip-case2        # 100 seeds x 1000 steps per point
vary:
  noise.delta_max: 0:0.03:4  # [m, m/s] 0, 0.01, 0.02, 0.03
  noise.eta_max: 0:0.06:5    # [m] 0, 0.015, 0.03, 0.045, 0.06
set:
  noise.distribution: extreme
  log.seeds: 0               # the metrics are over every seed; no per-step rows
  # lip-case2's expectations are case 2's: most points here are not meant to
  # meet them (the table says which balance), so they are unset.
  expect.min_steps: ~
  expect.min_survival_rate: ~
  expect.max_lateral_velocity: ~
  expect.ball_inside_feasible: ~
metrics: [survival_rate, analysis_ball_inside_feasible, analysis_ball_radius, max_abs_ydot]
