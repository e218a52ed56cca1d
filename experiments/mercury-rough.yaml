# Extended test (not in the paper): the paper's case-2 controller, blind,
# walks 0.3 m forward from the flat square it stands up in onto unseen
# terrain, an OctoMap of 0.1 m tiles each 0 or 1 cm high (lib/terrain), and
# balances there. Nothing in the controller knows the map: each landing is
# planned at the stance foot's height and the contact switch ends the swing.
# Measured (2026-12-21, 8 seeds: sensor noise differs, the map is the same):
# 8 of 8 balance for 150 steps on 1 cm, 7 of 8 on 2 cm (a fall at step 135),
# none on 3 cm (all at step 6): docs/terrain.md.
description: "Mercury sim, case 2 controller, blind on 1 cm OctoMap bumps: balances"
robot: mercury
backend: sim
seeds: 4                  # [-] half the 8 measured, to keep the run short (ctest runs 2); the 8-seed figures: docs/terrain.md
steps: 150                # [-] chosen: time to walk off the flat square and balance on the bumps (some 55 s)
planner:
  target: [0.3, 0]        # [m] off the flat start square, onto the bumps
sim:
  estimator: mocap
  swing_adjustment: true
  terrain:
    kind: bumps
    max_height: 0.01      # [m] one voxel
    clear_half_width: 0.15  # [m] flat where the feet stand up (tiles within +-0.2 m)
log:
  seeds: 1
expect:
  min_steps: 150
  min_survival_rate: 1.0
  # [m] the feet met the bumps: a 0.2 m sole spans two or three 0.1 m tiles and
  # rests, tilted on its passive ankle, on the higher ones, so the touch-down
  # heights spread by 0.57-1.02 cm per seed (measured; the flat floor: under 0.1 cm)
  min_touchdown_height_range: 0.004
  max_median_landing_error: 0.02      # [m] measured 0.015 over 8 seeds (flat: 0.012)
