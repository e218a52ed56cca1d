# Atlas on passive, damped ankles (paper Sec. III-D, Fig. 4), first stage:
# the oracle estimator (the true base state), as Mercury and Valkyrie were brought up.
description: "Atlas sim, damped passive ankles, oracle (paper Fig. 4): stands up; walking falls by step 3"
robot: atlas
backend: sim
steps: 20                 # [-] chosen: room to show walking; the run falls by step 3 (docs/humanoids.md)
sim:
  estimator: oracle
  swing_adjustment: true
  skip_steps: 5           # [-] chosen: the release transient left out of the statistics, fewer than the default 10 in 20 steps
