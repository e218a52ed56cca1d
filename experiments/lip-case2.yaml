# Paper case 2 at LIP level: MoCap-fused estimation and swing adjustment
# (Sec. V). Observation error 2 mm (MoCap accuracy) and landing error 15 mm,
# the blue circle of Fig. 5(b).
description: "LIP, paper case 2 errors (delta 0.002, eta 0.015): balances"
backend: lip
seeds: 100     # [-] survival rates to 1 %; 100 seeds x 1000 steps run in 13 ms (README)
steps: 1000    # [-] a long run: 330 s of stepping at the 0.33 s step
lip:
  initial_position: [0, 0.05]   # [m] a lateral offset to recover from (Fig. 5(a) style)
noise:
  delta_max: 0.002   # [m, m/s] paper Sec. IV-B, MoCap accuracy
  eta_max: 0.015     # [m] paper Sec. IV-B, with swing adjustment (Eq. 31)
  distribution: uniform   # [-] each error drawn uniformly within its bound (Eq. 20 bounds, no shape given)
log:
  seeds: 1
expect:
  min_steps: 1000              # every seed balances for all 1000 steps
  min_survival_rate: 1.0       # [-] every seed
  max_lateral_velocity: 0.5    # [m/s] paper Fig. 7: case 1 goes over 0.5 m/s, case 2 stays well below
  ball_inside_feasible: true   # paper Fig. 5(b): the blue ball is inside the feasible set
