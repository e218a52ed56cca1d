# The same noise levels with the filter told the noise it gets (the two keys
# move together): docs/sweeps.md, all 20 seeds balance at each level (2026-12-21).
description: "Mercury sim, case 2 over 20 seeds with the LED noise raised 5-20 mm and the filter tuned to it"
experiment: case2-seeds
vary_robot:
  "sim.mocap.noise_sigma,estimator.mocap.led_sigma": [[0.005, 0.005], [0.01, 0.01], [0.02, 0.02]]   # [m, m]
metrics: [survival_rate, min_steps_completed, max_abs_ydot, median_landing_error, nominal_observation_error,
          analysis_ball_radius, analysis_ball_inside_feasible]
