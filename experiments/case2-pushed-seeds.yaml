# Case 2 (MoCap fusion, Eq. 31) over 20 seeds for mercury-oracle's full 200
# steps, each seed with its own sensor noise (IMU, encoders, MoCap) and pushed
# once at the release (sim.release_push, up to 0.5 N s): the issue's "19 of 20
# seeds succeed (noise and initial perturbation seeds)" with the estimator the
# paper's robot walked with. The oracle has no noise to vary; pushed the same
# way it keeps 20 of 20 too (mercury-oracle-seeds, docs/pushed-seeds.md).
extends: case2-seeds
description: "Mercury sim, case 2, 20 noise seeds pushed up to 0.5 N s at the release, 200 steps: at least 19 balance"
steps: 200                # [-] as mercury-oracle (the issue's 200 steps)
sim:
  release_push:
    impulse: 0.5          # [N s] chosen: the small pushes of docs/pushed-seeds.md (0.025 m/s on 20.3 kg)
    duration: 0.1         # [s] a hand's push, as mercury-oracle-seeds
expect:
  min_survival_rate: 0.95   # [-] 19 of 20
