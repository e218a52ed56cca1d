# Case 2 with a 6 cm swing height (robots/mercury-low-swing) instead of the
# facts' 10 cm: not the release's configuration, a measured sensitivity.
# Case 2's expectations hold, and its typical four steps at the paper's
# figure rather than case 2's regression bound: over seeds 1-20 they span
# 0.062-0.089 m/s (seed 1: 0.069), the run maxima 0.095-0.170 (2026-12-21
# 14:20 UTC, sweeps/swing-height).
extends: case2
description: "Mercury sim, case 2 with a 6 cm swing height (a variant): balances, typical four steps within 0.1 m/s"
robot: mercury-low-swing
log:
  trace_every: 0
expect:
  max_typical_window_lateral_velocity: 0.1   # [m/s] the paper's Fig. 7(b)
  max_lateral_velocity: 0.2                  # [m/s] regression bound: seeds 1-20 reach at most 0.170
