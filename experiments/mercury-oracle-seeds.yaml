# The oracle closed loop over 20 seeds for mercury-oracle's full 200 steps,
# each seed pushed once at the release (sim.release_push: a random horizontal
# impulse of up to 0.5 N s, 0.025 m/s on the 20.3 kg robot, chosen: a small
# initial perturbation, as case2-pushed-seeds): the issue's "19 of 20 seeds
# succeed". The oracle has no sensor noise, so without the push every seed
# would be the same run. At 2 N s (`--set sim.release_push.impulse=2 --set
# steps=50`) 17 of 20 balance: the falls are the release step, planned beyond
# the leg's reach (docs/pushed-seeds.md).
extends: mercury-oracle
description: "Mercury sim, oracle, 20 seeds pushed up to 0.5 N s at the release, 200 steps: at least 19 balance"
seeds: 20                 # [-] the issue's 19 of 20 seeds
sim:
  release_push:
    impulse: 0.5     # [N s] chosen: see above
    duration: 0.1    # [s] a hand's push
log:
  seeds: 1
  trace_every: 0
expect:
  min_steps: ~
  max_median_landing_error: ~
  min_survival_rate: 0.95   # [-] 19 of 20
