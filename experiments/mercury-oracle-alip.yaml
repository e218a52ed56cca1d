# Ablation of mercury-oracle, not the paper's claim: the same run with the
# planner on the ALIP state (robots/mercury-alip). Set beside mercury-oracle,
# it measures what the paper's base-as-CoM state costs with a perfect base
# estimate.
extends: mercury-oracle
description: "Mercury sim, oracle, planner on the ALIP state (an ablation, not the paper's): 200 steps"
robot: mercury-alip
expect:
  # [m/s] measured 0.107 after step 10 on 2026-12-21 08:44 UTC (mercury-oracle: 0.129),
  # median landing error 0.020 m (0.007); bound a little above it as a
  # regression bound.
  max_lateral_velocity: 0.15
