# Ablation, not the paper's claim: Valkyrie with its ankles torque-controlled,
# as the authors' release in fact simulated it (facts file: "Valkyrie and
# Atlas ankles were in fact torque-controlled; URDF damping was never read").
# Everything else is robots/valkyrie's: the same controller, gains, timings and
# limits. Set beside `valkyrie-oracle` (the paper's passive ankles), it tells
# whether a failure comes from the passive ankles or from the controller.
extends: valkyrie
name: valkyrie-actuated-ankles
controller:
  passive_joints: []          # the WBDC may use ankle torque (surface contacts, CoP in the sole)
sim:
  ankles:
    mode: welded              # the ankles as the controller's model has them: URDF hinges,
    joints: []                # torque-driven and clamped at the URDF effort like every other joint
