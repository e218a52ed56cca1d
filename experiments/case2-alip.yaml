# Ablation of case2, not the paper's claim: paper case 2 (MoCap fusion, Eq. 31)
# with the planner on the ALIP state (robots/mercury-alip). The estimator's
# ALIP velocity is off by 8.8 mm/s RMS in single support (docs/case1-case2.md).
extends: case2
description: "Mercury sim, case 2 with the planner on the ALIP state (an ablation, not the paper's)"
robot: mercury-alip
expect:
  # The gait is bimodal over seeds (2026-12-21, `pab sweep case2-alip --vary
  # 'seed=[1,2,3,4,5,6,7,8]' --vary-robot 'sim.contact.sole=[patch, corners]'`):
  # 8 of the 16 runs walk narrow (median landing error 0.018-0.023 m, typical
  # four steps 0.081-0.100 m/s), 7 settle into a wide sway whose outward steps
  # land short (0.064-0.071 m, 0.154-0.158 m/s), one in between (0.041 m,
  # 0.129 m/s); which a seed takes changes with rounding. So only what holds
  # in both is asserted: 100 steps (case2's), and the largest lateral velocity
  # after step 10, at most 0.182 m/s in all 16 (case2 then: 0.175). Seed 1
  # took the wide sway after the condensed WBDC QP (2026-12-21 08:44 UTC:
  # median landing error 0.069 m, max 0.170 m/s; case2: 0.170) and walks
  # narrow since the transitions' friction coefficient 0.5 (10:40 UTC:
  # 0.0201 m, 0.113 m/s; case2: 0.163).
  max_median_landing_error: ~
  max_typical_window_lateral_velocity: ~
  ball_inside_feasible: ~
  max_lateral_velocity: 0.19   # [m/s] regression bound over the 16 runs' 0.182
