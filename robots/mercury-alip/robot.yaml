# Ablation, not the paper's controller: Mercury whose footstep planner plans
# with the whole-body CoM and, for its velocity, the angular momentum about
# the stance foot over m h (the ALIP state of Gong and Grizzle) instead of the
# base state the paper uses (Sec. V-A). Everything else is robots/mercury's.
# Why: in simulation the base is no LIP mid-swing (docs/case1-case2.md, "What
# bounds case 2's lateral velocity"; `pab analyze lip`), while the angular
# momentum about the contact changes by the gravity moment whatever the limbs
# do.
extends: mercury
name: mercury-alip
controller:
  planner_state: alip
