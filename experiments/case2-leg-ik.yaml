# Ablation of case2, not the paper's claim: the same run with the swing leg
# re-solved under the body's tilt (robots/mercury-leg-ik) instead of Eq. 31's
# gains. Case 2's expectations hold unchanged (measured 2026-12-17: median
# landing error 0.011 m, max lateral velocity 0.167 m/s, typical four steps
# 0.095 m/s; over case2-seeds' 20 seeds the worst median landing error 0.0126
# m against Eq. 31's 0.0166).
extends: case2
description: "Mercury sim, case 2 with the swing leg re-solved under the tilt (an ablation): balances"
robot: mercury-leg-ik
log:
  trace_every: 0
