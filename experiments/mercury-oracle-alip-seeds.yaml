# Ablation, not the paper's claim: mercury-oracle-seeds' 20 pushed seeds over
# the full 200 steps with the planner on the ALIP state (robots/mercury-alip)
# and pushes up to 0.5 N s (0.025 m/s on the 20.3 kg robot, chosen: a small
# initial perturbation; at 2 N s the release step is beyond reach with either
# state, docs/pushed-seeds.md). Measured 2026-12-17: 20 of 20 (the
# paper's state: 14 of 20). 50 s of wall time on 2 cores with --jobs 2, so not
# in ctest.
extends: mercury-oracle-seeds
description: "Mercury sim, oracle, ALIP planner state (ablation), 20 seeds pushed up to 0.5 N s: 200 steps each"
robot: mercury-alip
steps: 200                # [-] the full length, as mercury-oracle
sim:
  release_push:
    impulse: 0.5     # N s, chosen: see above
expect:
  min_survival_rate: 0.95   # [-] 19 of 20
  max_lateral_velocity: 0.18  # [m/s] measured 0.131 (worst seed); regression bound
