# Paper case 2 on a robot: the same estimator, planner and controller as
# case2, driving Mercury over UDP (backend hardware, hardware/README.md). With
# no robot at hand, `pab bridge mercury-hardware` (in another terminal, first)
# simulates one behind the same protocol, in lockstep: the run then equals
# `pab run case2` step for step.
description: "Mercury over UDP (case 2 setup): a robot's bridge or `pab bridge`"
robot: mercury
backend: hardware
steps: 100                # [-] as case2 (the paper's run: 50)
hardware:
  estimator: mocap
  swing_adjustment: true
  host: 127.0.0.1
  port: 7700          # [-] chosen: pab bridge's default port
expect:
  min_steps: 100      # paper: a 50-step run; case2 asks 100
