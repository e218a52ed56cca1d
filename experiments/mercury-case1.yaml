# Paper case 1 (Sec. VI) in the ODE simulator: kinematics-only estimation and
# no swing-leg adjustment (Eq. 31 off). The paper's Mercury fell after six
# steps; the uncertainty analysis (Sec. IV-B) predicts it cannot balance.
description: "Mercury sim, paper case 1 (kinematics estimator, no Eq. 31): falls"
robot: mercury
backend: sim
steps: 50
sim:
  estimator: kinematics
  swing_adjustment: false
expect:
  max_survival_rate: 0.0   # must fall within the 50 steps (measured: after 4 steps at 6.0 s)
