# The oracle closed loop over 20 seeds, each pushed once at the release
# (sim.release_push: a random horizontal impulse of up to 2 N s, 0.1 m/s on
# the 20.3 kg robot, the paper's case-2 velocity bound): the issue's
# "19 of 20 seeds succeed". The oracle has no sensor noise, so without the
# push every seed would be the same run. 50 steps each (CI time);
# `--set steps=200` runs the full length.
extends: mercury-oracle
description: "Mercury sim, oracle, 20 seeds pushed at the release: the goal is 19 balancing 50 steps; 13 do"
seeds: 20                 # [-] the issue's 19 of 20 seeds
steps: 50                 # [-] CI time (header)
sim:
  release_push:
    impulse: 2.0     # N s, chosen: see above
    duration: 0.1    # s, a hand's push
log:
  seeds: 1
  trace_every: 0
expect:
  min_steps: ~
  max_median_landing_error: ~
  min_survival_rate: 0.95   # [-] 19 of 20
