# Ablation, not the paper's controller: Mercury whose swing leg follows the
# body's tilt by re-solving all its joints each tick (control::LegIk::
# holdFootUnderTilt: the foot stays where the joint trajectory puts it with
# the base upright, its height included) instead of Eq. 31's two gains on
# abduction and hip pitch. Everything else is robots/mercury's.
# Why: on large outward steps the body rolls toward the swing side (0.05-0.08
# rad at touch-down), which Eq. 31 corrects sideways but not in height: the
# swing hip drops, the foot touches down early and short (docs/pushed-seeds.md,
# "The swing leg re-solved under the tilt").
extends: mercury
name: mercury-leg-ik
controller:
  swing_adjustment:
    mode: leg_ik
