# Mercury in the ODE simulator, released from the virtual spring at 4.5 s,
# stepping in place on its passive ankles for 200 steps with the ORACLE
# estimator (the true base state, the joints from the motor encoders as every
# estimator reads them; tests and ablations only) and the swing-leg adjustment
# of Eq. 31. Separates the controller from the base estimate: what the control
# scheme of Sec. III does with a perfect one.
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
  # [m/s] at the foot switches after step 10: measured 0.129, its typical four
  # steps 0.092 (2026-12-21, results/paper); the paper's 0.1 is not reached
  # over the run. Regression bound above the pushed seeds' worst, 0.170
  # (mercury-oracle-seeds).
  max_lateral_velocity: 0.25
