# Variant, not the release's value: Mercury whose swing foot retracts 6 cm at
# mid swing instead of the facts' 10 cm (the paper gives no figure: "a default
# swing height"). Everything else is robots/mercury's. Why: case 2's lateral
# velocity and landing errors fall with the swing height (sweeps/swing-height,
# docs/case1-case2.md "The swing height"): at 6 cm the typical four steps are
# within the paper's 0.1 m/s on every one of seeds 1-20; at 5 cm case 2
# balances on few seeds.
extends: mercury
name: mercury-low-swing
controller:
  swing_targets:
    swing_height: 0.06  # [m] chosen: the lowest of the sweep's 5-10 cm at which case 2 balanced 20 of 20 seeds
