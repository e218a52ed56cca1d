# Ablation, not the paper's claim: mercury-oracle-seeds' 20 seeds pushed up to
# 0.5 N s, 200 steps each, with the swing leg re-solved under the body's tilt
# (robots/mercury-leg-ik). 50 s of wall time on 2 cores with --jobs 2, so not
# in ctest.
extends: mercury-oracle-seeds
description: "Mercury sim, oracle, swing leg re-solved under the tilt (ablation), 20 seeds pushed up to 0.5 N s: 200 steps each"
robot: mercury-leg-ik
expect:
  min_survival_rate: 0.95   # [-] 19 of 20
