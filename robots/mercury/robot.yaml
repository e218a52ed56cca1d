# Mercury: the passive-ankled biped of the paper (Kim et al. 2018, Sec. II).
# Data only; the schema is in experiments/README.md ("Robot files").
# Every value: unit, source. "facts" = shared/reference/original-implementation-facts.md.
name: mercury
urdf: mercury.urdf            # relative to this file
# Actuated joint order of every joint vector (facts: "Actuated order").
actuated_joints: [r_abduction, r_hip, r_knee, l_abduction, l_hip, l_knee]
feet: [r_foot, l_foot]        # point-contact foot frames, right then left (facts)
planner:
  gravity: 9.81               # [m/s^2] standard gravity
  height: 0.89                # [m] CoM height of the LIP = lift-up body height (facts: "Timing")
  t_prime: [0.18, 0.18]       # [s] velocity-reversal time (x, y), paper Table I
  kappa: [0.12, 0.09]         # [-] bias toward the target (x, y), paper Table I
  target: [0, 0]              # [m] balance around the world origin (paper Sec. IV-A)
  limits:
    x_min: -0.35              # [m] landing relative to the stance foot (facts: "Planner")
    x_max: 0.35               # [m] (facts)
    y_min: 0.08               # [m] toward the swing side (facts)
    y_max: 0.45               # [m] toward the swing side (facts)
    max_com_velocity: 1.3     # [m/s] CoM velocity limit (facts)
timing:
  control_rate: 1500          # [Hz] controller and simulator (facts: "Timing")
  init_duration: 1.3          # [s] joint-position initialisation (facts)
  lift_duration: 2.0          # [s] lift-up to body height (facts)
  release_time: 4.5           # [s] virtual-spring release (facts)
  double_support: 0.01        # [s] (facts)
  transition: 0.03            # [s] (facts)
  swing: 0.33                 # [s] (facts; paper: 2.7 steps/s)
