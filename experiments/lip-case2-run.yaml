# The paper's planner on the LIP with the paper's case 2 errors, for runs as
# long as `case2` (100 steps, statistics after step 10): what the planner and
# those errors alone predict for one run's largest lateral velocity, as a
# distribution over 1000 seeds. `pab reproduce` sets case 2's measured value
# against it: the closed loop is compared with the model it plans with.
# The step period is the analysis' (0.33 s, the swing): the step map with
# case 2's measured cadence (0.362 s) is unstable for Table I's t' and kappa.
extends: lip-case2
description: "LIP, case 2 errors, 1000 seeds of 100 steps: one run's largest lateral velocity"
seeds: 1000    # [-] enough for the distribution to show its median and tails; cheap on the LIP
steps: 100
lip:
  skip_steps: 10   # as case2's sim.skip_steps
expect:
  min_steps: 100
