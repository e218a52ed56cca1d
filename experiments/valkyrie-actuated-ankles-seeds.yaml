# Ablation, not the paper's claim: valkyrie-actuated-ankles over 8 seeds, each
# pushed once at the release (sim.release_push: up to 1 N s, 0.007 m/s on the
# 135.9 kg robot, chosen: a perturbation far below anything the walk should
# notice). The oracle has no sensor noise, so without the push every seed
# would be the same run, and that one run's length is chaotic: rounding-level
# changes (a 1e-14 relative perturbation of the stance IK's pseudo-inverse)
# gave 6, 7, 8, 56, 60, 66, 69 and 71 steps (docs/humanoids.md). Measured
# 2026-12-21: 5 of 8 seeds walked the 20 steps, 3 fell at steps 6-7; at 10:50
# UTC (code of 10:30) 3 of 8 walk them, 5 fall at steps 6-15.
extends: valkyrie-actuated-ankles
description: "Valkyrie sim, torque-controlled ankles, oracle, 8 seeds pushed up to 1 N s at the release, 20 steps: at least 2 walk them (an ablation)"
seeds: 8                  # [-] chosen: a fraction with 2 cores' worth of runs (13 s wall)
steps: 20                 # [-] chosen: the C++ test's former length
sim:
  release_push:
    impulse: 1.0     # [N s] chosen: see above
    duration: 0.1    # [s] a hand's push, as mercury-oracle-seeds
log:
  seeds: 1
  trace_every: 0
expect:
  min_survival_rate: 0.25   # [-] 2 of 8, chosen below the 3-5 of 8 measured: the claim is that it walks, not how often
