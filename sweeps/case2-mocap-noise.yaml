# Case 2's closed loop as the simulated MoCap gets worse while its Kalman
# filter still assumes the paper's 2 mm: where balance ends, and whether
# Eq. 30 fed with each run's own nominal errors sees it coming
# (docs/sweeps.md, "In the closed loop": 20, 20, 17, 7, 0 of 20 seeds
# balance on 2026-12-21; the ball is inside at 2 mm).
description: "Mercury sim, case 2 over 20 seeds with the LED noise raised 2-40 mm, the filter tuned for 2 mm"
experiment: case2-seeds
vary_robot:
  sim.mocap.noise_sigma: [0.002, 0.005, 0.01, 0.02, 0.04]   # [m] per axis (paper: 2 mm)
metrics: [survival_rate, min_steps_completed, max_abs_ydot, median_landing_error, nominal_observation_error,
          analysis_ball_radius, analysis_ball_inside_feasible]
