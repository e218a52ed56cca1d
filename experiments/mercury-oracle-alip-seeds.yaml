# Ablation, not the paper's claim: mercury-oracle-seeds' 20 seeds pushed up to
# 0.5 N s, 200 steps each, with the planner on the ALIP state
# (robots/mercury-alip). At 2 N s the release step is beyond reach with either
# state (docs/pushed-seeds.md). 50 s of wall time on 2 cores with --jobs 2,
# so not in ctest.
extends: mercury-oracle-seeds
description: "Mercury sim, oracle, ALIP planner state (ablation), 20 seeds pushed up to 0.5 N s: 200 steps each"
robot: mercury-alip
expect:
  min_survival_rate: 0.95   # [-] 19 of 20
  max_lateral_velocity: 0.2   # [m/s] measured 0.170 (worst seed, 2026-12-21); regression bound
