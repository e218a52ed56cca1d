# Both ablations at once, not the paper's controller: the planner on the
# ALIP state (robots/mercury-alip) and the swing leg re-solved under the
# body's tilt (robots/mercury-leg-ik). Everything else is robots/mercury's.
# Why: each removes one of the two measured departures from the LIP the
# paper's planner assumes (docs/case1-case2.md, "What bounds case 2's lateral
# velocity"; docs/pushed-seeds.md); together, with the oracle's perfect
# state, the lateral velocity comes near the paper's 0.1 m/s.
extends: mercury-alip
name: mercury-alip-leg-ik
controller:
  swing_adjustment:
    mode: leg_ik
