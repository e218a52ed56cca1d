# Mercury in the ODE simulator, released from the virtual spring at 4.5 s,
# stepping in place on its passive ankles for 200 steps with the ORACLE
# estimator (ground truth; tests and ablations only) and the swing-leg
# adjustment of Eq. 31. Separates the controller from the estimator: what the
# control scheme of Sec. III does with perfect state.
description: "Mercury sim, oracle estimator, swing adjustment on: 200 steps in place"
robot: mercury
backend: sim
steps: 200                  # [-] the issue's 200 steps
sim:
  estimator: oracle
  swing_adjustment: true
expect:
  min_steps: 200              # [-] no fall over the whole run
  min_survival_rate: 1.0      # [-] every seed balances
  # [m/s] measured 0.19-0.22 after step 10 (the paper's 0.1 is not reached,
  # see tests/integration/closed_loop); bound at the measured level.
  max_lateral_velocity: 0.3
