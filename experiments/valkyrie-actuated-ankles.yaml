# Ablation of valkyrie-oracle, not the paper's claim: the same run with the
# ankles torque-controlled, as the authors' release simulated the humanoids
# (robots/valkyrie-actuated-ankles). The controller and every other value are
# the same, so the difference between the two runs is the passive ankles'.
extends: valkyrie-oracle
description: "Valkyrie sim, torque-controlled ankles (the release's, not the paper's), oracle: ablation of valkyrie-oracle"
robot: valkyrie-actuated-ankles
steps: 100                # [-] room for its longest walks (71 steps seen; the length is chaotic: docs/humanoids.md)
