# Ablation, not the paper's claim: mercury-oracle-seeds' 20 pushed seeds over
# the full 200 steps with the swing leg re-solved under the body's tilt
# (robots/mercury-leg-ik) and pushes up to 0.5 N s (chosen as in
# mercury-oracle-alip-seeds). Measured 2026-12-17: 20 of 20 (Eq. 31: 14 of
# 20). 50 s of wall time on 2 cores with --jobs 2, so not in ctest.
extends: mercury-oracle-seeds
description: "Mercury sim, oracle, swing leg re-solved under the tilt (ablation), 20 seeds pushed up to 0.5 N s: 200 steps each"
robot: mercury-leg-ik
steps: 200                # [-] the full length, as mercury-oracle
sim:
  release_push:
    impulse: 0.5     # N s, chosen: see above
expect:
  min_survival_rate: 0.95   # [-] 19 of 20
