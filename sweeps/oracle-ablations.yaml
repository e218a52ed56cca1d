# The paper's planner state and Eq. 31 against the two ablations and both
# together, over the oracle's 20 seeds pushed up to 0.5 N s at the release,
# 200 steps each (docs/pushed-seeds.md).
description: "Mercury sim, oracle, 20 pushed seeds x 200 steps: paper's controller vs the ALIP and leg_ik ablations"
experiment: mercury-oracle-seeds
vary:
  robot: [mercury, mercury-alip, mercury-leg-ik, mercury-alip-leg-ik]
metrics: [survival_rate, min_fall_step, max_fall_step, max_abs_ydot, typical_window_abs_ydot, median_landing_error,
          max_landing_error]
