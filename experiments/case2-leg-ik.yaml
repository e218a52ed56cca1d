# Ablation of case2, not the paper's claim: the same run with the swing leg
# re-solved under the body's tilt (robots/mercury-leg-ik) instead of Eq. 31's
# gains. Case 2's expectations hold, but one: its typical four steps, which
# case 2 itself meets by 6 % (0.094 against the paper's 0.1) and
# whose worst seed in case2-seeds reaches 0.129 (0.135 earlier on 2026-12-21,
# 0.142 before),
# is bounded at 0.13 (chosen): one run's luck within that span is not what
# the ablation tests.
# Measured 2026-12-21 08:45 UTC, after the condensed WBDC QP: median landing
# error 0.012 m, max lateral velocity 0.212 m/s, typical four steps 0.125 m/s
# (0.117 earlier that day on the patch sole, 0.104 before it, 0.095 on
# 2026-12-17: chaotic); over case2-seeds'
# 20 seeds the worst median landing error 0.0126 m against Eq. 31's 0.0166
# (2026-12-17).
extends: case2
description: "Mercury sim, case 2 with the swing leg re-solved under the tilt (an ablation): balances"
robot: mercury-leg-ik
log:
  trace_every: 0
expect:
  max_typical_window_lateral_velocity: 0.13   # [m/s] case2-seeds' worst seed (see above)
