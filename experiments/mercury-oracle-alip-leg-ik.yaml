# Ablation of mercury-oracle, not the paper's claim: the same run with both
# ablations (robots/mercury-alip-leg-ik). Measured 2026-12-21 08:45 UTC, after
# the condensed WBDC QP: max lateral velocity 0.105 m/s after step
# 10 (mercury-oracle: 0.129; ALIP alone 0.107),
# typical four steps 0.080 (0.092), max landing error 0.020 m (0.043). With
# case 2's estimator the same robot walks a wide gait (median landing 0.049
# m on 2026-12-17), so only the oracle row is kept.
extends: mercury-oracle
description: "Mercury sim, oracle, ALIP planner state and swing leg re-solved under the tilt (both ablations): 200 steps"
robot: mercury-alip-leg-ik
expect:
  max_lateral_velocity: 0.15                # [m/s] regression bound (measured 0.105)
  max_typical_window_lateral_velocity: 0.1  # [m/s] the paper's Fig. 7(b) figure (measured 0.080)
