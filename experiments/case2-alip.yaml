# Ablation of case2, not the paper's claim: paper case 2 (MoCap fusion, Eq. 31)
# with the planner on the ALIP state (robots/mercury-alip). The estimator's
# ALIP velocity is off by 8.8 mm/s RMS in single support (docs/case1-case2.md).
extends: case2
description: "Mercury sim, case 2 with the planner on the ALIP state (an ablation, not the paper's)"
robot: mercury-alip
expect:
  # [m] measured 0.020 on 2026-12-21 (case2: 0.013): the landings miss more;
  # not the paper's bound, a regression bound.
  max_median_landing_error: 0.025
  # [m/s] measured 0.116 after step 10 (case2: 0.169); regression bound.
  max_lateral_velocity: 0.18
